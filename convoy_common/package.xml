<?xml version="1.0"?>
<package format="2">
  <name>convoy_common</name>
  <version>0.1.0</version>
  <description>ROS-free helpers shared by the convoy packages (header-only: std, Eigen and the
    header-only angles library): parameter reading and validation with one error format
    (param_io.h, validation.h), the stage clock that times one pipeline stage's work on a camera
    frame, angle wrapping, planar poses and yaw/quaternion, point-to-polyline distance, unicycle
    integration, and the planner status that convoy_msgs/DesiredState carries.</description>
  <maintainer email="maintainers@users.noreply.convoy.example">Convoy maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>angles</depend>
  <depend>eigen</depend>
  <test_depend>gtest</test_depend>
</package>
