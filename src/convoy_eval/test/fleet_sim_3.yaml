# A simulated fleet of three on "machines" addressed as localhost (roslaunch runs those without ssh):
# the leader driven by the leader_path node, follower0 following it, follower1 following follower0.
# The rostest fleet.test brings it up with `convoy fleet`; docs/fleet.md.
name: fleet_sim_3
simulation:
  scenario: fleet_3.yaml          # beside this file: convoy_3's vehicles, leader.mode cmd_vel
  lockstep: true                  # the followers' loop latency modelled, not left to this machine's load
leader:
  drive: path                     # leader_path.py on the leader's machine, open loop on /leader/cmd_vel
  machine: {host: localhost}
  start_delay_s: 6.0              # s of sim time: the followers form up first
  path:
    - {straight: 0.6, speed: 0.2}
    - {arc: 1.0, radius: 2.75, speed: 0.2}
robots:
  - name: follower0
    machine: {host: 127.0.0.1}
    follows: leader
    follow_distance: 1.0
  - name: follower1
    machine: {host: 127.0.0.2}
    follows: follower0
    follow_distance: 1.0
