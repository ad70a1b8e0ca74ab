// The simulated world (node `world`): sim time, the leader's driver, static frames, markers.
// See docs/simulation.md "World" and "Time".
//
//   pub  /clock (rosgraph_msgs/Clock)                 fixed steps of ~step_s sim time, paced at rate_factor
//   pub  /<leader>/cmd_vel (geometry_msgs/Twist)      leader mode "path": drives the path primitives
//   sub  /<leader>/base_pose_ground_truth (Odometry)  feedback that keeps the leader on the primitives
//   tf_static world -> <leader>/odom, world -> <follower>/odom at the start poses
//   pub  ~markers (visualization_msgs/MarkerArray, latched): obstacles, the target plate, the leader's path
//   pub  ~done (std_msgs/Bool, latched): true once sim time passes duration_s (the clock keeps running)
#pragma once

#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include "convoy_sim/leader_driver.h"
#include "convoy_sim/scenario.h"

namespace convoy_sim
{
struct WorldParams
{
  std::string scenario_file;       ///< required
  double rate_factor = -1.0;       ///< sim / wall; < 0: the scenario's rate_factor; (0, 100]
  double step_s = 0.001;           ///< /clock step, s, (0, 0.01]
  double leader_cmd_rate_hz = 100; ///< leader cmd_vel rate, Hz, [10, 1000]
  std::string leader_name = "leader";
  std::string world_frame = "world";
  bool leader_feedback = true;     ///< correct the leader onto the primitives from its ground truth
  LeaderDriverParams driver;
  std::vector<std::string> wait_for_subscribers;  ///< topics that need a subscriber before the clock starts
  double startup_timeout_s = 10.0; ///< wall s to wait for them, then start anyway with a warning
  void validate() const;
};

WorldParams loadWorldParams(const ros::NodeHandle& pnh);

class WorldRos
{
public:
  WorldRos(ros::NodeHandle nh, ros::NodeHandle pnh);  ///< throws on a bad scenario / parameter
  /// Runs the clock until ROS shuts down. Call from the main thread (an AsyncSpinner serves callbacks).
  void run();

private:
  void truthCallback(const nav_msgs::Odometry::ConstPtr& msg);  // spinner thread
  void publishStatic();
  void waitForSubscribers();
  void driveLeader(double t);

  WorldParams params_;
  Scenario scenario_;
  ros::NodeHandle nh_, pnh_;
  ros::Publisher clock_pub_, cmd_pub_, markers_pub_, done_pub_;
  ros::Subscriber truth_sub_;
  std::unique_ptr<LeaderReference> reference_;
  std::deque<std::pair<double, Pose2D>> ref_history_;  // main thread only
  std::mutex truth_mutex_;  // guards truth_, truth_stamp_
  Pose2D truth_;
  double truth_stamp_ = -1.0;
};

}  // namespace convoy_sim
