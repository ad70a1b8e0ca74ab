<library path="lib/libconvoy_sim_base">
  <class name="convoy_sim/BaseSimNodelet" type="convoy_sim::BaseSimNodelet" base_class_type="nodelet::Nodelet">
    <description>Simulated Pioneer 3-DX class differential-drive base (stage_ros or p2os topic contract).</description>
  </class>
</library>
