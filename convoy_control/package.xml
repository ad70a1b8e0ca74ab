<?xml version="1.0"?>
<package format="2">
  <name>convoy_control</name>
  <version>0.1.0</version>
  <description>The follower's controller (thesis Ch. 5): the faithful integral sliding mode law
    (sliding_mode) and an improved path-frame sliding mode law (path_frame_smc), with speed,
    turn-rate and acceleration limits, anti-windup and a watchdog; ROS-free core library plus a
    nodelet (convoy_control/ControllerNodelet) and a node.</description>
  <maintainer email="maintainers@users.noreply.convoy.example">Convoy maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>convoy_msgs</depend>
  <depend>convoy_common</depend>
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
