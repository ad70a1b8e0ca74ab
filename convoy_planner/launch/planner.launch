<!-- The breadcrumb path planner of one follower, loaded into an existing nodelet manager.
     Topics (relative, in namespace $(arg name)): in breadcrumb, odom (+ tf); out planned_path,
     breadcrumb_markers, desired_state, desired_pose.
     manager: the manager's name as seen from inside the namespace (e.g. "manager" for
     /follower0/manager, or an absolute name). -->
<launch>
  <arg name="manager"/>
  <arg name="name" default="follower0"/>
  <arg name="odom_frame" default="$(arg name)/odom"/>
  <arg name="base_frame" default="$(arg name)/base_link"/>
  <arg name="config" default="$(find convoy_planner)/config/default.yaml"/>
  <arg name="follow_distance" default="" doc="m, overrides the config's follow_distance_m; empty: the config's"/>
  <arg name="forget_distance" default="" doc="m, overrides the config's forget_distance_m; empty: the config's"/>
  <arg name="preset_file" default="" doc="YAML loaded over the config (follower.launch preset:=thesis: config/thesis.yaml); the arguments here still win; empty: none"/>
  <arg name="noise_file" default="" doc="YAML of ./convoy calibrate --noise (the measured uniqueness_radius_m), loaded after the config; empty: the config's"/>
  <arg name="spacing" default="" doc="constant_distance | time_headway; empty: the config's spacing"/>
  <arg name="time_headway" default="" doc="s, h of time_headway; empty: the config's time_headway_s"/>

  <group ns="$(arg name)">
    <node pkg="nodelet" type="nodelet" name="planner" args="load convoy_planner/PlannerNodelet $(arg manager)"
          output="screen">
      <rosparam command="load" file="$(arg config)"/>
      <rosparam if="$(eval preset_file != '')" command="load" file="$(arg preset_file)"/>
      <rosparam if="$(eval noise_file != '')" command="load" file="$(arg noise_file)"/>
      <param name="odom_frame" value="$(arg odom_frame)"/>
      <param name="base_frame" value="$(arg base_frame)"/>
      <param if="$(eval follow_distance != '')" name="follow_distance_m" value="$(arg follow_distance)"/>
      <param if="$(eval forget_distance != '')" name="forget_distance_m" value="$(arg forget_distance)"/>
      <param if="$(eval spacing != '')" name="spacing" value="$(arg spacing)"/>
      <param if="$(eval time_headway != '')" name="time_headway_s" value="$(arg time_headway)"/>
    </node>
  </group>
</launch>
