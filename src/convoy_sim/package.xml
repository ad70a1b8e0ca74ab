<?xml version="1.0"?>
<package format="2">
  <name>convoy_sim</name>
  <version>0.1.0</version>
  <description>Stage-style simulated world for convoy: Pioneer 3-DX class differential-drive bases
    (stage_ros and p2os topic contracts), a leader driven along scenario path primitives carrying the
    coloured target plate, a rendered pinhole camera per follower, /clock at a rate factor, scenario files,
    and the metrics recorder.</description>
  <maintainer email="maintainers@users.noreply.convoy.example">Convoy maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_eigen</depend>
  <depend>tf2_msgs</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>convoy_msgs</depend>
  <depend>convoy_common</depend>
  <depend>topic_tools</depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>libopencv-dev</depend>
  <depend>libjpeg</depend>
  <!-- sim_follower.launch runs the follower pipeline (convoy follower.launch); sim.launch rviz -->
  <exec_depend>convoy</exec_depend>
  <exec_depend>rviz</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>roslaunch</test_depend>
  <!-- test_scenario_runner: the scenario runner of convoy_tools against the world -->
  <test_depend>convoy_tools</test_depend>
  <test_depend>gtest</test_depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins_base.xml"/>
    <nodelet plugin="${prefix}/nodelet_plugins_vehicle.xml"/>
  </export>
</package>
