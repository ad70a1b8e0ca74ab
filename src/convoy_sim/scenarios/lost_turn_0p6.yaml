# Path memory on loss (issue 11): a 90 deg left turn on a 0.6 m radius at 0.15 m/s. One follow distance
# behind, the fixed camera (~21 deg half field of view) loses the plate in the turn; the follower goes on
# along the remembered path to one follow distance behind where the leader was last seen and stops there.
# A 90 deg right turn on the same radius brings the leader back to a heading parallel to the follower's,
# 1.2 m to its left: far enough down that lane it is in view again, the tracker re-acquires it and the
# follower resumes. The leader then stops at ~60 s; the follower closes up until the end at 110 s.
name: lost_turn_0p6
duration_s: 110             # s of sim time
rate_factor: max            # lock-step, as fast as the machine allows (the run is the same at any rate)
seed: 11
realism: clean              # the ideal camera (stated: another profile may become the default)
leader:
  start: {x: 1.5, y: 0.0, yaw: 0.0}           # world; m, m, rad
  path:
    - {stop: 4.0}                               # s: the follower forms up 1 m behind first
    - {straight: 2.0, speed: 0.15}              # m, m/s: to (3.5, 0)
    - {arc: 1.5708, radius: 0.6, speed: 0.15}   # rad (+ left), m, m/s: about (3.5, 0.6), to (4.1, 0.6) heading +y
    - {arc: -1.5708, radius: 0.6, speed: 0.15}  # right, about (4.7, 0.6), to (4.7, 1.2) heading +x
    - {straight: 4.5, speed: 0.15}              # m, m/s: to (9.2, 1.2), then it stops
  target: {width: 0.09, height: 0.06, border: 0.015}   # m
followers:
  - name: follower0
    start: {x: 0.0, y: 0.0, yaw: 0.0}
    follow_distance: 1.0      # m
    forget_distance: 0.5      # m
camera: {width: 640, height: 480, rate_hz: 30, fx: 835.235, fy: 835.235, noise_std: 2.0, mount: {x: 0.1, z: 0.3}}
background: {texture: true, distractors: 6}
