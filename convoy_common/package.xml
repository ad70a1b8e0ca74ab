<?xml version="1.0"?>
<package format="2">
  <name>convoy_common</name>
  <version>0.1.0</version>
  <description>ROS-free helpers shared by the convoy packages (header-only, std only): parameter
    validation with one error format (validation.h), the stage
    clock that times one pipeline stage's work on a camera frame.</description>
  <maintainer email="maintainers@users.noreply.convoy.example">Convoy maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
</package>
