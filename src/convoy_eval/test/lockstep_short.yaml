# A short lock-step run for the determinism rostest (launch/test/lockstep.test): two followers in a
# convoy form up, the leader drives off on the thesis's circle at 0.3 m/s, with hand-held jitter, slip
# noise, sensor noise and the thesis_hardware camera (vibration, stamp jitter, shot noise,
# auto-exposure: docs/sensing.md), so every random source and every cross-follower path of a run is in it.
name: lockstep_short
duration_s: 12              # s of sim time
rate_factor: max            # lock-step, as fast as the machine allows
seed: 11
leader:
  start: {x: 1.5, y: 0.0, yaw: 0.0}
  path:
    - {stop: 4.0}                               # s
    - {arc: 2.0, radius: 2.75, speed: 0.3}      # rad, m, m/s
  target: {width: 0.09, height: 0.06, border: 0.015}
followers:
  - name: follower0
    start: {x: 0.0, y: 0.0, yaw: 0.0}
    follow_distance: 1.0
    forget_distance: 0.5
    odometry: {wheel_radius_error_right: 0.005, slip_noise: 0.01}
  - name: follower1
    follows: follower0
    start: {x: -1.5, y: 0.0, yaw: 0.0}
    follow_distance: 1.0
    forget_distance: 0.5
    odometry: {wheel_radius_error_left: -0.004, slip_noise: 0.01}
camera: {width: 640, height: 480, rate_hz: 30, fx: 835.235, fy: 835.235, noise_std: 2.0, mount: {x: 0.1, z: 0.3}}
target_jitter: {roll_deg: 3, pitch_deg: 3, yaw_deg: 5, period_s: 4}
realism: thesis_hardware   # every imperfection of the simulated camera (docs/sensing.md)
