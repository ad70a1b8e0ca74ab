<?xml version="1.0"?>
<package format="2">
  <name>convoy_eval</name>
  <version>0.1.0</version>
  <description>Evaluation of the convoy stack in the simulated world (convoy_sim): the closed-loop
    rostests of the thesis's Ch. 6 experiments, convoy, lock-step, bag replay and fleet tests, and
    tracking_eval (the snake tracker on rendered images with ground truth: accuracy, benchmarks, the
    depth-error study). Not part of a robot's install: the product packages build and test without it.</description>
  <maintainer email="maintainers@users.noreply.convoy.example">Convoy maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>convoy_tracking</depend>
  <depend>convoy_sim</depend>
  <depend>libopencv-dev</depend>
  <depend>visp</depend>
  <exec_depend>convoy</exec_depend>
  <exec_depend>convoy_tools</exec_depend>
  <exec_depend>rospy</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>gtest</test_depend>
</package>
