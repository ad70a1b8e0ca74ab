<?xml version="1.0"?>
<package format="2">
  <name>convoy_tracking</name>
  <version>0.1.0</version>
  <description>Statistical pressure snake tracker, contour moments and the relative-position interface
    (thesis Ch. 3) as a ROS-free core plus nodelets.</description>
  <maintainer email="maintainers@users.noreply.convoy.example">Convoy maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>std_msgs</depend>
  <depend>convoy_msgs</depend>
  <depend>convoy_common</depend>
  <depend>image_geometry</depend>
  <depend>dynamic_reconfigure</depend>
  <depend>diagnostic_updater</depend>
  <depend>tf2_ros</depend>
  <depend>camera_info_manager</depend>
  <depend>roslib</depend>
  <depend>visp</depend>
  <depend>eigen</depend>
  <depend>libopencv-dev</depend>
  <test_depend>rostest</test_depend>
  <test_depend>roslaunch</test_depend>
  <!-- placeholder_camera_info.test: Debian's image_publisher and the rest of the follower chain -->
  <test_depend>image_publisher</test_depend>
  <test_depend>nav_msgs</test_depend>
  <test_depend>convoy_planner</test_depend>
  <test_depend>convoy_control</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>yaml-cpp</test_depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
    <nodelet plugin="${prefix}/test/test_nodelet_plugins.xml"/>
  </export>
</package>
