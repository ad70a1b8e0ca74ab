<library path="lib/libconvoy_tracking_nodelets">
  <class name="convoy_tracking/SnakeTrackerNodelet" type="convoy_tracking::SnakeTrackerNodelet" base_class_type="nodelet::Nodelet">
    <description>Statistical pressure snake: camera/image_raw -> snake_state (+ lazy camera/image_overlay).</description>
  </class>
  <class name="convoy_tracking/InterfaceNodelet" type="convoy_tracking::InterfaceNodelet" base_class_type="nodelet::Nodelet">
    <description>Interface: snake_state + camera/camera_info -> breadcrumb at ~breadcrumb_rate_hz; service calibrate.</description>
  </class>
  <class name="convoy_tracking/PanControllerNodelet" type="convoy_tracking::PanControllerNodelet" base_class_type="nodelet::Nodelet">
    <description>Pan controller: snake_state (+ camera/camera_info, tf of the camera at the image stamp) -> pan/command (sensor_msgs/JointState, rad).</description>
  </class>
</library>
