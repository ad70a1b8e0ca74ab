<library path="lib/libconvoy_control_nodelet">
  <class name="convoy_control/ControllerNodelet" type="convoy_control::ControllerNodelet"
         base_class_type="nodelet::Nodelet">
    <description>The follower's controller: desired_state + odom (+ snake_state) -> cmd_vel, controller_state.</description>
  </class>
</library>
