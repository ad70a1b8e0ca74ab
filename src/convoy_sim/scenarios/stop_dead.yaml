# Issue 16, a dead stop: the leader's speed ramps at 20 m/s^2 (leader.accel), so it drives off and
# stops all but at once; 3 m straight at 0.3 m/s after the follower formed up 1 m behind.
# ./convoy bench stops judges the closest approach against the braking-physics limit
# (tools/braking_limit.py, with the leader's deceleration of this file).
name: stop_dead
duration_s: 26              # s of sim time
rate_factor: max            # lock-step
realism: clean              # the ideal camera (stated: another profile may become the default)
seed: 18
leader:
  start: {x: 1.5, y: 0.0, yaw: 0.0}           # world; m, m, rad
  accel: 20.0                                 # m/s^2: the reference's speed ramps (a dead stop)
  path:
    - {stop: 6.0}                               # s: the follower forms up
    - {straight: 3.0, speed: 0.3}               # m, m/s
  target: {width: 0.09, height: 0.06, border: 0.015}   # m
followers:
  - name: follower0
    start: {x: 0.0, y: 0.0, yaw: 0.0}
    follow_distance: 1.0      # m
    forget_distance: 0.5      # m
camera: {width: 640, height: 480, rate_hz: 30, fx: 835.235, fy: 835.235, noise_std: 2.0, mount: {x: 0.1, z: 0.3}}
