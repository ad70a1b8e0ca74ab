<!-- Snake tracker + interface nodelets of one follower, loaded into an existing nodelet manager
     (the one the camera runs in, so the image passes by pointer).
     Topics inside the namespace: camera/image_raw, camera/camera_info -> snake_state -> breadcrumb.
     calibration_file: the depth gain and focal length loaded here (read only: the calibrate service
     writes the user's copy under ROS_HOME, interface/user_calibration_file, which then overrides these). -->
<launch>
  <arg name="manager" default="manager" doc="nodelet manager to load into (resolved in the follower namespace, e.g. manager -> /follower0/manager)"/>
  <arg name="name" default="follower0" doc="the follower's namespace"/>
  <arg name="config" default="$(find convoy_tracking)/config/default.yaml"/>
  <arg name="calibration_file" default="$(find convoy_tracking)/config/calibration.yaml"/>
  <arg name="mode" default="" doc="hsv | hue | value; empty: the config's"/>
  <group ns="$(arg name)">
    <rosparam command="load" file="$(arg config)"/>
    <node pkg="nodelet" type="nodelet" name="snake_tracker" args="load convoy_tracking/SnakeTrackerNodelet $(arg manager)">
      <param if="$(eval mode != '')" name="mode" value="$(arg mode)"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="interface" args="load convoy_tracking/InterfaceNodelet $(arg manager)">
      <rosparam command="load" file="$(arg calibration_file)"/>
      <param name="calibration_file" value="$(arg calibration_file)"/>
    </node>
  </group>
</launch>
