<?xml version="1.0"?>
<!-- rviz on one follower: rviz/convoy.rviz with its topics and frames renamed for that follower
     (scripts/rviz_follower.py writes the copy under ROS_HOME and starts rviz on it).

       roslaunch convoy rviz.launch name:=follower1 [odom_frame:=follower1/odom base_frame:=follower1/base_link] -->
<launch>
  <arg name="name" default="follower0" doc="the follower's namespace"/>
  <arg name="odom_frame" default="$(arg name)/odom" doc="rviz's fixed frame"/>
  <arg name="base_frame" default="$(arg name)/base_link"/>
  <node pkg="convoy" type="rviz_follower.py" name="rviz_$(arg name)"
        args="--name $(arg name) --odom-frame $(arg odom_frame) --base-frame $(arg base_frame)"/>
</launch>
