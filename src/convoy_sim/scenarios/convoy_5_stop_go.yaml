# Stop-and-go with a convoy of five (leader + 4 followers), each follower tracking the vehicle
# directly ahead: the leader drives 2 m legs at 0.2, 0.4 and 0.3 m/s with 3 s stops between them.
# The test of string stability: does a gap error grow from follower to follower (the
# gap_error_ratio_* metrics, docs/metrics.md)?
name: convoy_5_stop_go
duration_s: 50              # s of sim time
rate_factor: max            # lock-step, as fast as the machine allows (--rate-factor 1 to watch it)
seed: 31
realism: clean              # not yet thesis_hardware: with it the followers stand closer after the stops, closest body gap
                            # 19.4 / 19.4 / 12.0 cm (seeds 1-3; clean 28 cm, the braking governor's design gap 29 cm):
                            # follower3 meets follower2 standing at 0.45 m/s and brakes at its 0.3 m/s^2 (docs/sensing.md
                            # "The default flip"; the stops are issue 16's)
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
  - {name: follower0, start: {x: 4.5, y: 0.0, yaw: 0.0}, follow_distance: 1.0, forget_distance: 0.5}
  - {name: follower1, follows: follower0, start: {x: 3.0, y: 0.0, yaw: 0.0}, follow_distance: 1.0, forget_distance: 0.5}
  - {name: follower2, follows: follower1, start: {x: 1.5, y: 0.0, yaw: 0.0}, follow_distance: 1.0, forget_distance: 0.5}
  - {name: follower3, follows: follower2, start: {x: 0.0, y: 0.0, yaw: 0.0}, follow_distance: 1.0, forget_distance: 0.5}
camera: {width: 640, height: 480, rate_hz: 30, fx: 835.235, fy: 835.235, noise_std: 2.0, mount: {x: 0.1, z: 0.3}}
background: {texture: true, distractors: 6}
