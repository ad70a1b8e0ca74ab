# The world of the fleet rostest (fleet_sim_3.yaml): convoy_3.yaml's three vehicles, lock-step,
# the leader obeying /leader/cmd_vel (the fleet's leader_path node drives it).
name: fleet_3
duration_s: 40              # s of sim time (the fleet rostest stops the world after ~32 s)
rate_factor: 1.0            # a cap at real time (the leader_path node drives on sim time)
lockstep: true              # the world waits for each follower: the same run at any load
seed: 7
leader:
  start: {x: 3.0, y: 0.0, yaw: 0.0}           # world; m, m, rad
  mode: cmd_vel                                 # driven by the fleet's leader (leader_path)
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
