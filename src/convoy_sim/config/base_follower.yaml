# Simulated follower base (convoy_sim/BaseSimNodelet), Pioneer 3-DX class. Loaded into the
# base's private namespace by launch/sim_follower.launch; frames, start pose and encoder errors
# come from the launch file / the scenario (scenario_file + vehicle).
contract: stage               # "stage": odom topic; "p2os": pose topic + cmd_motor_state (motors start off)
publish_rate_hz: 50.0         # Hz: odom, base_pose_ground_truth, tf odom->base_link
integration_rate_hz: 200.0    # Hz: internal integration timer on sim time (commands apply on arrival)
axle_track_m: 0.33            # m, distance between the drive wheels
wheel_diameter_m: 0.195       # m
max_speed_mps: 1.2            # m/s, |v| limit
max_yaw_rate_dps: 300.0       # deg/s, |omega| limit
max_accel_mps2: 0.3           # m/s^2 (ARIA p3dx TransAccel 300 mm/s^2); 0 = unlimited
max_yaw_accel_dps2: 100.0     # deg/s^2 (ARIA p3dx RotAccel); 0 = unlimited
cmd_timeout_s: 0.2            # s, watchdog: zero command this long after the last cmd_vel (stage_ros)
# encoder errors (the scenario's followers[i].odometry overrides these when scenario_file is set)
wheel_radius_error_right: 0.0 # relative radius error the odometry assumes, right wheel (0.01 = 1 %)
wheel_radius_error_left: 0.0  # same, left wheel
slip_noise: 0.0               # std of relative wheel-travel noise per 10 ms
encoder_ticks_per_m: 0.0      # ticks per m of wheel travel, 0 = no quantisation (P3-DX ~128000)
