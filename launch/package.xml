<?xml version="1.0"?>
<package format="2">
  <name>convoy</name>
  <version>0.1.0</version>
  <description>The convoy stack's shared launch files and rviz configuration: one follower per vehicle
    (snake tracker, interface, planner, controller as nodelets in one manager), bases sim|p2os|rosaria,
    bag replay, and the closed-loop rostests of the thesis's Ch. 6 experiments.</description>
  <maintainer email="convoy@example.com">convoy developers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>roslaunch</build_depend>
  <exec_depend>nodelet</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>convoy_msgs</exec_depend>
  <exec_depend>convoy_tracking</exec_depend>
  <exec_depend>convoy_planner</exec_depend>
  <exec_depend>convoy_control</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>convoy_sim</test_depend>
</package>
