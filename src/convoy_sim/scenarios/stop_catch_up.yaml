# Issue 16, a stop while catching up: the leader drives off at 0.3 m/s; the follower, which learns of
# it a crumb later, falls ~0.4 m behind its follow distance and closes that with the planner's
# catch-up (up to ~0.09 m/s over the leader's speed); the leader brakes (0.25 m/s^2) to a stop while
# the follower is still faster and a few cm behind its follow distance. ./convoy bench stops judges the closest
# approach against the braking-physics limit of the state at the braking onset (tools/braking_limit.py).
name: stop_catch_up
duration_s: 30              # s of sim time
rate_factor: max            # lock-step
realism: clean              # the ideal camera (stated: another profile may become the default)
seed: 16
leader:
  start: {x: 1.5, y: 0.0, yaw: 0.0}           # world; m, m, rad
  path:
    - {stop: 4.0}                               # s: the follower sees the plate first
    - {straight: 2.25, speed: 0.3}              # m, m/s, then the stop (0.25 m/s^2, world.yaml): it brakes ~7.5 s
                                                #   after driving off, the follower still ~0.09 m/s faster
  target: {width: 0.09, height: 0.06, border: 0.015}   # m
followers:
  - name: follower0
    start: {x: -0.5, y: 0.0, yaw: 0.0}
    follow_distance: 1.0      # m
    forget_distance: 0.5      # m
camera: {width: 640, height: 480, rate_hz: 30, fx: 835.235, fy: 835.235, noise_std: 2.0, mount: {x: 0.1, z: 0.3}}
