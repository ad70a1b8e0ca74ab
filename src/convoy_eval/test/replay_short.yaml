# A short run for the replay rostest (launch/test/replay.test): the follower forms up, the leader
# drives off round the thesis's circle at 0.3 m/s. Recorded with the camera images, then replayed.
name: replay_short
duration_s: 10              # s of sim time
rate_factor: 1.0
seed: 5
leader:
  start: {x: 1.5, y: 0.0, yaw: 0.0}
  path:
    - {stop: 4.0}                               # s
    - {arc: 2.0, radius: 2.75, speed: 0.3}      # rad, m, m/s: still driving at the end
  target: {width: 0.09, height: 0.06, border: 0.015}
followers:
  - name: follower0
    start: {x: 0.0, y: 0.0, yaw: 0.0}
    follow_distance: 1.0
    forget_distance: 0.5
camera: {width: 640, height: 480, rate_hz: 30, fx: 835.235, fy: 835.235, noise_std: 2.0, mount: {x: 0.1, z: 0.3}}
