<library path="lib/libconvoy_sim_vehicle_nodelet">
  <class name="convoy_sim/VehicleSimNodelet" type="convoy_sim::VehicleSimNodelet" base_class_type="nodelet::Nodelet">
    <description>One simulated follower's on-board devices from the world's state: wheel odometry (odom, tf,
      ground truth) and the rendered pinhole camera (rgba8 at the world's frame instants, CameraInfo, the plate's
      true pose in the optical frame).</description>
  </class>
</library>
