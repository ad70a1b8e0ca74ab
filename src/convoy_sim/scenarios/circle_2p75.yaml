# Thesis Sec 6.2: a hand-held target carried at ~5 cm/s around a circle of radius 2.75 m.
# The follower starts 1.5 m behind the target (target parallel to its image plane), follows at
# 1.0 m with a forget distance of 0.5 m (Table 6.1). The leader first stands still for 5 s so the
# follower can initialise its breadcrumbs, then drives a quarter of the circle (86 s), then stops.
name: circle_2p75
duration_s: 100             # s of sim time
rate_factor: max            # lock-step, as fast as the machine allows (the run is the same at any rate; --rviz watches at 1)
seed: 1
leader:
  start: {x: 1.5, y: 0.0, yaw: 0.0}           # world; m, m, rad
  path:
    - {stop: 5.0}                               # s
    - {arc: 1.5708, radius: 2.75, speed: 0.05}  # rad (+ left), m, m/s
  target: {width: 0.09, height: 0.06, border: 0.015}   # m; height = gamma / f (Table 6.1)
followers:
  - name: follower0
    start: {x: 0.0, y: 0.0, yaw: 0.0}
    follow_distance: 1.0      # m
    forget_distance: 0.5      # m
camera: {width: 640, height: 480, rate_hz: 30, fx: 835.235, fy: 835.235, noise_std: 2.0, mount: {x: 0.1, z: 0.3}}
target_jitter: {roll_deg: 2.0, pitch_deg: 2.0, yaw_deg: 2.0, period_s: 4.0}   # the hand-held target
