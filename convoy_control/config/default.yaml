# convoy_control: the follower's controller (thesis Ch. 5). Private parameters of the nodelet / node.
# Defaults: thesis Table 6.1 for the law; Pioneer 3-DX for the base. Loaded once at start;
# law, lambda_*, k_*, epsilon, cutoff_hz, cross_track_gain and max_heading_offset_rad also live
# through dynamic_reconfigure.

# control law: sliding_mode (the thesis's, faithful) | path_frame_smc (improved, docs/control.md) | pursuit (baseline)
law: path_frame_smc   # the default since the closed-loop comparison (docs/closed_loop.md); sliding_mode is the thesis verbatim
# Every default here equals ControllerParams / RosParams (controller_params.h, controller_ros.h) and
# cfg/Controller.cfg: test/params_consistency_test.cpp fails when they drift (docs/parameters.md).
# An unknown key in the controller's private namespace refuses the start, naming the nearest known key.

# --- integral sliding mode (Eq 5.3, 5.9), Table 6.1 ---
lambda_x: 1.0        # Lambda, 1/s
lambda_y: 1.0        # 1/s
lambda_theta: 3.0    # 1/s
k_x: 0.1             # K, m/s
k_y: 0.1             # m/s
k_theta: 3.0         # rad/s
epsilon: 0.2         # boundary layer of sat(s/eps), units of s (m, m, rad)

# --- desired heading rate (Eq 5.14-5.15) ---
heading_rate_source: finite_difference   # finite_difference (thesis) | planner (DesiredState.path_angle_rate)
cutoff_hz: 0.2       # Tustin low-pass cutoff, Hz (omega_c = 2 pi cutoff_hz)

# --- integral anti-windup ---
anti_windup: true            # clamp |Lambda_i * integral_i| and integrate only while no limit clips
max_integral_term_x: 0.2     # bound of Lambda_x * integral_x, m
max_integral_term_y: 0.2     # m
max_integral_term_theta: 0.2 # rad

# --- path_frame_smc only ---
path_lambda_theta: 1.0         # heading Lambda of path_frame_smc, 1/s (Table 6.1's 3 with K 3 / eps 0.2 limit-cycles
path_k_theta: 0.5              #   on a base with turn-acceleration limits and loop delay: docs/control.md), K rad/s
cross_track_gain: 3.0          # heading offset per cross-track error (small errors), rad/m
max_heading_offset_rad: 0.2    # bound of that offset, rad (keeps the target in the camera's ~21 deg half field of view)
offset_speed_scale_mps: 0.02   # the offset fades in with |v| up to this speed, m/s (no turning on the spot)

# --- pursuit (law: pursuit, the baseline that steers at the leader, no path; docs/control.md) ---
pursuit_distance_m: 1.0        # range kept to the leader's plate, m (the planner's follow distance)
pursuit_speed_gain: 0.8        # v = gain * (range - distance), 1/s
pursuit_turn_gain: 2.0         # omega = gain * bearing, 1/s

# --- desired state ---
extrapolate_desired: true   # advance the desired point by v_d * (now - stamp) along the path angle
max_extrapolation_s: 0.5    # at most this far, s

# --- base (Pioneer 3-DX) ---
wheel_radius_m: 0.0975   # R, m (wheel diameter 0.195 m)
axle_track_m: 0.33       # L, distance between the wheels, m

# --- limits (one place: CommandLimiter) ---
max_speed_mps: 0.75              # forward, m/s
max_reverse_speed_mps: 0.2       # backwards, m/s
max_turn_rate_radps: 1.0         # |omega|, rad/s (p2os default 100 deg/s = 1.75)
max_accel_mps2: 0.3              # |dv/dt|, m/s^2 (the Pioneer 3-DX base: ARIA TransAccel 300 mm/s^2)
max_angular_accel_radps2: 1.7    # |domega/dt|, rad/s^2 (just under ARIA RotAccel 100 deg/s^2: the base follows the command)
preserve_curvature: true         # a clipped speed or turn rate scales both (same path curvature)

# --- braking governor (braking_governor.h; follower.launch governor:=true, run_scenario.py in a convoy) ---
governor: false                  # cap the speed so the follower can always stop short of the vehicle ahead
governor_min_range_m: 0.8        # range to the plate ahead to stand at, m
governor_leader_decel_mps2: 1.0  # worst braking assumed of the vehicle ahead, m/s^2
governor_latency_s: 0.1          # frame to wheels, s
governor_stop_range_m: 1.0       # range to the plate to stand at behind a leader seen braking, m (follower.launch: the follow distance)

# --- plausibility of the inputs (issue 14, input_plausibility.h): a finite but absurd input is refused,
#     counted in the diagnostics, and the follower brakes at max_accel_mps2 / max_angular_accel_radps2 ---
max_desired_distance_m: 5.0             # desired point at most this far from the follower, m
max_desired_speed_mps: 2.0              # |desired_state.speed|, m/s (the Pioneer's ARIA ceiling 2.2 m/s)
max_desired_path_angle_rate_radps: 5.0  # |desired_state.path_angle_rate|, rad/s (ARIA ceiling 500 deg/s = 8.7)
desired_jump_m: 0.5                     # the point moves at most max_desired_speed_mps * elapsed + this, m
max_odom_age_s: 0.5                     # |receive time - odom header.stamp| (cycle: timer), s
max_odom_speed_mps: 2.5                 # odometry moves at most this * elapsed stamp time + odom_jump_m, m/s
odom_jump_m: 0.2                        # m
max_odom_turn_rate_radps: 10.0          # its yaw at most this * elapsed + odom_yaw_jump_rad, rad/s
odom_yaw_jump_rad: 0.3                  # rad

# --- loop and watchdog ---
cycle: timer       # timer: a cycle at rate_hz; desired_state: one cycle per desired state at its stamp (one command
                   #   per camera frame; the lock-step simulation sets it), the timer then only brakes when they stop
rate_hz: 30.0      # cmd_vel and controller_state rate on ROS (sim) time, Hz, >= 10 (cycle: desired_state: watchdog rate)
timeout_s: 0.5     # zero command when desired_state or odom is older than this, s
camera_timeout_s: 0.3   # zero command (ERROR diagnostic) when snake_state, once seen, is older than this: camera or tracker silent, s
cmd_vel_stamped: false  # publish geometry_msgs/TwistStamped (stamp: the camera image behind the command) instead of Twist
                   #   (p2os and RosAria take Twist; the simulator takes either, lock-step needs the stamp)
