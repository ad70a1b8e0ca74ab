<?xml version="1.0"?>
<package format="2">
  <name>convoy_msgs</name>
  <version>0.1.0</version>
  <description>Messages and services of the convoy visual-following stack: snake state, breadcrumbs,
    desired state of the path planner, sliding-mode controller state.</description>
  <maintainer email="maintainers@users.noreply.convoy.example">Convoy maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
</package>
