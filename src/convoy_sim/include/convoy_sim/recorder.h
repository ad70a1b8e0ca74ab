// The run recorder: samples ground truth, odometry and the pipeline's topics at a fixed sim rate
// into trace.csv, accumulates the metrics (convoy_sim/metrics.h) and writes metrics.json when the
// scenario's duration of sim time has passed (docs/metrics.md has the column schema).
//
// Threading: every callback runs in the single ros::spin() thread of the recorder node, so the
// state below needs no mutex.
#pragma once

#include <ros/ros.h>

#include <chrono>
#include <cstdio>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <convoy_msgs/Breadcrumb.h>
#include <convoy_msgs/ControllerState.h>
#include <convoy_msgs/DesiredState.h>
#include <convoy_msgs/SnakeState.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <rosgraph_msgs/Clock.h>

#include "convoy_sim/metrics.h"
#include "convoy_sim/recorder_params.h"
#include "convoy_sim/scenario.h"

namespace convoy_sim
{
class Recorder
{
public:
  /// Reads the parameters from pnh, loads the scenario, opens DIR/trace.csv and subscribes.
  /// On an invalid parameter or scenario: logs the reason and ok() is false.
  Recorder(ros::NodeHandle nh, ros::NodeHandle pnh);
  ~Recorder();

  bool ok() const
  {
    return ok_;
  }
  /// True once metrics.json has been written (the node then exits 0).
  bool finished() const
  {
    return finished_;
  }

  /// The trace.csv header (column names in order).
  static std::vector<std::string> columns(const std::vector<std::string>& follower_names);

private:
  using Pose = TimedPose;
  /// Rows compare values from topics published at different instants: each pose is brought to the
  /// row time by its own twist (alignToTime), by at most kMaxAlignS either way.
  static constexpr double kMaxAlignS = 0.1;
  static Pose at(const Pose& p, double t)
  {
    return alignToTime(p, t, kMaxAlignS);
  }
  static Pose fromOdometry(const nav_msgs::Odometry& msg);
  struct StampedPose
  {
    double t;
    Pose pose;
  };
  struct FollowerState
  {
    std::string name;
    std::optional<Pose> truth;
    std::optional<Pose> odom;
    double odom_v = NAN, odom_omega = NAN;
    std::deque<StampedPose> odom_history;
    convoy_msgs::DesiredStateConstPtr desired;
    convoy_msgs::SnakeStateConstPtr snake;
    convoy_msgs::BreadcrumbConstPtr crumb;
    double crumb_odom_x = NAN, crumb_odom_y = NAN;
    bool crumb_new = false;
    geometry_msgs::TwistConstPtr cmd;
    convoy_msgs::ControllerStateConstPtr ctrl;
    std::unique_ptr<FollowerMetrics> metrics;
    LeaderPath path;                        // its own ground-truth path (for a follower behind it)
    const LeaderPath* reference = nullptr;  // the path of the vehicle it follows (the leader's, or one ahead)
    std::vector<ros::Subscriber> subs;
  };

  void clockCallback(const rosgraph_msgs::ClockConstPtr& msg);
  void leaderCallback(const nav_msgs::OdometryConstPtr& msg);
  void truthCallback(FollowerState* f, const nav_msgs::OdometryConstPtr& msg);
  void odomCallback(FollowerState* f, const nav_msgs::OdometryConstPtr& msg);
  void crumbCallback(FollowerState* f, const convoy_msgs::BreadcrumbConstPtr& msg);

  void writeRow(double t);
  void writeProgress(double t, bool force);
  void finish(double t);

  RecorderParams params_;
  Scenario scenario_;
  MetricsParams metrics_params_;
  bool ok_ = false;
  bool finished_ = false;

  ros::Subscriber clock_sub_, leader_sub_, gate_sub_;
  std::optional<Pose> leader_;
  double leader_v_ = NAN;
  LeaderPath leader_path_;
  std::vector<std::unique_ptr<FollowerState>> followers_;

  std::FILE* trace_ = nullptr;
  std::optional<double> start_t_;        // first clock time, s
  std::optional<double> last_clock_t_;   // latest clock time, s
  long next_row_ = 0;                    // index of the next row on the grid k / rate_hz
  int progress_percent_ = -1;
  std::chrono::steady_clock::time_point wall_start_;
};

}  // namespace convoy_sim
