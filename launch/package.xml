<?xml version="1.0"?>
<package format="2">
  <name>convoy</name>
  <version>0.1.0</version>
  <description>The convoy stack's launch files: one follower per vehicle (snake tracker, interface,
    planner, controller as nodelets in one manager; bases sim|p2os|rosaria; camera sources
    sim|device|video|topic with Debian's image_publisher nodelet in the manager; frame arguments and the
    camera mount tf), the leader's open-loop path driver, bag replay, and rviz on any follower.</description>
  <maintainer email="maintainers@users.noreply.convoy.example">Convoy maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>roslaunch</build_depend>
  <exec_depend>nodelet</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>image_publisher</exec_depend>
  <exec_depend>convoy_msgs</exec_depend>
  <exec_depend>convoy_tracking</exec_depend>
  <exec_depend>convoy_planner</exec_depend>
  <exec_depend>convoy_control</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>python3-yaml</test_depend>
</package>
