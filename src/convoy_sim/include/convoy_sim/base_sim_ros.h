// ROS wrapper of the simulated differential-drive base: stage_ros's topic contract (or p2os's)
// in the node's namespace. See docs/simulation.md "Base".
//
//   sub  cmd_vel (geometry_msgs/Twist)        [stage, p2os]
//   sub  cmd_motor_state (std_msgs/Int32)     [p2os: 1 enables the motors; they start disabled]
//   pub  odom (nav_msgs/Odometry)             [stage]  frame odom_frame, child base_frame, twist in child
//   pub  pose (nav_msgs/Odometry)             [p2os]   same content
//   pub  motor_state (std_msgs/Int32, latched)[p2os]
//   pub  base_pose_ground_truth (nav_msgs/Odometry) frame world_frame, child base_frame
//   tf   odom_frame -> base_frame
// Integrates on ROS time (sim time under /use_sim_time) at integration_rate_hz, publishes at
// publish_rate_hz; a command is applied from the instant it arrives.
#pragma once

#include <memory>
#include <mutex>
#include <string>

#include <geometry_msgs/Twist.h>
#include <ros/ros.h>
#include <std_msgs/Int32.h>
#include <tf2_ros/transform_broadcaster.h>

#include "convoy_sim/diff_drive.h"

namespace convoy_sim
{
struct BaseSimParams
{
  DiffDriveParams drive;
  Pose2D initial_pose;  ///< true start pose in world_frame (m, m, rad)
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  std::string world_frame = "world";
  std::string contract = "stage";      ///< "stage" or "p2os"
  double publish_rate_hz = 50.0;       ///< odometry / ground truth / tf, Hz, (0, 1000]
  double integration_rate_hz = 200.0;  ///< internal integration timer, Hz, [100, 1000]
  bool publish_tf = true;
  std::string scenario_file;  ///< optional: initial pose and encoder errors from this scenario
  std::string vehicle;        ///< "leader" or a follower name (with scenario_file)

  /// Throws std::invalid_argument naming the parameter, its value and the allowed range.
  void validate() const;
};

/// Reads the drive's parameters (axle_track_m, wheel_diameter_m, limits, watchdog, encoder errors;
/// config/base_*.yaml) from nh into d, keeping d's values for absent ones.
void readDiffDriveParams(const ros::NodeHandle& nh, DiffDriveParams& d);

/// Reads BaseSimParams from the private node handle (and the scenario file if given). Throws.
BaseSimParams loadBaseSimParams(const ros::NodeHandle& pnh);

class BaseSimRos
{
public:
  /// nh: the vehicle's namespace (topics); pnh: private parameters. Throws std::exception on bad params.
  BaseSimRos(ros::NodeHandle nh, ros::NodeHandle pnh);

private:
  // All callbacks may run on any thread of the nodelet manager's pool: core_mutex_ guards the core.
  void cmdVelCallback(const geometry_msgs::Twist::ConstPtr& msg);
  void motorStateCallback(const std_msgs::Int32::ConstPtr& msg);
  void integrateTimer(const ros::TimerEvent&);
  void publishTimer(const ros::TimerEvent&);
  /// Brings the core to `now` (starting it or re-anchoring on a backwards jump). Call locked.
  bool syncTime(const ros::Time& now);
  void publishMotorState();

  BaseSimParams params_;
  ros::NodeHandle nh_, pnh_;
  std::mutex core_mutex_;  // guards core_, motors and last_stamp_
  std::unique_ptr<DiffDrive> core_;
  ros::Time last_stamp_;
  ros::Time last_published_;  // publish thread only
  ros::Subscriber cmd_sub_, motor_sub_;
  ros::Publisher odom_pub_, truth_pub_, motor_pub_;
  tf2_ros::TransformBroadcaster tf_;
  ros::Timer integrate_timer_, publish_timer_;
};

}  // namespace convoy_sim
