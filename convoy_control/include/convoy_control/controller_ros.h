// ROS wrapper of the follower's controller: owns the subscriptions, publications, parameters,
// dynamic_reconfigure and diagnostics, and runs SlidingModeController once per cycle. Used by the
// nodelet and, through it, the node.
//
// Cycles (~cycle): "timer" runs at ~rate_hz on ROS time (sim time when /use_sim_time is set);
// "desired_state" runs once per desired state, at its stamp (one command per camera frame: the
// lock-step simulation needs it), with the timer kept as a watchdog that brakes when desired
// states stop for longer than timeout_s.
//
// Topics (relative to the vehicle namespace):
//   sub desired_state (convoy_msgs/DesiredState), odom (nav_msgs/Odometry),
//       snake_state (convoy_msgs/SnakeState: STATUS_LOST or ACQUIRING -> zero command),
//       leader_position (convoy_msgs/Breadcrumb: the law "pursuit" steers at it)
//   pub cmd_vel (geometry_msgs/Twist; TwistStamped with ~cmd_vel_stamped, stamp = the newest camera
//       image behind the command), controller_state (convoy_msgs/ControllerState),
//       pipeline_timing (convoy_msgs/StageTiming, stage "controller")
// Threads: the nodelet gives its single-threaded queue, so callbacks run one at a time and in
// arrival order; state_mutex_ still guards everything they share.
#pragma once

#include <convoy_common/stage_clock.h>
#include <convoy_msgs/Breadcrumb.h>
#include <convoy_msgs/DesiredState.h>
#include <convoy_msgs/SnakeState.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <diagnostic_updater/publisher.h>
#include <dynamic_reconfigure/server.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include <boost/thread/recursive_mutex.hpp>

#include <memory>
#include <mutex>
#include <string>

#include "convoy_control/ControllerConfig.h"
#include "convoy_control/control_supervisor.h"
#include "convoy_control/input_plausibility.h"
#include "convoy_control/sliding_mode_controller.h"

namespace convoy_control
{
struct RosParams
{
  double rate_hz = 30.0;          ///< control (cmd_vel) rate, Hz, >= 10 (cycle "timer"; the watchdog's rate otherwise)
  double timeout_s = 0.5;         ///< watchdog: zero command when desired state or odometry is older, s
  double camera_timeout_s = 0.3;  ///< watchdog: zero command when snake_state (once seen) is older, s
  std::string cycle = "timer";    ///< "timer" (rate_hz) | "desired_state" (one cycle per desired state)
  bool cmd_vel_stamped = false;   ///< publish geometry_msgs/TwistStamped instead of Twist

  /// Every parameter once, f(name, field, unit[, range]) (as ControllerParams::forEachParam).
  template <typename F>
  void forEachParam(F&& f)
  {
    using convoy_common::Range;
    f("rate_hz", rate_hz, "Hz", Range::closed(10.0, 1000.0));
    f("timeout_s", timeout_s, "s", Range::leftOpen(0.0, 10.0));
    f("camera_timeout_s", camera_timeout_s, "s", Range::leftOpen(0.0, 10.0));
    f("cycle", cycle, "");
    f("cmd_vel_stamped", cmd_vel_stamped, "");
  }
  /// Empty when valid, else every bad field in convoy_common/validation.h's format.
  std::string validate() const
  {
    RosParams copy = *this;
    convoy_common::ParamErrors errors;
    copy.forEachParam(errors);
    errors.checkChoice("cycle", cycle, { "timer", "desired_state" });
    return errors.str();
  }
};

class ControllerRos
{
public:
  /// Reads the parameters from pnh; throws std::invalid_argument when one is out of range.
  ControllerRos(ros::NodeHandle nh, ros::NodeHandle pnh, const std::string& name);
  /// Publishes a zero command (braking on shutdown).
  ~ControllerRos();

private:
  void desiredCallback(const convoy_msgs::DesiredState::ConstPtr& msg);
  /// Validates and keeps a desired state received at `now`. Call unlocked.
  void storeDesired(const convoy_msgs::DesiredState& msg, const ros::Time& now);
  void odomCallback(const nav_msgs::Odometry::ConstPtr& msg);
  void snakeCallback(const convoy_msgs::SnakeState::ConstPtr& msg);
  void leaderCallback(const convoy_msgs::Breadcrumb::ConstPtr& msg);
  void timerCallback(const ros::TimerEvent& event);
  /// One control cycle at `now`: supervise, control, publish cmd_vel and controller_state; with a
  /// clock, also the stage's timing. Call unlocked.
  /// now - stamp of an input, s; under input cycles an input up to timeout_s newer than the frame is 0.
  double inputAge(const ros::Time& now, const ros::Time& stamp, double timeout_s) const;
  void cycle(const ros::Time& now, const convoy_common::StageClock* clock);
  void reconfigureCallback(ControllerConfig& config, uint32_t level);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat);
  void publishZero();
  void resetInputs();
  /// The command of a cycle that refused its input: the last command one braking step closer to zero.
  ControlOutput brake(double dt_s);

  ros::NodeHandle nh_, pnh_;
  std::string name_;
  RosParams ros_params_;

  std::mutex state_mutex_;  // guards everything below (callbacks run on manager threads)
  std::unique_ptr<SlidingModeController> controller_;
  ControllerParams params_;
  bool have_desired_ = false, have_odom_ = false, have_snake_ = false;
  bool desired_invalid_ = false, odom_invalid_ = false, snake_lost_ = false;
  ros::Time desired_arrival_, odom_arrival_, last_cycle_;
  ros::Time desired_source_;   // the desired state's source_stamp (or stamp): the camera image behind it
  bool input_cycles_ = false;  // cycle == "desired_state"
  PlannerStatus planner_status_ = PlannerStatus::Idle;
  std::string desired_frame_, odom_frame_;
  Pose2D pose_;
  ControlStatus status_ = ControlStatus::STOPPED_STALE;
  ControlOutput last_output_;
  bool was_running_ = false;
  // plausibility gates (issue 14): refused inputs are counted, reported, and the follower brakes
  PlausibilityParams plausibility_;
  DesiredStateGate desired_gate_;
  OdometryGate odom_gate_;
  uint64_t desired_nonfinite_ = 0, odom_nonfinite_ = 0;  // non-finite ones, refused before the gates
  std::string last_refusal_;                             // the latest refusal, with the topic, field, value and limit

  ros::Subscriber desired_sub_, odom_sub_, snake_sub_, leader_sub_;
  bool have_leader_ = false;  // pursuit: the latest valid leader position (base_link) and its stamp
  Eigen::Vector2d leader_ = Eigen::Vector2d::Zero();
  double leader_speed_ = 0.0;  ///< the vehicle ahead's speed estimate (DesiredState.leader_speed), m/s
  double leader_accel_ =
      0.0;  ///< its acceleration along its heading (DesiredState.leader_accel, negative: braking), m/s^2
  ros::Time leader_stamp_;
  ros::Time snake_arrival_;  ///< of the latest snake_state (its stamp under input cycles)
  ros::Publisher cmd_pub_, state_pub_, timing_pub_;
  ros::Timer timer_;

  boost::recursive_mutex reconfigure_mutex_;  // dynamic_reconfigure's own server mutex
  std::unique_ptr<dynamic_reconfigure::Server<ControllerConfig>> reconfigure_;
  ControllerConfig last_config_;  // the last valid configuration: a refused change goes back to it (state_mutex_)

  diagnostic_updater::Updater diagnostics_;
  double min_freq_ = 0.0, max_freq_ = 0.0;
  std::unique_ptr<diagnostic_updater::HeaderlessTopicDiagnostic> cmd_freq_;
};

}  // namespace convoy_control
