<?xml version="1.0"?>
<package format="2">
  <name>convoy_planner</name>
  <version>0.1.0</version>
  <description>The breadcrumb path planner (thesis Ch. 4): breadcrumbs into odom, uniqueness,
    initial fill, FIFO forgetting, least-squares cubic, desired point one follow distance behind
    the leader, low-pass desired speed, propagation along arc length. ROS-free core library plus a
    nodelet (convoy_planner/PlannerNodelet) and a node.</description>
  <maintainer email="maintainers@users.noreply.convoy.example">Convoy maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>convoy_msgs</depend>
  <depend>convoy_common</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>dynamic_reconfigure</depend>
  <depend>diagnostic_updater</depend>
  <depend>eigen</depend>
  <test_depend>rostest</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>yaml-cpp</test_depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
