<!-- convoy_control: load the follower's controller nodelet into an existing manager.
     roslaunch convoy_control control.launch manager:=follower0_manager name:=follower0
     Topics, relative to the namespace 'name': desired_state, odom, snake_state in; cmd_vel, controller_state out. -->
<launch>
  <arg name="manager" default="manager" doc="name of a running nodelet manager (resolved in the namespace 'name')"/>
  <arg name="name" default="follower0" doc="vehicle namespace"/>
  <arg name="cmd_vel_topic" default="cmd_vel" doc="where the base takes commands (p2os: cmd_vel, RosAria: RosAria/cmd_vel)"/>
  <arg name="odom_topic" default="odom" doc="the base's odometry (p2os: pose, RosAria: RosAria/pose)"/>
  <arg name="law" default="" doc="path_frame_smc | sliding_mode (the thesis) | pursuit; empty: the config's law"/>
  <arg name="config" default="$(find convoy_control)/config/default.yaml"/>
  <arg name="preset_file" default="" doc="YAML loaded over the config (follower.launch preset:=thesis: config/thesis.yaml); law:= still wins; empty: none"/>
  <arg name="desired_state_topic" default="desired_state" doc="the controller's desired_state input (a fault rostest puts a relay between the planner and it)"/>
  <group ns="$(arg name)">
    <node pkg="nodelet" type="nodelet" name="controller" args="load convoy_control/ControllerNodelet $(arg manager)"
          output="screen">
      <rosparam command="load" file="$(arg config)"/>
      <rosparam if="$(eval preset_file != '')" command="load" file="$(arg preset_file)"/>
      <param if="$(eval law != '')" name="law" value="$(arg law)"/>
      <remap from="cmd_vel" to="$(arg cmd_vel_topic)"/>
      <remap from="odom" to="$(arg odom_topic)"/>
      <remap from="desired_state" to="$(arg desired_state_topic)"/>
    </node>
  </group>
</launch>
