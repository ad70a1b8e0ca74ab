<library path="lib/libconvoy_sim_camera_nodelet">
  <class name="convoy_sim/CameraSimNodelet" type="convoy_sim::CameraSimNodelet" base_class_type="nodelet::Nodelet">
    <description>Simulated pinhole camera of one follower: renders the leader's plate, obstacles and a textured room
      (rgba8, 30 Hz) with CameraInfo and the plate's true pose in the optical frame.</description>
  </class>
</library>
