# A figure eight with a convoy of five (leader + 4 followers): a left circle of 3 m radius, then a
# right one, at 0.3 m/s. Where the convoy crosses itself and on the curves, other plates of the same
# colour come into view beside the one each follower tracks: the identity test (identity_swaps,
# other_plate_in_view_s) as well as path retracing with both turn directions.
name: convoy_5_figure8
duration_s: 150             # s of sim time
rate_factor: max            # lock-step, as fast as the machine allows (--rate-factor 1 to watch it)
seed: 41
leader:
  start: {x: 6.0, y: 0.0, yaw: 0.0}           # world; m, m, rad
  path:
    - {stop: 8.0}                               # s: the convoy forms up
    - {arc: 6.2832, radius: 3.0, speed: 0.3}    # rad (+ left), m, m/s: one left lap round (6, 3)
    - {arc: -6.2832, radius: 3.0, speed: 0.3}   # one right lap round (6, -3)
  target: {width: 0.09, height: 0.06, border: 0.015}   # m
followers:
  - {name: follower0, start: {x: 4.5, y: 0.0, yaw: 0.0}, follow_distance: 1.0, forget_distance: 0.5}
  - {name: follower1, follows: follower0, start: {x: 3.0, y: 0.0, yaw: 0.0}, follow_distance: 1.0, forget_distance: 0.5}
  - {name: follower2, follows: follower1, start: {x: 1.5, y: 0.0, yaw: 0.0}, follow_distance: 1.0, forget_distance: 0.5}
  - {name: follower3, follows: follower2, start: {x: 0.0, y: 0.0, yaw: 0.0}, follow_distance: 1.0, forget_distance: 0.5}
camera: {width: 640, height: 480, rate_hz: 30, fx: 835.235, fy: 835.235, noise_std: 2.0, mount: {x: 0.1, z: 0.3}}
background: {texture: true, distractors: 6}
