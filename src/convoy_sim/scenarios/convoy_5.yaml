# A convoy of five round an urban corner: the leader and four followers, each following the vehicle
# directly ahead with its own camera only. The leader drives along a street, turns left round a
# building that stands inside the corner, and on up the cross street; a follower that aims at the
# vehicle ahead instead of retracing its path cuts the corner into the building.
name: convoy_5
duration_s: 80              # s of sim time
rate_factor: max            # lock-step, as fast as the machine allows (--rate-factor 1 to watch it)
seed: 21
leader:
  start: {x: 6.0, y: 0.0, yaw: 0.0}           # world; m, m, rad
  path:
    - {stop: 8.0}                               # s: the convoy forms up
    - {straight: 3.0, speed: 0.2}               # m, m/s: to (9, 0)
    - {arc: 1.5708, radius: 2.5, speed: 0.2}    # rad, m, m/s: left round (9, 2.5), to (11.5, 2.5); at 1 m behind on
                                                #   this radius the vehicle ahead is 11.5 deg off the axis (the camera sees 21)
    - {straight: 6.0, speed: 0.2}               # m, m/s: up the cross street to (11.5, 8.5)
  target: {width: 0.09, height: 0.06, border: 0.015}   # m
followers:
  - {name: follower0, start: {x: 4.5, y: 0.0, yaw: 0.0}, follow_distance: 1.0, forget_distance: 0.5}
  - {name: follower1, follows: follower0, start: {x: 3.0, y: 0.0, yaw: 0.0}, follow_distance: 1.0, forget_distance: 0.5}
  - {name: follower2, follows: follower1, start: {x: 1.5, y: 0.0, yaw: 0.0}, follow_distance: 1.0, forget_distance: 0.5}
  - {name: follower3, follows: follower2, start: {x: 0.0, y: 0.0, yaw: 0.0}, follow_distance: 1.0, forget_distance: 0.5}
camera: {width: 640, height: 480, rate_hz: 30, fx: 835.235, fy: 835.235, noise_std: 2.0, mount: {x: 0.1, z: 0.3}}
obstacles:
  # the building inside the corner: its corner (10.45, 1.05) is 0.45 m inside the leader's arc and
  # 1.05 m from the centre lines of both streets
  - {x: 8.975, y: 3.525, yaw: 0.0, size_x: 2.95, size_y: 4.95, height: 2.0}   # centre m, yaw rad, sizes m
background: {texture: true, distractors: 6}
