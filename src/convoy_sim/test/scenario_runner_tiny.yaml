# A tiny scenario for test_scenario_runner: world and bases only (no pipeline), 4 s at 4x.
name: runner_tiny
duration_s: 4.0
rate_factor: 4.0
realism: clean              # the runner's plumbing, no pipeline: the ideal camera renders fastest
leader:
  start: {x: 1.5, y: 0.0, yaw: 0.0}
  path: [{straight: 1.0, speed: 0.5}]
followers:
  - {name: follower0, start: {x: 0.0, y: 0.0, yaw: 0.0}, follow_distance: 1.0}
obstacles: [{x: 1.0, y: 2.0, size_x: 1.0, size_y: 1.0, height: 1.0}]
