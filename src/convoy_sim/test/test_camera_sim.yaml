# Scenario for the camera_sim rostests: the leader 1.5 m ahead of follower0 (the test's fake
# ground-truth publishers move it), one box off to the side, textured room with distractors.
name: test_camera_sim
duration_s: 30              # s of sim time
rate_factor: 1.0            # sim time / wall time
realism: clean              # the device contract is checked against exact geometry: the ideal camera (docs/sensing.md)
seed: 5
leader:
  start: {x: 1.5, y: 0.0, yaw: 0.0}           # world; m, m, rad
  path:
    - {stop: 30.0}                              # s
  target: {width: 0.09, height: 0.06, border: 0.015}   # m
followers:
  - name: follower0
    start: {x: 0.0, y: 0.0, yaw: 0.0}
camera: {width: 640, height: 480, rate_hz: 30, fx: 835.235, fy: 835.235, noise_std: 2.0, mount: {x: 0.1, z: 0.3}}
obstacles:
  - {x: 2.5, y: 1.2, yaw: 0.3, size_x: 0.6, size_y: 0.6, height: 0.8}   # centre m, yaw rad, sizes m
background: {texture: true, distractors: 6}
