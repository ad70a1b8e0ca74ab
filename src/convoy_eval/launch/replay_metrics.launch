<?xml version="1.0"?>
<!-- The follower pipeline again on a bag of a simulated run (convoy replay.launch) with the simulator's
     recorder, so the replay gives trace.csv and metrics.json again (docs/metrics.md):

       roslaunch convoy_eval replay_metrics.launch bag:=/path/run.bag scenario:=/path/scenario.yaml out_dir:=/tmp/replay

     The replay itself is a product launch file (a robot's bag needs no simulator); the recorder
     reads the scenario and the world's ground truth, so it lives here, beside the simulator. -->
<launch>
  <arg name="bag" doc="the recorded bag"/>
  <arg name="scenario" doc="the scenario the bag was recorded from"/>
  <arg name="out_dir" doc="where the recorder writes trace.csv and metrics.json"/>
  <arg name="name" default="follower0"/>
  <arg name="rate" default="1.0" doc="playback speed"/>
  <arg name="law" default="path_frame_smc"/>
  <arg name="cycle" default="frame" doc="see convoy replay.launch"/>
  <arg name="odom_topic" default="odom"/>
  <arg name="quiet" default="false"/>
  <include file="$(find convoy)/replay.launch" pass_all_args="true"/>
  <node pkg="convoy_sim" type="recorder" name="recorder" output="screen">
    <param name="scenario_file" value="$(arg scenario)"/>
    <param name="out_dir" value="$(arg out_dir)"/>
  </node>
</launch>
