// ROS wrapper of the path planner: Breadcrumb + odom/tf2 in; planned_path, breadcrumb_markers,
// desired_state, desired_pose, pipeline_timing (stage "planner") out once per cycle. One code for
// the nodelet and the node.
//
// Cycles (~cycle): "timer" at ~rate_hz of ROS time; "leader_position" once per message on
// leader_position (the interface's relative position of every camera frame, valid or not), at its
// stamp: one desired state per frame (the lock-step simulation needs it).
// Threads: the nodelet gives its single-threaded queue, and the tf listener uses it too, so tf,
// odometry and breadcrumbs are handled one at a time in arrival order.
#pragma once

#include <convoy_common/stage_clock.h>
#include <convoy_msgs/Breadcrumb.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <dynamic_reconfigure/server.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <boost/thread/recursive_mutex.hpp>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "convoy_planner/PlannerConfig.h"
#include "convoy_planner/path_planner.h"

namespace convoy_planner
{
/// ROS-side parameters (the core's are in PlannerParams).
struct RosParams
{
  double rate_hz = 30.0;                 ///< planner cycle and output rate, (0, 1000] Hz
  std::string odom_frame = "odom";       ///< the follower's odometry frame (inertial frame N)
  std::string base_frame = "base_link";  ///< the follower's body frame
  int path_samples = 50;                 ///< poses in planned_path, [2, 10000]
  double tf_wait_s = 0.5;                ///< a crumb waits this long for its tf before it is dropped, [0, 10] s
  double odom_timeout_s = 0.5;      ///< odometry older than this is not used for the follower's position, (0, 60] s
  bool use_leader_position = true;  ///< also subscribe leader_position (the tracker's relative position every
                                    ///< frame) and re-anchor the follow-distance cap on it (PathPlanner::observeLeader)
  std::string cycle = "timer";      ///< "timer" (rate_hz) | "leader_position" (one cycle per leader_position message)

  /// Empty when valid, else every bad field in convoy_common/validation.h's format.
  std::string validate() const;

  /// Every parameter once, f(name, field, unit[, range]) (as PlannerParams::forEachParam).
  template <typename F>
  void forEachParam(F&& f)
  {
    using convoy_common::Range;
    f("rate_hz", rate_hz, "Hz", Range::leftOpen(0.0, 1000.0));
    f("odom_frame", odom_frame, "");
    f("base_frame", base_frame, "");
    f("path_samples", path_samples, "", Range::closed(2, 10000));
    f("tf_wait_s", tf_wait_s, "s", Range::closed(0.0, 10.0));
    f("odom_timeout_s", odom_timeout_s, "s", Range::leftOpen(0.0, 60.0));
    f("use_leader_position", use_leader_position, "");
    f("cycle", cycle, "");
  }
};

class PlannerRos
{
public:
  /// nh: the vehicle's namespace (topics); pnh: private (parameters). Throws on invalid parameters.
  PlannerRos(ros::NodeHandle nh, ros::NodeHandle pnh, const std::string& name);

private:
  struct Pose2
  {
    Eigen::Vector2d p = Eigen::Vector2d::Zero();
    double yaw = 0.0;
  };

  void crumbCallback(const convoy_msgs::BreadcrumbConstPtr& msg);  // subscriber thread(s)
  void leaderPositionCallback(const convoy_msgs::BreadcrumbConstPtr& msg);
  void odomCallback(const nav_msgs::OdometryConstPtr& msg);  // subscriber thread(s)
  void timerCallback(const ros::TimerEvent& ev);             // timer thread
  /// One planner cycle at `now` (the newest camera image behind it: `source`). Call with planner_mutex_ held.
  void cycle(const ros::Time& now, const ros::Time& source);
  void reconfigure(PlannerConfig& config, uint32_t level);  // dynamic_reconfigure thread
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat);

  // with planner_mutex_ held
  void processPending(const ros::Time& now);
  bool lookupPose(const std::string& frame, const ros::Time& stamp, geometry_msgs::TransformStamped* tf,
                  std::string* error) const;
  Pose2 currentFollower(const ros::Time& now) const;
  /// A breadcrumb-type message's position in odom, and the follower's pose, at its stamp (tf); false
  /// with *error when a transform is not there (yet).
  bool toOdom(const convoy_msgs::Breadcrumb& msg, Eigen::Vector2d* position, Pose2* follower, std::string* error) const;
  void publish(const PathPlanner::Output& out, const ros::Time& now, const ros::Time& source);
  void publishPath(const ros::Time& now);
  void publishMarkers(const ros::Time& now, const PathPlanner::Output& out);

  ros::NodeHandle nh_, pnh_;
  std::vector<std::string> known_params_;  // every private parameter name read (before ros_params_, planner_)
  std::string name_;
  RosParams ros_params_;

  std::mutex planner_mutex_;  // protects planner_, pending_, odom state, counters
  PathPlanner planner_;
  std::deque<convoy_msgs::BreadcrumbConstPtr> pending_;  // crumbs waiting for their tf
  bool have_odom_ = false;
  ros::Time odom_stamp_;
  Pose2 odom_pose_;
  ros::Time last_cycle_;
  ros::Time source_;           // newest stamp of a breadcrumb or leader position received (DesiredState.source_stamp)
  bool input_cycles_ = false;  // cycle == "leader_position"
  std::size_t rejected_nonfinite_ = 0, rejected_tf_ = 0, not_unique_ = 0, overflows_ = 0;

  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;

  ros::Subscriber position_sub_;
  ros::Subscriber crumb_sub_, odom_sub_;
  ros::Publisher path_pub_, markers_pub_, state_pub_, pose_pub_, timing_pub_;
  ros::Timer timer_;

  boost::recursive_mutex reconfigure_mutex_;
  std::unique_ptr<dynamic_reconfigure::Server<PlannerConfig>> reconfigure_server_;
  diagnostic_updater::Updater diagnostics_;
};

}  // namespace convoy_planner
