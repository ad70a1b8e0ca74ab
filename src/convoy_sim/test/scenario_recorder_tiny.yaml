# A tiny scenario for the recorder rostest (test_scenario_recorder.py publishes fake topics):
# 3 s of sim time, two followers (the second publishes nothing), one box.
name: recorder_tiny
duration_s: 3.0
realism: clean              # the recorder fed by fake topics: the ideal camera renders fastest
leader:
  start: {x: 1.5, y: 0.0, yaw: 0.0}
  path: [{straight: 1.5, speed: 0.5}]
followers:
  - {name: follower0, start: {x: 0.0, y: 0.0, yaw: 0.0}, follow_distance: 1.0}
  - {name: follower1, start: {x: -1.0, y: 0.0, yaw: 0.0}, follow_distance: 1.0}
obstacles: [{x: 1.0, y: 2.0, size_x: 1.0, size_y: 1.0, height: 1.0}]
