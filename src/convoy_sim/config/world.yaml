# The simulated world (node world), private parameters; docs/simulation.md. The scenario file
# (scenario_file) and the launch arguments (rate_factor, lockstep, pipeline_latency_s) are set by
# launch/world.launch; the bases' parameters are loaded into leader_base/ and follower_base/ from
# config/base_leader.yaml and config/base_follower.yaml.
state_rate_hz: 50.0          # Hz: /world/state (hence every follower's odometry and tf) between camera frames
leader_cmd_rate_hz: 100.0    # Hz: the leader's command from its reference and its true pose
reference_step_s: 0.001      # s: the leader reference's integration step
leader_feedback: true        # correct the leader onto the primitives from its true pose
leader_accel_mps2: 0.25      # m/s^2: the reference's speed ramps (below the follower's 0.3)
startup_timeout_s: 120.0     # s of wall time to wait for every node before the clock starts (lock-step: then fails; five vehicles on two loaded cores took over 30 s)
world_frame: world
leader_name: leader
