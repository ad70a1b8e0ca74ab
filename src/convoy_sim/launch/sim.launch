<launch>
  <!-- The simulated world with one follower (roslaunch convoy_sim sim.launch scenario:=...). docs/simulation.md -->
  <arg name="scenario" default="$(find convoy_sim)/scenarios/circle_2p75.yaml" doc="scenario YAML"/>
  <arg name="rate_factor" default="-1" doc="sim s per wall s (lock-step: a cap), max, or -1: the scenario's"/>
  <arg name="lockstep" default="true" doc="lock-step (true) or free-running (false)"/>
  <arg name="name" default="follower0"/>
  <arg name="camera" default="true"/>
  <arg name="pipeline" default="true"/>
  <arg name="rviz" default="false"/>

  <include file="$(find convoy_sim)/launch/world.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="rate_factor" value="$(arg rate_factor)"/>
    <arg name="lockstep" value="$(eval 1 if lockstep else 0)"/>
  </include>
  <include file="$(find convoy_sim)/launch/sim_follower.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="name" value="$(arg name)"/>
    <arg name="camera" value="$(arg camera)"/>
    <arg name="pipeline" value="$(arg pipeline)"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
  </include>
  <include if="$(arg rviz)" file="$(find convoy)/rviz.launch">
    <arg name="name" value="$(arg name)"/>
  </include>
</launch>
