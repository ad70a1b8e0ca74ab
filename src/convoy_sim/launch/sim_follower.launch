<launch>
  <!-- One simulated follower: a nodelet manager in ns <name> with the vehicle's simulated devices
       (odometry and camera from the world's /world/state) and, with pipeline:=true, the follower
       pipeline. Needs the world (world.launch), which simulates every base. docs/simulation.md -->
  <arg name="scenario" default="$(find convoy_sim)/scenarios/circle_2p75.yaml" doc="scenario YAML (docs/scenarios.md)"/>
  <arg name="name" default="follower0" doc="the follower's name in the scenario = its namespace"/>
  <arg name="manager" default="/$(arg name)/manager" doc="nodelet manager (absolute name)"/>
  <arg name="camera" default="true" doc="render the camera (false: odometry only)"/>
  <arg name="pipeline" default="false" doc="also start the follower pipeline (convoy follower.launch)"/>
  <arg name="lockstep" default="true" doc="the world runs in lock-step: one planner and controller cycle per camera frame (must match the world)"/>
  <arg name="target" default="" doc="the vehicle whose plate the camera sees; empty: the scenario's follows"/>
  <arg name="realism" default="" doc="the camera's profile, clean | thesis_hardware, instead of the scenario's realism (docs/sensing.md); empty: the scenario's"/>

  <group ns="$(arg name)">
    <node pkg="nodelet" type="nodelet" name="manager" args="manager" output="screen">
      <!-- camera rendering, snake, planner and controller share it: enough threads that none waits -->
      <param name="num_worker_threads" value="6"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="vehicle_sim"
          args="load convoy_sim/VehicleSimNodelet $(arg manager)" output="screen">
      <rosparam command="load" file="$(find convoy_sim)/config/vehicle_sim.yaml"/>
      <param name="scenario_file" value="$(arg scenario)"/>
      <param name="vehicle" value="$(arg name)"/>
      <param name="camera" value="$(arg camera)"/>
      <param if="$(eval target != '')" name="target" value="$(arg target)"/>
      <param if="$(eval realism != '')" name="realism" value="$(arg realism)"/>
    </node>
  </group>

  <!-- the follower pipeline (tracker, interface, planner, controller) in the same manager -->
  <!-- pipeline arguments: empty = the component's config (convoy follower.launch) -->
  <arg name="law" default="" doc="control law (convoy_control: path_frame_smc | sliding_mode | pursuit)"/>
  <arg name="preset" default="improved" doc="improved | thesis: the thesis's planner and controller switches (convoy follower.launch preset)"/>
  <arg name="breadcrumb_rate_hz" default="" doc="interface: breadcrumbs per second (Table 6.1: 1 Hz; the planner's cap follows every frame anyway with leader_position, docs/closed_loop.md)"/>
  <arg name="leader_position" default="" doc="planner: cap on the tracker's every-frame relative position too (false = the thesis)"/>
  <arg name="reverse" default="true" doc="false: the follower never backs up (a convoy; run_scenario.py sets it for scenarios of more than one follower)"/>
  <arg name="governor" default="" doc="true: the braking governor (a convoy; run_scenario.py sets it for scenarios of more than one follower)"/>
  <arg name="lost_memory" default="true" doc="planner: follow the remembered path when the target is lost (false: stop at once, before issue 11)"/>
  <arg name="follow_distance" default="" doc="planner follow distance, m (the scenario's)"/>
  <arg name="forget_distance" default="" doc="planner forget distance, m (the scenario's)"/>
  <arg name="pan" default="none" doc="none | sim: the pan controller for a camera on the scenario's pan joint (camera.pan; docs/pan.md)"/>
  <arg name="spacing" default="" doc="planner spacing policy: constant_distance | time_headway (the scenario's time_headway: run_scenario.py sets it)"/>
  <arg name="time_headway" default="" doc="planner time headway with spacing:=time_headway, s"/>
  <arg name="brake_for_leader" default="" doc="planner: the desired point brakes with a braking leader (run_scenario.py --brake-for-leader)"/>
  <arg name="controller_desired_state" default="desired_state" doc="the controller's desired_state input (a fault injector's relay)"/>
  <include if="$(arg pipeline)" file="$(find convoy)/follower.launch">
    <arg name="name" value="$(arg name)"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="start_manager" value="false"/>
    <arg name="base" value="sim"/>
    <arg name="camera" value="sim"/>
    <arg name="law" value="$(arg law)"/>
    <arg name="preset" value="$(arg preset)"/>
    <arg name="follow_distance" value="$(arg follow_distance)"/>
    <arg name="breadcrumb_rate_hz" value="$(arg breadcrumb_rate_hz)"/>
    <arg name="leader_position" value="$(arg leader_position)"/>
    <arg name="forget_distance" value="$(arg forget_distance)"/>
    <arg name="spacing" value="$(arg spacing)"/>
    <arg name="time_headway" value="$(arg time_headway)"/>
    <arg name="brake_for_leader" value="$(arg brake_for_leader)"/>
    <arg name="cycle" value="$(eval 'frame' if lockstep else 'timer')"/>
    <arg name="cmd_vel_stamped" value="true"/>
    <arg name="reverse" value="$(arg reverse)"/>
    <arg name="governor" value="$(arg governor)"/>
    <arg name="pan" value="$(arg pan)"/>
    <arg name="lost_memory" value="$(arg lost_memory)"/>
    <arg name="controller_desired_state" value="$(arg controller_desired_state)"/>
  </include>
</launch>
