<?xml version="1.0"?>
<!-- One follower: snake tracker, interface, planner and controller as nodelets in one manager per
     vehicle, so the camera image travels by shared pointer (no copy) from the camera nodelet (sim)
     or enters the manager once from a real camera driver.

       roslaunch convoy follower.launch name:=follower0 base:=p2os camera:=real image:=/camera/image_raw

     base:=sim      stage-style topics: cmd_vel, odom             (convoy_sim base, stage_ros)
     base:=p2os     p2os_driver: cmd_vel, pose; motors enabled by a cmd_motor_state message (1)
     base:=rosaria  RosAria: RosAria/cmd_vel, RosAria/pose
     Every topic and frame is in the follower's namespace: <name>/odom, <name>/base_link, ...
-->
<launch>
  <arg name="name" default="follower0" doc="the follower's namespace and frame prefix"/>
  <arg name="base" default="sim" doc="sim | p2os | rosaria"/>
  <arg name="camera" default="sim" doc="sim: convoy_sim's camera nodelet in this manager; real: a driver's topics"/>
  <arg name="image" default="camera/image_raw" doc="camera:=real: the driver's image topic"/>
  <arg name="camera_info" default="camera/camera_info" doc="camera:=real: the driver's camera_info topic"/>
  <arg name="start_manager" default="true" doc="false when another launch file (the sim) started the manager"/>
  <arg name="manager" default="/$(arg name)/manager" doc="the vehicle's nodelet manager"/>
  <arg name="law" default="path_frame_smc" doc="path_frame_smc (improved, default: docs/closed_loop.md) | sliding_mode (the thesis) | pursuit (baseline: steers at the leader, no path)"/>
  <arg name="follow_distance" default="1.0" doc="planner: m behind the leader along its path"/>
  <arg name="forget_distance" default="0.5" doc="planner: crumbs this far behind the follower are forgotten, m"/>
  <arg name="breadcrumb_rate_hz" default="1.0" doc="interface: breadcrumbs per second (Table 6.1: 1 Hz; the planner's cap follows every frame anyway with leader_position, docs/closed_loop.md)"/>
  <arg name="leader_position" default="true" doc="planner: also re-anchor the follow-distance cap on the tracker's relative position every frame (a braking leader is seen at once; false = the thesis; docs/planner.md)"/>
  <arg name="cycle" default="timer" doc="timer: planner and controller at their rate_hz; frame: one cycle of each per camera frame, at its stamp (the lock-step simulation)"/>
  <arg name="cmd_vel_stamped" default="false" doc="controller: geometry_msgs/TwistStamped on cmd_vel (the simulator; lock-step needs it) instead of Twist (p2os, RosAria)"/>
  <arg name="mode" default="hsv" doc="snake colour mode: hsv | hue | value"/>
  <arg name="tracking_config" default="$(find convoy_tracking)/config/default.yaml"/>
  <arg name="calibration_file" default="$(find convoy_tracking)/config/calibration.yaml"/>
  <arg name="planner_config" default="$(find convoy_planner)/config/default.yaml"/>
  <arg name="control_config" default="$(find convoy_control)/config/default.yaml"/>

  <arg if="$(eval base == 'sim')" name="odom_topic" value="odom"/>
  <arg if="$(eval base == 'sim')" name="cmd_vel_topic" value="cmd_vel"/>
  <arg if="$(eval base == 'p2os')" name="odom_topic" value="pose"/>
  <arg if="$(eval base == 'p2os')" name="cmd_vel_topic" value="cmd_vel"/>
  <arg if="$(eval base == 'rosaria')" name="odom_topic" value="RosAria/pose"/>
  <arg if="$(eval base == 'rosaria')" name="cmd_vel_topic" value="RosAria/cmd_vel"/>

  <node if="$(arg start_manager)" ns="$(arg name)" pkg="nodelet" type="nodelet" name="manager" args="manager" output="screen"/>

  <!-- a real camera's topics, for the tracker and interface in this follower's namespace -->
  <remap unless="$(eval camera == 'sim')" from="/$(arg name)/camera/image_raw" to="$(arg image)"/>
  <remap unless="$(eval camera == 'sim')" from="/$(arg name)/camera/camera_info" to="$(arg camera_info)"/>
  <!-- the planner follows the base's odometry topic -->
  <remap from="/$(arg name)/odom" to="/$(arg name)/$(arg odom_topic)"/>

  <include file="$(find convoy_tracking)/launch/tracking.launch">
    <arg name="name" value="$(arg name)"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="mode" value="$(arg mode)"/>
    <arg name="config" value="$(arg tracking_config)"/>
    <arg name="calibration_file" value="$(arg calibration_file)"/>
  </include>
  <param name="/$(arg name)/interface/breadcrumb_rate_hz" value="$(arg breadcrumb_rate_hz)"/>
  <param name="/$(arg name)/planner/use_leader_position" value="$(arg leader_position)"/>
  <include file="$(find convoy_planner)/launch/planner.launch">
    <arg name="name" value="$(arg name)"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="config" value="$(arg planner_config)"/>
    <arg name="follow_distance" value="$(arg follow_distance)"/>
    <arg name="forget_distance" value="$(arg forget_distance)"/>
  </include>
  <include file="$(find convoy_control)/launch/control.launch">
    <arg name="name" value="$(arg name)"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="cmd_vel_topic" value="$(arg cmd_vel_topic)"/>
    <arg name="odom_topic" value="$(arg odom_topic)"/>
    <arg name="law" value="$(arg law)"/>
    <arg name="config" value="$(arg control_config)"/>
  </include>
  <!-- after the configs: these win over their files' defaults -->
  <group if="$(eval cycle == 'frame')">
    <param name="/$(arg name)/planner/cycle" value="leader_position"/>
    <param name="/$(arg name)/controller/cycle" value="desired_state"/>
  </group>
  <param name="/$(arg name)/controller/cmd_vel_stamped" value="$(arg cmd_vel_stamped)"/>
  <!-- the pursuit baseline keeps the follow distance as its range to the leader -->
  <param name="/$(arg name)/controller/pursuit_distance_m" value="$(arg follow_distance)"/>

  <!-- p2os starts with its motors disabled: enable them once (p2os_msgs/MotorState where
       installed, else std_msgs/Int32 for the simulated p2os contract; see docs/bases.md) -->
  <node if="$(eval base == 'p2os')" ns="$(arg name)" pkg="convoy" type="enable_motors.py" name="enable_motors"/>
</launch>
