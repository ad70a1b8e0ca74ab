# A convoy of three: the leader, follower0 tracking the leader's plate, follower1 tracking
# follower0's. Each follower knows only what its own camera sees of the vehicle directly ahead; the
# path retraced down the convoy is the leader's. Thesis Ch. 7 ("more vehicles") in simulation.
name: convoy_3
duration_s: 60              # s of sim time
rate_factor: max            # lock-step, as fast as the machine allows (the run is the same at any rate; --rviz watches at 1)
seed: 7
leader:
  start: {x: 3.0, y: 0.0, yaw: 0.0}           # world; m, m, rad
  path:
    - {stop: 8.0}                               # s: the convoy forms up
    - {arc: 3.1416, radius: 2.75, speed: 0.2}   # rad (+ left), m, m/s: half the thesis's circle
  target: {width: 0.09, height: 0.06, border: 0.015}   # m
followers:
  - name: follower0
    start: {x: 1.5, y: 0.0, yaw: 0.0}
    follow_distance: 1.0      # m
    forget_distance: 0.5      # m
  - name: follower1
    follows: follower0        # its camera tracks follower0's plate
    start: {x: 0.0, y: 0.0, yaw: 0.0}
    follow_distance: 1.0
    forget_distance: 0.5
camera: {width: 640, height: 480, rate_hz: 30, fx: 835.235, fy: 835.235, noise_std: 2.0, mount: {x: 0.1, z: 0.3}}
