<?xml version="1.0"?>
<!-- Run the follower pipeline (tracker -> interface -> planner -> controller) again, offline, on a
     recorded bag: a run recorded on a robot, or one of ./convoy scenario with its record and
     record-images options.

       roslaunch convoy replay.launch bag:=/path/run.bag [name:=follower0] [rate:=1.0]

     The metrics of a simulated run again (trace.csv, metrics.json: the recorder is the simulator's):
       roslaunch convoy_eval replay_metrics.launch bag:=/path/run.bag scenario:=/path/scenario.yaml out_dir:=/tmp/replay

     rosbag play publishes /clock from the bag's time (use_sim_time). Only the pipeline's inputs are
     played (image, camera_info, odometry, tf, and ground truth and /world/state when present), so the pipeline's
     outputs come from this run, not from the bag. The commands go nowhere (no base). -->
<launch>
  <arg name="bag" default="" doc="the recorded bag (required; empty: rosbag play exits with its usage error)"/>
  <arg name="name" default="follower0"/>
  <arg name="rate" default="1.0" doc="playback speed"/>
  <arg name="law" default="path_frame_smc"/>
  <arg name="cycle" default="frame" doc="frame: planner and controller cycle once per camera frame, as in the lock-step simulation that recorded the bag; timer: at their rates (a bag recorded so)"/>
  <arg name="odom_topic" default="odom" doc="the recorded base's odometry (p2os: pose)"/>
  <arg name="quiet" default="false" doc="true: rosbag play without its progress line"/>
  <arg if="$(arg quiet)" name="play_quiet" value="-q"/>
  <arg unless="$(arg quiet)" name="play_quiet" value=""/>
  <param name="/use_sim_time" value="true"/>

  <node pkg="rosbag" type="play" name="play" required="true" output="screen"
        args="--clock $(arg play_quiet) -r $(arg rate) -d 2 $(arg bag) --topics /$(arg name)/camera/image_raw /$(arg name)/camera/camera_info
              /$(arg name)/$(arg odom_topic) /tf /tf_static /world/state /leader/base_pose_ground_truth /$(arg name)/base_pose_ground_truth"/>

  <include file="$(find convoy)/follower.launch">
    <arg name="name" value="$(arg name)"/>
    <arg name="camera" value="topic"/>
    <arg name="base" value="$(eval 'p2os' if odom_topic == 'pose' else 'sim')"/>
    <arg name="law" value="$(arg law)"/>
    <arg name="cycle" value="$(arg cycle)"/>
  </include>
</launch>
