<!-- One encoding of zero_copy.test: in namespace enc_<name>, a test image publisher (a still plate at
     1.0 m in that encoding) and two snake trackers in the given manager, one reading in place and one
     copying every image first (~force_copy, the negative control); both publish ~view_address. -->
<launch>
  <arg name="name" doc="namespace suffix (enc_NAME)"/>
  <arg name="encoding" doc="sensor_msgs encoding the publisher sends"/>
  <arg name="padding" default="0" doc="extra bytes per row"/>
  <arg name="manager" default="/follower0/manager"/>
  <arg name="mode" default="hsv" doc="the trackers' colour mode (value for mono8)"/>
  <arg name="roi" default="[]" doc="the trackers' ~roi ([] = auto-acquire from the target colour)"/>
  <group ns="enc_$(arg name)">
    <rosparam command="load" file="$(find convoy_tracking)/config/default.yaml"/>
    <node pkg="nodelet" type="nodelet" name="pub" args="load convoy_tracking/TestImagePublisherNodelet $(arg manager)">
      <param name="rate_hz" value="10"/>
      <param name="depth_m" value="1.0"/>
      <param name="encoding" value="$(arg encoding)"/>
      <param name="row_padding_bytes" value="$(arg padding)"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="snake_tracker" args="load convoy_tracking/SnakeTrackerNodelet $(arg manager)">
      <param name="publish_view_address" value="true"/>
      <param name="mode" value="$(arg mode)"/>
      <rosparam param="roi" subst_value="true">$(arg roi)</rosparam>
    </node>
    <node pkg="nodelet" type="nodelet" name="snake_tracker_copy" args="load convoy_tracking/SnakeTrackerNodelet $(arg manager)">
      <param name="publish_view_address" value="true"/>
      <param name="force_copy" value="true"/>
      <param name="mode" value="$(arg mode)"/>
      <rosparam param="roi" subst_value="true">$(arg roi)</rosparam>
      <remap from="snake_state" to="snake_state_copy"/>
      <remap from="camera/image_overlay" to="camera/image_overlay_copy"/>
    </node>
  </group>
</launch>
