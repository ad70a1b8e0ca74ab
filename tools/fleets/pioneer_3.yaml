# Three Pioneer 3-DX on one network: a leader driven from the station's keyboard and two followers,
# each following the vehicle ahead with its own camera. `convoy fleet tools/fleets/pioneer_3.yaml`
# on the station (the master's host), docs/fleet.md.
name: pioneer_3
machine_defaults:                   # every robot's <machine> unless it says otherwise
  user: pioneer
  env_loader: /home/pioneer/convoy/install/lib/convoy_tools/fleet_env.sh
  timeout: 20                       # s roslaunch waits for a robot's ssh
leader:
  name: leader
  base: p2os
  drive: teleop                     # teleop_twist_keyboard (from source: Debian has no teleop package) on the station
  machine: {host: p3dx-lead}
  driver: {pkg: p2os_driver, type: p2os_driver, params: {port: /dev/ttyUSB0}}
robots:
  - name: follower0
    machine: {host: p3dx-1}
    base: p2os
    camera:
      source: device
      device: /dev/video0
      camera_info_url: file:///home/pioneer/.ros/camera_info/p3dx-1.yaml   # camera_calibration's ost.yaml
      mount: "0.10 0 0.30 0 0 0"    # camera_link in base_link: x y z (m) yaw pitch roll (rad)
    follows: leader
    follow_distance: 1.0
    driver: {pkg: p2os_driver, type: p2os_driver, params: {port: /dev/ttyUSB0}}
  - name: follower1
    machine: {host: p3dx-2}
    base: rosaria
    camera:
      source: device
      camera_info_url: file:///home/pioneer/.ros/camera_info/p3dx-2.yaml
      mount: "0.12 0 0.28 0 0 0"
    follows: follower0
    follow_distance: 1.2
    driver: {pkg: rosaria, type: RosAria, params: {port: /dev/ttyS0}}
