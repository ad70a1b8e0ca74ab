<?xml version="1.0"?>
<!-- One follower: snake tracker, interface, planner and controller as nodelets in one manager per
     vehicle, so the camera image travels by shared pointer (no copy) from the camera nodelet (sim)
     or enters the manager once from the camera nodelet loaded into it (device, video).

       roslaunch convoy follower.launch name:=follower0 base:=p2os camera:=device device:=/dev/video0 \
           camera_info_url:=file:///home/pioneer/.ros/camera_info/p3dx1.yaml camera_mount:="0.1 0 0.3 0 0 0"

     base:=sim      stage-style topics: cmd_vel, odom             (convoy_sim base, stage_ros)
     base:=p2os     p2os_driver: cmd_vel, pose; motors enabled by a cmd_motor_state message (1)
     base:=rosaria  RosAria: RosAria/cmd_vel, RosAria/pose
     camera:=sim    the simulated camera (convoy_sim's vehicle_sim nodelet, started by sim_follower.launch)
     camera:=device a V4L2 camera: Debian's image_publisher nodelet in this manager (device:=, camera_info_url:=)
     camera:=video  a video file played in a loop by the same nodelet (video:=, camera_info_url:=)
     camera:=topic  another driver's topics (image:=, camera_info:=), e.g. a camera on its own process
     pan:=none|sim|p2os  a camera on a pan joint kept on the target (docs/pan.md; default none: fixed)
     Topics are in the follower's namespace: <name>/camera/image_raw, <name>/cmd_vel, ...; frames are
     the frame arguments (docs/bases.md: sim prefixes them with the name, p2os and RosAria publish
     odom -> base_link unless their frame parameters say otherwise). -->
<launch>
  <arg name="name" default="follower0" doc="the follower's namespace (and frame prefix in simulation)"/>
  <arg name="base" default="sim" doc="sim | p2os | rosaria"/>
  <arg name="camera" default="sim" doc="sim | device | video | topic (see above)"/>
  <arg name="pan" default="none" doc="none | sim | p2os: a camera on a pan joint kept on the target (docs/pan.md): sim = convoy_sim's joint (scenario camera.pan), p2os = a Canon VC-C4 through p2os_driver's ptz_control"/>
  <!-- unknown values stop roslaunch here, naming the argument (an undefined arg is roslaunch's only parse-time error) -->
  <arg name="odom_topic" value="$(eval {'sim': 'odom', 'p2os': 'pose', 'rosaria': 'RosAria/pose'}.get(base) or arg('ERROR: base:=' + base + ' is not a known base (sim | p2os | rosaria)'))"/>
  <arg name="cmd_vel_topic" value="$(eval {'sim': 'cmd_vel', 'p2os': 'cmd_vel', 'rosaria': 'RosAria/cmd_vel'}[base])"/>
  <arg name="camera_nodelet" value="$(eval camera in ('device', 'video') if camera in ('sim', 'device', 'video', 'topic') else arg('ERROR: camera:=' + camera + ' is not a known camera source (sim | device | video | topic)'))"/>

  <!-- frames: the simulator names them <name>/...; p2os and RosAria default to odom and base_link -->
  <arg name="frame_prefix" default="$(eval name + '/' if base == 'sim' else '')" doc="prefix of the default frame names"/>
  <arg name="odom_frame" default="$(arg frame_prefix)odom" doc="the base's odometry frame (p2os odom_frame_id, RosAria odom_frame)"/>
  <arg name="base_frame" default="$(arg frame_prefix)base_link" doc="the body frame (p2os base_link_frame_id, RosAria base_link_frame)"/>
  <arg name="camera_link_frame" default="$(arg frame_prefix)camera_link" doc="the camera body, x forward (camera_mount)"/>
  <arg name="camera_frame" default="$(arg frame_prefix)camera_optical_frame" doc="the image's frame_id: z forward, x right, y down (device, video)"/>
  <arg name="pan_known" value="$(eval pan in ('none', 'sim', 'p2os') or arg('ERROR: pan:=' + pan + ' is not a known pan unit (none | sim | p2os)'))"/>
  <arg name="pan_frame" default="$(arg frame_prefix)camera_pan" doc="the pan joint's frame: base_frame -> pan_frame turns with the pan (pan:=sim: the simulator publishes it; pan:=p2os: ptz_bridge.py)"/>
  <arg name="pan_axis" default="0.1 0 0.3" doc="pan:=p2os: &quot;x y z&quot; of the pan axis in base_frame, m (base_frame -> pan_frame); camera_mount is then camera_link in pan_frame"/>
  <arg name="camera_mount_parent" value="$(eval pan_frame if pan == 'p2os' else base_frame)"/>
  <arg name="camera_mount" default="" doc="&quot;x y z yaw pitch roll&quot; of camera_link in base_frame (m, rad): publish the mount tf (device, video, topic); empty: none (the interface then uses its camera_x/y/z)"/>

  <!-- camera:=device | video: Debian's image_publisher nodelet, loaded into this manager -->
  <arg name="device" default="/dev/video0" doc="camera:=device: the V4L2 device (or its index, 0)"/>
  <arg name="video" default="" doc="camera:=video: a video file (played in a loop)"/>
  <arg name="camera_info_url" default="" doc="device, video: the calibration (camera_info_manager URL, e.g. file:///path/ost.yaml); empty: image_publisher's placeholder, which the interface refuses"/>
  <arg name="camera_rate_hz" default="30" doc="device, video: frames per second"/>
  <arg name="video_file" value="$(eval video if camera != 'video' or video else arg('ERROR: camera:=video needs video:=FILE'))"/>
  <!-- camera:=topic -->
  <arg name="image" default="camera/image_raw" doc="camera:=topic: the driver's image topic"/>
  <arg name="camera_info" default="camera/camera_info" doc="camera:=topic: the driver's camera_info topic"/>
  <arg name="rviz" default="false" doc="true: rviz on this follower (its topics and frames)"/>
  <arg name="start_manager" default="true" doc="false when another launch file (the sim) started the manager"/>
  <arg name="manager" default="/$(arg name)/manager" doc="the vehicle's nodelet manager"/>
  <arg name="reverse" default="true" doc="true: the follower backs up to restore its follow distance (the thesis, a lone follower); false: never reverses (max_reverse_speed_mps 0: in a convoy the vehicle behind would see its leader back into it)"/>
  <arg name="lost_memory" default="true" doc="planner: with the target lost, follow the remembered path to one follow distance behind where the leader was last seen and stop there (docs/planner.md); false = stop at once and stay stopped until re-acquired (before issue 11)"/>
  <arg name="governor" default="" doc="empty: the controller config's (false); true: the braking governor caps the speed so the follower can always stop short of the vehicle ahead (a convoy; convoy_control/braking_governor.h)"/>
  <arg name="law" default="" doc="empty: the controller config's (path_frame_smc, improved: docs/closed_loop.md) | path_frame_smc | sliding_mode (the thesis) | pursuit (baseline: steers at the leader, no path)"/>
  <arg name="preset" default="improved" doc="improved: the configs as they are | thesis: the thesis's planner and controller, every switch that departs from it set back (config/thesis.yaml of convoy_planner and convoy_control, loaded over the configs; the arguments here still win; docs/parameters.md)"/>
  <arg name="thesis_preset" doc="'thesis' with preset:=thesis, else empty (an internal flag)" value="$(eval {'improved': '', 'thesis': 'thesis'}[preset] if preset in ('improved', 'thesis') else arg('ERROR: preset:=' + preset + ' is not a known preset (improved | thesis)'))"/>
  <arg name="follow_distance" default="" doc="planner: m behind the leader along its path (also the pursuit law's range); empty: the planner config's"/>
  <arg name="forget_distance" default="" doc="planner: crumbs this far behind the follower are forgotten, m; empty: the planner config's"/>
  <arg name="spacing" default="" doc="planner, empty: the config's | constant_distance (the thesis: follow_distance along the leader's path) | time_headway (follow_distance + time_headway * the follower's speed; issue 16, docs/spacing.md)"/>
  <arg name="time_headway" default="" doc="planner: h of spacing:=time_headway, s; empty: the config's"/>
  <arg name="brake_for_leader" default="" doc="planner, empty: the config's (false); true: while the leader is seen braking, the desired point brakes so it can stop behind where the leader will stand (issue 16's stops; docs/spacing.md)"/>
  <arg name="breadcrumb_rate_hz" default="" doc="interface: breadcrumbs per second, empty: the config's (Table 6.1: 1 Hz; the planner's cap follows every frame anyway with leader_position, docs/closed_loop.md)"/>
  <arg name="leader_position" default="" doc="planner, empty: the config's (true); true: also re-anchor the follow-distance cap on the tracker's relative position every frame (a braking leader is seen at once; false = the thesis; docs/planner.md)"/>
  <arg name="cycle" default="timer" doc="timer: planner and controller at their rate_hz; frame: one cycle of each per camera frame, at its stamp (the lock-step simulation)"/>
  <arg name="cmd_vel_stamped" default="" doc="controller, empty: the config's (false); true: geometry_msgs/TwistStamped on cmd_vel (the simulator; lock-step needs it) instead of Twist (p2os, RosAria)"/>
  <arg name="mode" default="" doc="snake colour mode: hsv | hue | value; empty: the tracking config's"/>
  <arg name="tracking_config" default="$(find convoy_tracking)/config/default.yaml"/>
  <arg name="calibration_file" default="$(find convoy_tracking)/config/calibration.yaml"/>
  <arg name="planner_config" default="$(find convoy_planner)/config/default.yaml"/>
  <arg name="planner_noise_file" default="" doc="planner: the breadcrumb noise YAML of ./convoy calibrate --noise (uniqueness_radius_m), loaded after planner_config; empty: none"/>
  <arg name="control_config" default="$(find convoy_control)/config/default.yaml"/>
  <arg name="controller_desired_state" default="desired_state" doc="the controller's desired_state input topic (the fault rostests relay the planner's through a fault injector)"/>

  <node if="$(arg start_manager)" ns="$(arg name)" pkg="nodelet" type="nodelet" name="manager" args="manager" output="screen"/>

  <group if="$(arg camera_nodelet)" ns="$(arg name)">
    <!-- publishes ~image_raw and ~camera_info: /<name>/camera/image_raw, /<name>/camera/camera_info -->
    <node pkg="nodelet" type="nodelet" name="camera" args="load image_publisher/image_publisher $(arg manager)" output="screen">
      <param name="filename" value="$(eval video_file if camera == 'video' else device)"/>
      <param name="frame_id" value="$(arg camera_frame)"/>
      <param name="publish_rate" value="$(arg camera_rate_hz)"/>
      <param name="camera_info_url" value="$(arg camera_info_url)"/>
    </node>
  </group>
  <!-- another driver's topics, for the tracker and interface in this follower's namespace -->
  <remap if="$(eval camera == 'topic')" from="/$(arg name)/camera/image_raw" to="$(arg image)"/>
  <remap if="$(eval camera == 'topic')" from="/$(arg name)/camera/camera_info" to="$(arg camera_info)"/>
  <!-- the camera mount: base_frame -> camera_link (camera_mount) -> camera_frame (optical: z forward) -->
  <group if="$(eval camera_mount != '')" ns="$(arg name)">
    <node pkg="tf2_ros" type="static_transform_publisher" name="camera_mount_tf"
          args="$(arg camera_mount) $(arg camera_mount_parent) $(arg camera_link_frame)"/>
    <node pkg="tf2_ros" type="static_transform_publisher" name="camera_optical_tf"
          args="0 0 0 -1.5707963267948966 0 -1.5707963267948966 $(arg camera_link_frame) $(arg camera_frame)"/>
  </group>
  <!-- the planner follows the base's odometry topic -->
  <remap from="/$(arg name)/odom" to="/$(arg name)/$(arg odom_topic)"/>

  <include file="$(find convoy_tracking)/launch/tracking.launch">
    <arg name="name" value="$(arg name)"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="mode" value="$(arg mode)"/>
    <arg name="config" value="$(arg tracking_config)"/>
    <arg name="calibration_file" value="$(arg calibration_file)"/>
  </include>
  <param if="$(eval breadcrumb_rate_hz != '')" name="/$(arg name)/interface/breadcrumb_rate_hz" value="$(arg breadcrumb_rate_hz)"/>
  <param name="/$(arg name)/interface/base_frame" value="$(arg base_frame)"/>
  <include file="$(find convoy_planner)/launch/planner.launch">
    <arg name="name" value="$(arg name)"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="config" value="$(arg planner_config)"/>
    <arg name="noise_file" value="$(arg planner_noise_file)"/>
    <arg name="preset_file" value="$(eval find('convoy_planner') + '/config/thesis.yaml' if thesis_preset else '')"/>
    <arg name="odom_frame" value="$(arg odom_frame)"/>
    <arg name="base_frame" value="$(arg base_frame)"/>
    <arg name="follow_distance" value="$(arg follow_distance)"/>
    <arg name="forget_distance" value="$(arg forget_distance)"/>
    <arg name="spacing" value="$(arg spacing)"/>
    <arg name="time_headway" value="$(arg time_headway)"/>
  </include>
  <include file="$(find convoy_control)/launch/control.launch">
    <arg name="name" value="$(arg name)"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="cmd_vel_topic" value="$(arg cmd_vel_topic)"/>
    <arg name="odom_topic" value="$(arg odom_topic)"/>
    <arg name="law" value="$(arg law)"/>
    <arg name="config" value="$(arg control_config)"/>
    <arg name="preset_file" value="$(eval find('convoy_control') + '/config/thesis.yaml' if thesis_preset else '')"/>
    <arg name="desired_state_topic" value="$(arg controller_desired_state)"/>
  </include>
  <!-- after the configs: these win over their files' defaults -->
  <group if="$(eval cycle == 'frame')">
    <param name="/$(arg name)/planner/cycle" value="leader_position"/>
    <param name="/$(arg name)/controller/cycle" value="desired_state"/>
  </group>
  <param if="$(eval cmd_vel_stamped != '')" name="/$(arg name)/controller/cmd_vel_stamped" value="$(arg cmd_vel_stamped)"/>
  <param unless="$(arg reverse)" name="/$(arg name)/controller/max_reverse_speed_mps" value="0.0"/>
  <param if="$(eval governor != '')" name="/$(arg name)/controller/governor" value="$(arg governor)"/>
  <param unless="$(arg lost_memory)" name="/$(arg name)/planner/lost_max_time_s" value="0.0"/>
  <param if="$(eval brake_for_leader != '')" name="/$(arg name)/planner/brake_for_leader" value="$(arg brake_for_leader)"/>
  <param if="$(eval leader_position != '')" name="/$(arg name)/planner/use_leader_position" value="$(arg leader_position)"/>
  <!-- the pursuit baseline keeps the follow distance as its range to the leader -->
  <param if="$(eval follow_distance != '')" name="/$(arg name)/controller/pursuit_distance_m" value="$(arg follow_distance)"/>
  <!-- and the governor stands the follow distance behind a leader seen braking -->
  <param if="$(eval follow_distance != '')" name="/$(arg name)/controller/governor_stop_range_m" value="$(arg follow_distance)"/>

  <!-- the pan unit (docs/pan.md): the pan controller keeps the snake's centroid centred; with p2os,
       ptz_bridge.py turns its commands into p2os_msgs/PTZState on ptz_control (std_msgs/Int32 degrees
       where p2os_msgs is not installed, as enable_motors.py does) and publishes the pan's tf -->
  <group if="$(eval pan != 'none')" ns="$(arg name)">
    <node pkg="nodelet" type="nodelet" name="pan_controller" args="load convoy_tracking/PanControllerNodelet $(arg manager)">
      <rosparam command="load" file="$(find convoy_tracking)/config/pan.yaml"/>
      <param name="base_frame" value="$(arg base_frame)"/>
    </node>
    <node if="$(eval pan == 'p2os')" pkg="convoy" type="ptz_bridge.py" name="ptz_bridge">
      <param name="base_frame" value="$(arg base_frame)"/>
      <param name="pan_frame" value="$(arg pan_frame)"/>
      <param name="pan_axis" value="$(arg pan_axis)"/>
    </node>
  </group>

  <!-- p2os starts with its motors disabled: enable them once (p2os_msgs/MotorState where
       installed, else std_msgs/Int32 for the simulated p2os contract; see docs/bases.md) -->
  <node if="$(eval base == 'p2os')" ns="$(arg name)" pkg="convoy" type="enable_motors.py" name="enable_motors"/>

  <include if="$(arg rviz)" file="$(find convoy)/rviz.launch">
    <arg name="name" value="$(arg name)"/>
    <arg name="odom_frame" value="$(arg odom_frame)"/>
    <arg name="base_frame" value="$(arg base_frame)"/>
  </include>
</launch>
