# Issue 16, a stop from 0.5 m/s: the follower forms up 1 m behind, the leader drives 6 m straight at
# 0.5 m/s and brakes at 0.25 m/s^2 (world.yaml) to a stop. ./convoy bench stops judges the closest
# approach against the braking-physics limit (tools/braking_limit.py).
name: stop_from_0p5
duration_s: 34              # s of sim time
rate_factor: max            # lock-step
realism: clean              # the ideal camera (stated: another profile may become the default)
seed: 17
leader:
  start: {x: 1.5, y: 0.0, yaw: 0.0}           # world; m, m, rad
  path:
    - {stop: 6.0}                               # s: the follower forms up
    - {straight: 6.0, speed: 0.5}               # m, m/s
  target: {width: 0.09, height: 0.06, border: 0.015}   # m
followers:
  - name: follower0
    start: {x: 0.0, y: 0.0, yaw: 0.0}
    follow_distance: 1.0      # m
    forget_distance: 0.5      # m
camera: {width: 640, height: 480, rate_hz: 30, fx: 835.235, fy: 835.235, noise_std: 2.0, mount: {x: 0.1, z: 0.3}}
