# Path memory on loss (issue 11): a lane change past a box parked in the lane. The leader swerves 1.0 m to
# the left on two 1.2 rad arcs of 0.8 m radius at 0.2 m/s; the fixed camera (~21 deg half field of view)
# loses the plate in the first arc and the follower goes on along the remembered path to one follow
# distance behind where the leader was last seen and stops there. When the leader, driving on in the left
# lane, is back within the field of view it is re-acquired and the follower resumes.
# The crumbs of the unseen part of the lane change are missing, so the resumed path cuts across it
# (0.36 m inside the second arc; with the box 0.5 m nearer, at x 5.0..5.5, the cut clipped its corner:
# clearance -0.07 m, docs/planner.md "Path memory on loss").
# The box does not hide the leader here, the field of view loses it: a box can hide the leader only from a
# follower that does not stand on the leader's path one follow distance behind it (a 1 m chord of a path
# the follower can drive passes within ~0.2 m of that path, inside the follower's 0.25 m footprint), and
# from where the follower stopped the box would have to stand on the lane change to hide it.
name: lost_lane_change
duration_s: 100             # s of sim time
rate_factor: max            # lock-step, as fast as the machine allows (the run is the same at any rate)
seed: 12
realism: clean              # the ideal camera (stated: another profile may become the default)
leader:
  start: {x: 1.5, y: 0.0, yaw: 0.0}           # world; m, m, rad
  path:
    - {stop: 4.0}                               # s: the follower forms up 1 m behind first
    - {straight: 2.0, speed: 0.2}               # m, m/s: to (3.5, 0)
    - {arc: 1.2, radius: 0.8, speed: 0.2}       # rad (+ left), m, m/s: about (3.5, 0.8), to (4.25, 0.51)
    - {arc: -1.2, radius: 0.8, speed: 0.2}      # right, to (4.99, 1.02) heading +x: the left lane
    - {straight: 5.0, speed: 0.2}               # m, m/s: past the box, to (9.99, 1.02), then it stops
  target: {width: 0.09, height: 0.06, border: 0.015}   # m
followers:
  - name: follower0
    start: {x: 0.0, y: 0.0, yaw: 0.0}
    follow_distance: 1.0      # m
    forget_distance: 0.5      # m
camera: {width: 640, height: 480, rate_hz: 30, fx: 835.235, fy: 835.235, noise_std: 2.0, mount: {x: 0.1, z: 0.3}}
obstacles:
  # parked in the original lane past the lane change: x 5.5..6.0, y -0.3..0.5 (0.27 m clear of the
  # leader's footprint in the left lane)
  - {x: 5.75, y: 0.1, yaw: 0.0, size_x: 0.5, size_y: 0.8, height: 0.8}   # centre m, yaw rad, sizes m
background: {texture: true, distractors: 6}
