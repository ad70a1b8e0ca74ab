# Thesis Sec 6.1: a fixed, hand-held target 1.5 m ahead. The follower closes to the 1.0 m follow
# distance and stops; at t = 30 s the target is moved 1.0 m further away (at 0.1 m/s) and held
# still again; the follower follows and comes to rest at the follow distance.
name: fixed_target
duration_s: 75              # s of sim time (the last ~30 s: the target held still again)
rate_factor: max            # lock-step, as fast as the machine allows (the run is the same at any rate; --rviz watches at 1)
seed: 2
leader:
  start: {x: 1.5, y: 0.0, yaw: 0.0}           # world; m, m, rad
  path:
    - {stop: 30.0}                              # s: held still while the follower closes in
    - {straight: 1.0, speed: 0.1}               # m, m/s: moved 1.0 m further away
  target: {width: 0.09, height: 0.06, border: 0.015}   # m
followers:
  - name: follower0
    start: {x: 0.0, y: 0.0, yaw: 0.0}
    follow_distance: 1.0      # m
    forget_distance: 0.5      # m
camera: {width: 640, height: 480, rate_hz: 30, fx: 835.235, fy: 835.235, noise_std: 2.0, mount: {x: 0.1, z: 0.3}}
target_jitter: {roll_deg: 1.0, pitch_deg: 1.0, yaw_deg: 1.0, period_s: 4.0}   # held by hand
