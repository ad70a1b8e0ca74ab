<?xml version="1.0"?>
<!-- Common closed loop of the rostests: the world, one simulated follower with the whole pipeline,
     the recorder writing out_dir/trace.csv and metrics.json, and the checker (a rostest <test>)
     declared by each scenario's .test file. -->
<launch>
  <arg name="scenario"/>
  <arg name="out_dir"/>
  <arg name="rate_factor" default="max" doc="lock-step: as fast as the machine allows"/>
  <arg name="lockstep" default="true"/>
  <arg name="law" default="path_frame_smc"/>
  <arg name="name" default="follower0"/>
  <arg name="pan" default="none" doc="none | sim: the pan controller (a scenario with camera.pan)"/>
  <arg name="realism" default="" doc="the camera: clean | thesis_hardware; empty: the scenario's realism (docs/sensing.md)"/>
  <arg name="wait_for" default="[/recorder/start_gate]" doc="topics that need a subscriber before the clock starts (the recorder's gate; faults.test adds its injector's)"/>
  <arg name="controller_desired_state" default="desired_state" doc="the controller's desired_state input (faults.test: the fault injector's relay)"/>

  <include file="$(find convoy_sim)/launch/world.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="rate_factor" value="$(arg rate_factor)"/>
    <arg name="lockstep" value="$(eval 1 if lockstep else 0)"/>
    <arg name="wait_for" value="$(arg wait_for)"/>
    <arg name="observers" value="[/recorder/frame_ack]"/>
  </include>
  <include file="$(find convoy_sim)/launch/sim_follower.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="name" value="$(arg name)"/>
    <arg name="pipeline" value="true"/>
    <arg name="law" value="$(arg law)"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
    <arg name="pan" value="$(arg pan)"/>
    <arg name="realism" value="$(arg realism)"/>
    <arg name="controller_desired_state" value="$(arg controller_desired_state)"/>
  </include>
  <node pkg="convoy_sim" type="recorder" name="recorder" output="screen">
    <param name="scenario_file" value="$(arg scenario)"/>
    <param name="out_dir" value="$(arg out_dir)"/>
    <param name="rate_hz" value="20"/>
  </node>
</launch>
