# The closed-loop fault rostest (faults.test, issue 14): one follower behind a leader that drives on
# the thesis's 2.75 m circle at 0.2 m/s for the whole run, while faults are injected into the running
# follower (the injection times are faults.test's parameters, docs/robustness.md).
name: faults_circle
duration_s: 75              # s of sim time
rate_factor: 1.0            # lock-step, capped at real time: the frames a silenced camera does not take
                            # are not waited for, and the controller's watchdog runs on its timer
seed: 5
leader:
  start: {x: 1.5, y: 0.0, yaw: 0.0}           # world; m, m, rad
  path:
    - {stop: 6.0}                               # s: the follower forms up 1 m behind first
    - {arc: 5.2, radius: 2.75, speed: 0.2}      # rad (+ left), m, m/s: 14.3 m, driving until the end
  target: {width: 0.09, height: 0.06, border: 0.015}   # m
followers:
  - name: follower0
    start: {x: 0.0, y: 0.0, yaw: 0.0}
    follow_distance: 1.0      # m
    forget_distance: 0.5      # m
camera: {width: 640, height: 480, rate_hz: 30, fx: 835.235, fy: 835.235, noise_std: 2.0, mount: {x: 0.1, z: 0.3}}
