# The thesis's 2.75 m circle driven by a vehicle at 0.5 m/s (ten times Sec 6.2's speed), on and on: the
# run ends at 48 s while the leader still drives, past one full lap, so path-retracing and lap handling are exercised.
# No hand-held jitter: the plate is fixed on the leader.
name: circle_fast
duration_s: 48              # s of sim time
rate_factor: max            # lock-step, as fast as the machine allows (the run is the same at any rate; --rviz watches at 1)
seed: 3
leader:
  start: {x: 1.5, y: 0.0, yaw: 0.0}           # world; m, m, rad
  path:
    - {stop: 6.0}                               # s: the follower forms up 1 m behind first
    - {arc: 12.5664, radius: 2.75, speed: 0.5}  # rad (+ left), m, m/s: two laps; the run ends while it still drives
                                                # (the stop from 0.5 m/s is scenarios/circle_fast_stop.yaml)
  target: {width: 0.09, height: 0.06, border: 0.015}   # m
followers:
  - name: follower0
    start: {x: 0.0, y: 0.0, yaw: 0.0}
    follow_distance: 1.0      # m
    forget_distance: 0.5      # m
camera: {width: 640, height: 480, rate_hz: 30, fx: 835.235, fy: 835.235, noise_std: 2.0, mount: {x: 0.1, z: 0.3}}
