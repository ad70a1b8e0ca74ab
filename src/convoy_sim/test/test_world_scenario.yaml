# Short scenario for convoy_sim's world/base rostests: a straight, a left arc, a stop.
name: test_world
duration_s: 7.0
rate_factor: 4.0
realism: clean              # world and base contract, no tracking: the ideal camera renders fastest
seed: 3
leader:
  start: {x: 1.5, y: 0.0, yaw: 0.0}
  path:
    - {straight: 0.2, speed: 0.1}
    - {arc: 0.5, radius: 0.8, speed: 0.1}
    - {stop: 0.5}
followers:
  - name: follower0
    start: {x: 0.0, y: 0.5, yaw: 0.3}
