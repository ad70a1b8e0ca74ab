// ROS wrapper of one simulated follower's on-board devices (docs/simulation.md, docs/camera.md):
// what a real robot's base driver and camera driver would publish, computed from the world's state.
//
//   sub  /world/state (convoy_sim/WorldState)      every vehicle at one instant (param state_topic)
//   pub  odom (nav_msgs/Odometry)                  frame <vehicle>/odom, child <vehicle>/base_link (param odom_topic)
//   pub  base_pose_ground_truth (nav_msgs/Odometry) frame world
//   tf   <vehicle>/odom -> <vehicle>/base_link; (static) base_link -> camera_link -> camera_optical_frame
//        with camera.pan enabled: base_link -> camera_pan (the pan at every image stamp), (static) camera_pan
//        -> camera_link -> camera_optical_frame; sub pan/command, pub pan/state (sensor_msgs/JointState, rad)
//        and pan/ack (std_msgs/Header: the command of that stamp arrived, for the lock-step world)
//   pub  camera/camera_info (with the lens distortion D), camera/image_raw (rgba8, a new message per frame),
//        camera/target_truth (the plate in the camera's true optical frame at the exposure's middle)
//        camera/pose_truth (convoy_sim/CameraPose: that optical frame in the world, and the exposure's middle)
//   pub  pipeline_timing (convoy_msgs/StageTiming, stage "camera")  render time of each frame
//
// For every state, in this order: tf, odometry, ground truth; when the state is a camera frame,
// camera_info then the image. Loaded into the follower's nodelet manager, every one of these
// reaches the pipeline's nodelets in that order (intra-process publish queues each message before
// returning, and each nodelet's queue runs in order), so the tracker, planner and controller see
// the odometry and tf of a frame's instant before the frame itself: runs are repeatable. (That holds
// for messages published as shared pointers, which is why tf goes out as one here, not through
// tf2_ros::TransformBroadcaster: a message published by value is serialised and delivered later.)
#pragma once

#include <convoy_sim/WorldState.h>
#include <convoy_sim/pan_joint.h>
#include <convoy_sim/sim_camera.h>
#include <convoy_sim/vehicle_sim_params.h>

#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <memory>
#include <string>

namespace convoy_sim
{
/// Reads VehicleSimParams from the private node handle (scenario_file + vehicle, then overrides).
/// Throws ScenarioError / std::invalid_argument with a message naming the parameter.
VehicleSimParams loadVehicleSimParams(const ros::NodeHandle& pnh);

class VehicleSimRos
{
public:
  /// nh: the vehicle's namespace (topics); pnh: private parameters. Throws on bad parameters.
  VehicleSimRos(ros::NodeHandle nh, ros::NodeHandle pnh);

private:
  // runs on the nodelet's single-threaded queue (states in order)
  void stateCallback(const convoy_sim::WorldState::ConstPtr& msg);
  void publishOdometry(const convoy_sim::WorldState& s, const convoy_sim::VehicleState& self);
  void renderFrame(const convoy_sim::WorldState& s, std::size_t self);
  void publishStaticTf();
  /// pan/command (sensor_msgs/JointState: position[0] the absolute pan, rad, + left), on the nodelet's queue
  void panCallback(const sensor_msgs::JointState::ConstPtr& msg);
  /// tf base_link -> pan frame and pan/state at `stamp` (the pan at the image stamp)
  void publishPan(const ros::Time& stamp);

  VehicleSimParams params_;
  std::unique_ptr<SimCamera> camera_;
  std::unique_ptr<PanJoint> pan_;  ///< scenario camera.pan.enabled; null: the fixed camera
  ros::Subscriber pan_sub_;
  ros::Publisher pan_state_pub_, pan_ack_pub_;
  ros::Subscriber state_sub_;
  ros::Publisher odom_pub_, truth_pub_, image_pub_, info_pub_, target_pub_, camera_pose_pub_, timing_pub_, tf_pub_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  ros::Time last_stamp_;
  bool warned_missing_ = false;
};

}  // namespace convoy_sim
