<launch>
  <!-- The simulated world: /clock, every vehicle's base (the leader driven along the scenario's path
       primitives), /world/state, static frames and markers; lock-step or free-running. Sets
       /use_sim_time. docs/simulation.md -->
  <arg name="scenario" default="$(find convoy_sim)/scenarios/circle_2p75.yaml" doc="scenario YAML (docs/scenarios.md)"/>
  <arg name="rate_factor" default="-1" doc="sim s per wall s (lock-step: a cap), max (lock-step only), or -1: the scenario's"/>
  <arg name="lockstep" default="-1" doc="1: lock-step, 0: free-running, -1: the scenario's (the followers' pipelines must match: sim_follower.launch lockstep)"/>
  <arg name="pipeline_latency" default="-1" doc="image -> command at the wheels in lock-step, s; -1: the scenario's"/>
  <arg name="wait_for" default="[]" doc="topics that need a subscriber before the clock starts (YAML list), e.g. [/recorder/start_gate]"/>
  <arg name="observers" default="[]" doc="lock-step: topics (std_msgs/Header) on which observers acknowledge each frame, e.g. [/recorder/frame_ack]"/>
  <arg name="state_subscribers" default="-1" doc="/world/state subscribers to wait for at least; -1: one per follower (its vehicle_sim); every subscriber the master lists is waited for anyway"/>
  <arg name="error_file" default="" doc="a failed lock-step run writes its reason here too"/>
  <arg name="lockstep_timeout" default="20.0" doc="wall s a follower may take to answer one frame before the run fails"/>
  <arg name="latency_file" default="" doc="free-running: each follower's image -> command-at-the-base latency is written here (JSON)"/>
  <param name="/use_sim_time" value="true"/>

  <node pkg="convoy_sim" type="world" name="world" output="screen" required="true">
    <param name="scenario_file" value="$(arg scenario)"/>
    <param name="rate_factor" value="$(arg rate_factor)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="pipeline_latency_s" value="$(arg pipeline_latency)"/>
    <param name="state_subscribers" value="$(arg state_subscribers)"/>
    <param name="error_file" value="$(arg error_file)"/>
    <param name="latency_file" value="$(arg latency_file)"/>
    <rosparam param="wait_for_subscribers" subst_value="true">$(arg wait_for)</rosparam>
    <rosparam param="lockstep_observers" subst_value="true">$(arg observers)</rosparam>
    <rosparam command="load" file="$(find convoy_sim)/config/world.yaml"/>
    <param name="lockstep_timeout_s" value="$(arg lockstep_timeout)"/>
    <rosparam command="load" ns="leader_base" file="$(find convoy_sim)/config/base_leader.yaml"/>
    <rosparam command="load" ns="follower_base" file="$(find convoy_sim)/config/base_follower.yaml"/>
  </node>
</launch>
