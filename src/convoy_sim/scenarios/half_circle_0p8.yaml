# Issue 11: a half circle of radius 0.8 m at a 1 m follow distance, 0.15 m/s. On the circle the
# leader is ~36 deg off the follower's axis, past the fixed camera's ~21 deg half field of view.
# The fixed camera (no pan unit); half_circle_0p8_pan.yaml is the same run with one.
name: half_circle_0p8
duration_s: 45              # s of sim time
rate_factor: max            # lock-step, as fast as the machine allows
seed: 1
realism: clean              # stated: the ideal camera (docs/sensing.md), whatever the default becomes
leader:
  start: {x: 1.5, y: 0.0, yaw: 0.0}           # world; m, m, rad
  path:
    - {stop: 5.0}                               # s: the follower initialises its breadcrumbs
    - {straight: 1.0, speed: 0.15}              # m, m/s
    - {arc: 3.14159, radius: 0.8, speed: 0.15}  # rad (+ left), m, m/s: the half circle
    - {straight: 1.5, speed: 0.15}              # m, m/s: back the other way
  target: {width: 0.09, height: 0.06, border: 0.015}   # m
followers:
  - name: follower0
    start: {x: 0.0, y: 0.0, yaw: 0.0}
    follow_distance: 1.0      # m
    forget_distance: 0.5      # m
camera: {width: 640, height: 480, rate_hz: 30, fx: 835.235, fy: 835.235, noise_std: 2.0, mount: {x: 0.1, z: 0.3}, pan: {enabled: false, limit_deg: 98, max_rate_dps: 90}}
target_jitter: {roll_deg: 1.0, pitch_deg: 1.0, yaw_deg: 1.0, period_s: 4.0}
