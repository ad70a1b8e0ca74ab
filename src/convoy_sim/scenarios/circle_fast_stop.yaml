# The leader drives one lap of the circle at 0.5 m/s and stops (0.25 m/s^2) back at its start:
# how far the follower overshoots a stop it learns of only through 1 Hz breadcrumbs.
# The thesis's 2.75 m circle driven by a vehicle at 0.5 m/s (ten times Sec 6.2's speed): one full
# lap (34.6 s), so the follower's path-retracing and the metrics' lap handling are both exercised.
# No hand-held jitter: the plate is fixed on the leader.
name: circle_fast_stop
duration_s: 48              # s of sim time
rate_factor: max            # lock-step, as fast as the machine allows (the run is the same at any rate; --rviz watches at 1)
seed: 3
leader:
  start: {x: 1.5, y: 0.0, yaw: 0.0}           # world; m, m, rad
  path:
    - {stop: 6.0}                               # s: the follower forms up 1 m behind first
    - {arc: 6.2832, radius: 2.75, speed: 0.5}   # rad (+ left), m, m/s: one lap
  target: {width: 0.09, height: 0.06, border: 0.015}   # m
followers:
  - name: follower0
    start: {x: 0.0, y: 0.0, yaw: 0.0}
    follow_distance: 1.0      # m
    forget_distance: 0.5      # m
camera: {width: 640, height: 480, rate_hz: 30, fx: 835.235, fy: 835.235, noise_std: 2.0, mount: {x: 0.1, z: 0.3}}
