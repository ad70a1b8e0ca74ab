# convoy_5_stop_go.yaml with every follower on the planner's time-headway spacing (issue 16):
# gap = follow distance + 2 s * its own desired speed along the leader's path (docs/spacing.md).
# The gap errors are measured against that policy; string stability: gap_error_ratio_* <= 1.
name: convoy_5_stop_go_headway
duration_s: 50              # s of sim time
rate_factor: max            # lock-step, as fast as the machine allows (--rate-factor 1 to watch it)
realism: clean              # the ideal camera (stated: another profile may become the default)
seed: 31
leader:
  start: {x: 6.0, y: 0.0, yaw: 0.0}           # world; m, m, rad
  path:
    - {stop: 8.0}                               # s: the convoy forms up
    - {straight: 2.0, speed: 0.2}               # m, m/s
    - {stop: 3.0}                               # s
    - {straight: 2.0, speed: 0.4}
    - {stop: 3.0}
    - {straight: 2.0, speed: 0.3}
    - {stop: 3.0}
    - {straight: 2.0, speed: 0.4}
  target: {width: 0.09, height: 0.06, border: 0.015}   # m
followers:
  - {name: follower0, start: {x: 4.5, y: 0.0, yaw: 0.0}, follow_distance: 1.0, forget_distance: 0.5, time_headway: 2.0}
  - {name: follower1, follows: follower0, start: {x: 3.0, y: 0.0, yaw: 0.0}, follow_distance: 1.0, forget_distance: 0.5, time_headway: 2.0}
  - {name: follower2, follows: follower1, start: {x: 1.5, y: 0.0, yaw: 0.0}, follow_distance: 1.0, forget_distance: 0.5, time_headway: 2.0}
  - {name: follower3, follows: follower2, start: {x: 0.0, y: 0.0, yaw: 0.0}, follow_distance: 1.0, forget_distance: 0.5, time_headway: 2.0}
camera: {width: 640, height: 480, rate_hz: 30, fx: 835.235, fy: 835.235, noise_std: 2.0, mount: {x: 0.1, z: 0.3}}
background: {texture: true, distractors: 6}
