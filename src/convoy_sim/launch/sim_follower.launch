<launch>
  <!-- One simulated follower: a nodelet manager in ns <name> with the simulated base and the simulated camera.
       Needs the world (world.launch) for /clock and the leader. docs/simulation.md -->
  <arg name="scenario" default="$(find convoy_sim)/../../scenarios/circle_2p75.yaml" doc="scenario YAML (docs/scenarios.md)"/>
  <arg name="name" default="follower0" doc="the follower's name in the scenario = its namespace"/>
  <arg name="manager" default="/$(arg name)/manager" doc="nodelet manager (absolute name)"/>
  <arg name="camera" default="true" doc="load the camera_sim nodelet"/>
  <arg name="pipeline" default="false" doc="also start the follower pipeline (convoy follower.launch)"/>
  <arg name="target" default="leader" doc="the vehicle whose plate the camera sees (leader, or the follower ahead in a convoy)"/>
  <arg name="other_vehicles" default="[]" doc="ground-truth topics of the other vehicles, drawn as bodies (occluders)"/>

  <group ns="$(arg name)">
    <node pkg="nodelet" type="nodelet" name="manager" args="manager" output="screen">
      <!-- camera rendering, snake, planner and controller share it: enough threads that none waits -->
      <param name="num_worker_threads" value="6"/>
    </node>

    <!-- the base is the robot, not its onboard computer: its own process, so the follower's image
         processing load never delays the simulated wheels (the camera must share the pipeline's manager) -->
    <node pkg="convoy_sim" type="base_sim" name="base_sim" output="screen">
      <rosparam command="load" file="$(find convoy_sim)/config/base_follower.yaml"/>
      <param name="odom_frame" value="$(arg name)/odom"/>
      <param name="base_frame" value="$(arg name)/base_link"/>
      <param name="world_frame" value="world"/>
      <param name="scenario_file" value="$(arg scenario)"/>
      <param name="vehicle" value="$(arg name)"/>
    </node>

    <node if="$(arg camera)" pkg="nodelet" type="nodelet" name="camera_sim"
          args="load convoy_sim/CameraSimNodelet $(arg manager)" output="screen">
      <param name="scenario_file" value="$(arg scenario)"/>
      <param name="follower" value="$(arg name)"/>
      <param name="leader_truth_topic" value="/$(arg target)/base_pose_ground_truth"/>
      <rosparam param="other_vehicle_topics" subst_value="true">$(arg other_vehicles)</rosparam>
    </node>
  </group>

  <!-- the follower pipeline (tracker, interface, planner, controller) in the same manager -->
  <arg name="law" default="path_frame_smc" doc="control law (convoy_control: path_frame_smc | sliding_mode)"/>
  <arg name="breadcrumb_rate_hz" default="1.0" doc="interface: breadcrumbs per second (Table 6.1: 1 Hz; the planner's cap follows every frame anyway with leader_position, docs/closed_loop.md)"/>
  <arg name="leader_position" default="true" doc="planner: cap on the tracker's every-frame relative position too (false = the thesis)"/>
  <arg name="follow_distance" default="1.0" doc="planner follow distance, m (the scenario's)"/>
  <arg name="forget_distance" default="0.5" doc="planner forget distance, m (the scenario's)"/>
  <include if="$(arg pipeline)" file="$(find convoy)/follower.launch">
    <arg name="name" value="$(arg name)"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="start_manager" value="false"/>
    <arg name="base" value="sim"/>
    <arg name="camera" value="sim"/>
    <arg name="law" value="$(arg law)"/>
    <arg name="follow_distance" value="$(arg follow_distance)"/>
    <arg name="breadcrumb_rate_hz" value="$(arg breadcrumb_rate_hz)"/>
    <arg name="leader_position" value="$(arg leader_position)"/>
    <arg name="forget_distance" value="$(arg forget_distance)"/>
  </include>
</launch>
