# The leader drives around a box at the inside of a left corner, under changing light: a follower
# that aims at the leader instead of retracing its path cuts the corner and hits the box
# (clearance <= 0, a collision in metrics.json). The light dims to 60 % and recovers.
name: corner_obstacle
duration_s: 45              # s of sim time
rate_factor: max            # lock-step, as fast as the machine allows (the run is the same at any rate; --rviz watches at 1)
seed: 4
leader:
  start: {x: 1.5, y: 0.0, yaw: 0.0}           # world; m, m, rad
  path:
    - {stop: 3.0}                               # s
    - {straight: 3.0, speed: 0.2}               # m, m/s: to (4.5, 0)
    - {arc: 1.5708, radius: 1.0, speed: 0.2}    # rad, m, m/s: left turn about (4.5, 1.0), to (5.5, 1.0)
    - {straight: 2.0, speed: 0.2}               # m, m/s: to (5.5, 3.0)
  target: {width: 0.09, height: 0.06, border: 0.015}   # m
followers:
  - name: follower0
    start: {x: 0.0, y: 0.0, yaw: 0.0}
    follow_distance: 1.0      # m
    forget_distance: 0.5      # m
camera: {width: 640, height: 480, rate_hz: 30, fx: 835.235, fy: 835.235, noise_std: 2.0, mount: {x: 0.1, z: 0.3}}
lighting: [{t: 0, gain: 1.0}, {t: 15, gain: 1.0}, {t: 22, gain: 0.6}, {t: 32, gain: 1.0}]   # s, gain
obstacles:
  # inside the corner: its nearest corner (4.4, 1.1) is 0.86 m inside the leader's arc
  - {x: 4.0, y: 1.5, yaw: 0.0, size_x: 0.8, size_y: 0.8, height: 0.8}   # centre m, yaw rad, sizes m
background: {texture: true, distractors: 6}
