# Simulated leader base. The world drives it along the scenario's primitives with a reference
# that already ramps speed (0.25 m/s^2), so the base is kinematic (no acceleration limits):
# it then retraces the primitives within a fraction of a mm at any rate factor. With leader
# mode "cmd_vel" (teleop) it is the same base obeying its own cmd_vel.
contract: stage
publish_rate_hz: 50.0         # Hz: odom, base_pose_ground_truth, tf
integration_rate_hz: 200.0    # Hz
axle_track_m: 0.33            # m
wheel_diameter_m: 0.195       # m
max_speed_mps: 1.2            # m/s
max_yaw_rate_dps: 300.0       # deg/s
max_accel_mps2: 0.0           # m/s^2; 0 = unlimited (kinematic: the world's reference ramps)
max_yaw_accel_dps2: 0.0       # deg/s^2; 0 = unlimited (curvature switches exactly at segment ends)
cmd_timeout_s: 0.2            # s, watchdog
