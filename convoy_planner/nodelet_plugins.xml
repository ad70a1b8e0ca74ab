<library path="lib/libconvoy_planner_nodelet">
  <class name="convoy_planner/PlannerNodelet" type="convoy_planner::PlannerNodelet" base_class_type="nodelet::Nodelet">
    <description>Breadcrumb path planner (thesis Ch. 4): breadcrumb + odom/tf2 in; planned_path,
      breadcrumb_markers, desired_state, desired_pose out at ~rate_hz.</description>
  </class>
</library>
