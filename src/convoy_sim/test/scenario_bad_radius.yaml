# A bad scenario for test_scenario_check: a negative arc radius.
name: bad_radius
leader:
  path:
    - {arc: 1.57, radius: -2.0, speed: 0.1}
followers: [{}]
