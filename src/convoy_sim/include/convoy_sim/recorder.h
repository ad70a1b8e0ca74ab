// The run recorder: samples ground truth, odometry and the pipeline's topics at a fixed sim rate
// into trace.csv, accumulates the metrics (convoy_sim/metrics.h) and writes metrics.json when the
// scenario's duration of sim time has passed (docs/metrics.md has the column schema).
//
// Every value is looked up by its stamp, never by when it arrived: the row at t takes, from each
// topic, the newest message stamped at or before t, and is written only once the world's state is
// `lag_s` of sim time past t, so everything stamped up to t has arrived (messages on different
// connections arrive in no fixed order). Ground truth and odometry come from /world/state, all
// vehicles at one instant. The same run therefore gives the same trace.
//
// Start-up: ~start_gate (never published) is subscribed only once every input topic has a
// publisher connected; the world waits for that subscriber before it starts the clock, so no row
// misses a topic that exists.
//
// Lock-step: ~frame_ack (std_msgs/Header) acknowledges each camera frame once its world state and
// every follower's controller_state of that frame are in; the world waits for it (its
// lockstep_observers), so the recorder never falls behind, drops a message or sees one late,
// however loaded the host: the trace is the same on every run.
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
#include <utility>
#include <vector>

#include <convoy_msgs/Breadcrumb.h>
#include <convoy_msgs/ControllerState.h>
#include <convoy_msgs/DesiredState.h>
#include <convoy_msgs/SnakeState.h>
#include <convoy_msgs/StageTiming.h>
#include <convoy_sim/CameraPose.h>
#include <convoy_sim/WorldState.h>
#include <topic_tools/shape_shifter.h>

#include "convoy_sim/metrics.h"
#include "convoy_sim/recorder_params.h"
#include "convoy_sim/scenario.h"

namespace convoy_sim
{
/// Values of one topic ordered by their stamps (s); lookups by time, not by arrival.
template <typename T>
class StampedSeries
{
public:
  void add(double t, T value)
  {
    auto it = items_.end();
    while (it != items_.begin() && std::prev(it)->first > t)
      --it;
    items_.insert(it, std::make_pair(t, std::move(value)));
  }
  /// The newest value stamped at or before t; nullptr if none.
  const T* at(double t) const
  {
    for (auto it = items_.rbegin(); it != items_.rend(); ++it)
      if (it->first <= t + 1e-9)
        return &it->second;
    return nullptr;
  }
  /// Drops what no lookup at or after t can return (keeps the newest item at or before t).
  void prune(double t)
  {
    while (items_.size() > 1 && items_[1].first <= t + 1e-9)
      items_.pop_front();
  }
  const std::deque<std::pair<double, T>>& items() const { return items_; }
  bool empty() const { return items_.empty(); }

private:
  std::deque<std::pair<double, T>> items_;
};

class Recorder
{
public:
  /// Reads the parameters from pnh, loads the scenario, opens DIR/trace.csv and subscribes.
  /// On an invalid parameter or scenario: logs the reason and ok() is false.
  Recorder(ros::NodeHandle nh, ros::NodeHandle pnh);
  ~Recorder();

  bool ok() const { return ok_; }
  /// True once metrics.json has been written (the node then exits 0).
  bool finished() const { return finished_; }

  /// The trace.csv header (column names in order).
  static std::vector<std::string> columns(const std::vector<std::string>& follower_names);

private:
  using Pose = TimedPose;
  /// A row compares values stamped at different instants: each pose is brought to the row time by
  /// its own twist (alignToTime), by at most this either way, s.
  static constexpr double kMaxAlignS = 0.1;
  static constexpr std::size_t kNoVehicle = static_cast<std::size_t>(-1);  ///< a vehicle not in the states
  struct Command
  {
    double v = 0.0, omega = 0.0;
  };
  struct FollowerState
  {
    std::string name;
    std::string follows;      // the vehicle its camera tracks
    std::size_t vehicle = 0;  // index in WorldState.vehicles (looked up on the first state)
    StampedSeries<convoy_msgs::DesiredStateConstPtr> desired;
    StampedSeries<convoy_msgs::SnakeStateConstPtr> snake;
    StampedSeries<convoy_sim::CameraPoseConstPtr> camera_pose;  // camera/pose_truth: the true camera of each image
    StampedSeries<convoy_msgs::BreadcrumbConstPtr> crumbs;
    StampedSeries<Command> cmd;
    StampedSeries<convoy_msgs::ControllerStateConstPtr> ctrl;
    ros::Time last_ctrl;  // newest controller_state stamp (frame acknowledgements)
    std::unique_ptr<FollowerMetrics> metrics;
    PipelineTiming timing;
    LeaderPath path;                        // its own ground-truth path (for a follower behind it)
    const LeaderPath* reference = nullptr;  // the path of the vehicle it follows (the leader's, or one ahead)
    std::vector<ros::Subscriber> subs;
  };

  void stateCallback(const convoy_sim::WorldStateConstPtr& msg);
  void cmdCallback(FollowerState* f, const topic_tools::ShapeShifter::ConstPtr& msg);
  void gateTimer(const ros::WallTimerEvent&);
  /// Acknowledges the oldest pending frames whose inputs are all in (lock-step).
  void ackFrames();

  /// The pose of vehicle `index` at t from the world states (aligned by its twist), truth or odometry.
  std::optional<Pose> vehicleAt(std::size_t index, double t, bool odom) const;
  void writeRow(double t, double previous_t);
  void writeProgress(double t, bool force);
  void finish(double t);

  RecorderParams params_;
  Scenario scenario_;
  MetricsParams metrics_params_;
  bool ok_ = false;
  bool finished_ = false;

  ros::NodeHandle nh_, pnh_;
  ros::Subscriber state_sub_, gate_sub_;
  ros::Publisher ack_pub_;
  std::deque<ros::Time> pending_frames_;  // frame stamps not yet acknowledged
  ros::WallTimer gate_timer_;
  std::chrono::steady_clock::time_point last_gate_log_;
  StampedSeries<convoy_sim::WorldStateConstPtr> states_;
  std::size_t leader_index_ = 0;
  bool indexed_ = false;
  LeaderPath leader_path_;
  std::vector<std::unique_ptr<FollowerState>> followers_;

  std::FILE* trace_ = nullptr;
  std::optional<double> start_t_;       // first state time, s
  std::optional<double> last_state_t_;  // latest state time, s
  long next_row_ = 0;                   // index of the next row on the grid k / rate_hz
  int progress_percent_ = -1;
  std::chrono::steady_clock::time_point wall_start_;
};

}  // namespace convoy_sim
