<?xml version="1.0"?>
<package format="2">
  <name>convoy_tools</name>
  <version>0.1.0</version>
  <description>The convoy command line: `convoy` (installed into the workspace's bin) and the Python
    tools behind it: scenario runs and sweeps in the simulated world, the Ch. 6 plots of a run,
    calibration of the depth gain on a robot, the fleet bring-up (one launch file, a machine per robot).
    The benchmarks and studies that write into the repository's docs/ run from the source tree only.</description>
  <maintainer email="maintainers@users.noreply.convoy.example">Convoy maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>convoy</exec_depend>
  <exec_depend>convoy_msgs</exec_depend>
  <exec_depend>convoy_tracking</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <!-- `convoy scenario` and `convoy sweep` need convoy_sim too; it is not declared, so that a robot's
       install has the command line without the simulator (the commands then say it is missing). -->
  <test_depend>rostest</test_depend>
</package>
