<launch>
  <!-- The simulated world: /clock, the leader (driven along the scenario's path primitives), static frames
       and markers. Sets /use_sim_time. docs/simulation.md -->
  <arg name="scenario" default="$(find convoy_sim)/../../scenarios/circle_2p75.yaml" doc="scenario YAML (docs/scenarios.md)"/>
  <arg name="rate_factor" default="-1" doc="sim s per wall s; -1: the scenario's rate_factor"/>
  <arg name="wait_for" default="[/leader/cmd_vel]" doc="topics that need a subscriber before the clock starts (YAML list)"/>
  <param name="/use_sim_time" value="true"/>

  <node pkg="convoy_sim" type="world" name="world" output="screen" required="true">
    <param name="scenario_file" value="$(arg scenario)"/>
    <param name="rate_factor" value="$(arg rate_factor)"/>
    <rosparam param="wait_for_subscribers" subst_value="true">$(arg wait_for)</rosparam>
  </node>

  <group ns="leader">
    <node pkg="convoy_sim" type="base_sim" name="base_sim" output="screen">
      <rosparam command="load" file="$(find convoy_sim)/config/base_leader.yaml"/>
      <param name="odom_frame" value="leader/odom"/>
      <param name="base_frame" value="leader/base_link"/>
      <param name="world_frame" value="world"/>
      <param name="scenario_file" value="$(arg scenario)"/>
      <param name="vehicle" value="leader"/>
    </node>
  </group>
</launch>
