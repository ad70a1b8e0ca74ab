#include "convoy_control/controller_ros.h"

#include <convoy_common/param_io.h>
#include <convoy_common/validation.h>

#include "convoy_control/braking_governor.h"
#include "convoy_control/controller_conversions.h"

#include <convoy_msgs/ControllerState.h>
#include <convoy_msgs/StageTiming.h>
#include <geometry_msgs/Twist.h>
#include <geometry_msgs/TwistStamped.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace convoy_control
{
namespace
{
constexpr double kWarnPeriodS = 2.0;  // throttle of warnings in rate callbacks
}  // namespace

ControllerRos::ControllerRos(ros::NodeHandle nh, ros::NodeHandle pnh, const std::string& name)
  : nh_(nh), pnh_(pnh), name_(name), diagnostics_(nh, pnh, name)
{
  // --- parameters (config/default.yaml) ---
  std::vector<std::string> known;
  convoy_common::readParams(pnh_, &params_, &known);
  convoy_common::readParams(pnh_, &plausibility_, &known);
  convoy_common::readParams(pnh_, &ros_params_, &known);
  desired_gate_ = DesiredStateGate(plausibility_);
  odom_gate_ = OdometryGate(plausibility_);
  convoy_common::ParamErrors problems;
  problems.merge(params_.validate()).merge(plausibility_.validate()).merge(ros_params_.validate());
  // a misspelled key is an error, as an out-of-range value is: the controller would run on a default the
  // user meant to change (the error names the key and the nearest known one)
  std::vector<std::string> given;
  pnh_.getParamNames(given);
  problems.merge(convoy_common::unknownNames(convoy_common::namesUnder(given, pnh_.getNamespace()), known));
  convoy_common::throwIfInvalid(problems.str(), name_ + ": invalid parameters");
  convoy_common::writeParams(pnh_, params_);
  convoy_common::writeParams(pnh_, plausibility_);
  convoy_common::writeParams(pnh_, ros_params_);
  input_cycles_ = ros_params_.cycle == "desired_state";
  controller_ = std::make_unique<SlidingModeController>(params_);
  ROS_INFO_STREAM(name_ << ": parameters\n"
                        << params_.describe() << "\ncycle: " << ros_params_.cycle
                        << ", rate_hz: " << ros_params_.rate_hz << " Hz, timeout_s: " << ros_params_.timeout_s
                        << " s, cmd_vel " << (ros_params_.cmd_vel_stamped ? "TwistStamped" : "Twist"));

  // --- outputs first, and brake on start ---
  if (ros_params_.cmd_vel_stamped)
    cmd_pub_ = nh_.advertise<geometry_msgs::TwistStamped>("cmd_vel", 10);
  else
    cmd_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 1);
  state_pub_ = nh_.advertise<convoy_msgs::ControllerState>("controller_state", 10);
  timing_pub_ = nh_.advertise<convoy_msgs::StageTiming>("pipeline_timing", 20);
  publishZero();

  // --- diagnostics ---
  diagnostics_.setHardwareID(name_);
  min_freq_ = 0.9 * ros_params_.rate_hz;
  max_freq_ = 1.1 * ros_params_.rate_hz;
  cmd_freq_ = std::make_unique<diagnostic_updater::HeaderlessTopicDiagnostic>(
      "cmd_vel", diagnostics_, diagnostic_updater::FrequencyStatusParam(&min_freq_, &max_freq_, 0.1, 10));
  diagnostics_.add("controller", this, &ControllerRos::diagnose);

  // --- dynamic_reconfigure: start from the loaded parameters ---
  reconfigure_ = std::make_unique<dynamic_reconfigure::Server<ControllerConfig>>(reconfigure_mutex_, pnh_);
  ControllerConfig config;
  config.law = lawName(params_.law);
  config.lambda_x = params_.lambda.x();
  config.lambda_y = params_.lambda.y();
  config.lambda_theta = params_.lambda.z();
  config.k_x = params_.k.x();
  config.k_y = params_.k.y();
  config.k_theta = params_.k.z();
  config.epsilon = params_.epsilon;
  config.cutoff_hz = params_.cutoff_hz;
  config.path_lambda_theta = params_.path_lambda_theta;
  config.path_k_theta = params_.path_k_theta;
  config.cross_track_gain = params_.cross_track_gain;
  config.max_heading_offset_rad = params_.max_heading_offset_rad;
  reconfigure_->updateConfig(config);
  last_config_ = config;
  reconfigure_->setCallback([this](ControllerConfig& c, uint32_t level) { reconfigureCallback(c, level); });

  // --- inputs: the control chain is never lazy ---
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  desired_sub_ = nh_.subscribe("desired_state", 5, &ControllerRos::desiredCallback, this, hints);
  odom_sub_ = nh_.subscribe("odom", 5, &ControllerRos::odomCallback, this, hints);
  snake_sub_ = nh_.subscribe("snake_state", 5, &ControllerRos::snakeCallback, this, hints);
  // the pursuit baseline's input: the leader's relative position of every frame (convoy_tracking's interface)
  leader_sub_ = nh_.subscribe("leader_position", 5, &ControllerRos::leaderCallback, this, hints);
  timer_ = nh_.createTimer(ros::Duration(1.0 / ros_params_.rate_hz), &ControllerRos::timerCallback, this);
}

ControllerRos::~ControllerRos()
{
  timer_.stop();
  publishZero();  // braking on shutdown
}

void ControllerRos::publishZero()
{
  if (!cmd_pub_)
    return;
  if (ros_params_.cmd_vel_stamped)
  {
    auto cmd = boost::make_shared<geometry_msgs::TwistStamped>();
    cmd->header.stamp = ros::Time::now();
    cmd_pub_.publish(cmd);
  }
  else
    cmd_pub_.publish(boost::make_shared<geometry_msgs::Twist>());
}

void ControllerRos::resetInputs()
{
  have_desired_ = have_odom_ = have_snake_ = false;
  desired_invalid_ = odom_invalid_ = snake_lost_ = false;
  desired_gate_.reset();
  odom_gate_.reset();
  controller_->reset();
}

// runs on the nodelet's queue
void ControllerRos::desiredCallback(const convoy_msgs::DesiredState::ConstPtr& msg)
{
  const convoy_common::StageClock clock;
  // input cycles run at the desired state's stamp, so nothing depends on when it arrived
  const ros::Time now = input_cycles_ && !msg->header.stamp.isZero() ? msg->header.stamp : ros::Time::now();
  if (input_cycles_)
  {
    // a desired state older than the last cycle (out of order) is skipped, nothing reset: the
    // command of the last cycle stands. Further back (> 1 s) is a restarted clock: cycle() resets.
    std::lock_guard<std::mutex> lock(state_mutex_);
    if (!last_cycle_.isZero() && now < last_cycle_ && (last_cycle_ - now).toSec() < 1.0)
    {
      ROS_WARN_STREAM_THROTTLE(kWarnPeriodS, name_ << ": desired state at " << now << " older than the last cycle ("
                                                   << last_cycle_ << "): skipped");
      return;
    }
  }
  storeDesired(*msg, now);
  if (input_cycles_)
    cycle(now, &clock);
}

void ControllerRos::storeDesired(const convoy_msgs::DesiredState& msg, const ros::Time& now)
{
  std::lock_guard<std::mutex> lock(state_mutex_);
  desired_source_ = !msg.source_stamp.isZero() ? msg.source_stamp : msg.header.stamp;
  const DesiredConversion c = fromMsg(msg, now.toSec());
  if (!c.non_finite_field.empty())
  {
    ROS_WARN_STREAM_THROTTLE(kWarnPeriodS, name_ << ": desired_state." << c.non_finite_field
                                                 << " is not finite: rejected, braking until a finite one");
    desired_invalid_ = true;
    ++desired_nonfinite_;
    last_refusal_ = "desired_state." + c.non_finite_field + " not finite";
    return;
  }
  const DesiredPoint& d = c.point;
  const Verdict verdict = desired_gate_.check(d, c.has_path, have_odom_ && !odom_invalid_ ? &pose_ : nullptr);
  if (!verdict.ok)
  {
    ROS_WARN_STREAM_THROTTLE(kWarnPeriodS, name_ << ": desired_state implausible: " << verdict.reason << ": refused ("
                                                 << desired_gate_.refused()
                                                 << " so far), braking until a plausible one");
    desired_invalid_ = true;
    last_refusal_ = "desired_state: " + verdict.reason;
    return;
  }
  if (!controller_->setDesired(d))
  {
    ROS_WARN_STREAM_THROTTLE(
        kWarnPeriodS, name_ << ": desired_state stamp went backwards (" << msg.header.stamp << "): controller reset");
    controller_->reset();
    controller_->setDesired(d);
  }
  desired_invalid_ = false;
  have_desired_ = true;
  desired_arrival_ = now;
  planner_status_ = c.status;
  desired_frame_ = msg.header.frame_id;
  leader_speed_ = c.leader_speed_mps;
  leader_accel_ = c.leader_accel_mps2;
}

// runs on a manager thread
void ControllerRos::odomCallback(const nav_msgs::Odometry::ConstPtr& msg)
{
  std::lock_guard<std::mutex> lock(state_mutex_);
  Pose2D pose;
  if (!fromMsg(*msg, &pose))
  {
    ROS_WARN_STREAM_THROTTLE(kWarnPeriodS, name_ << ": odom.pose.pose has a non-finite position or an invalid "
                                                    "orientation quaternion: rejected, braking");
    odom_invalid_ = true;
    ++odom_nonfinite_;
    last_refusal_ = "odom.pose.pose not finite or no rotation";
    return;
  }
  // a zero stamp is "now"; timer cycles check the stamp's age here (input cycles age odometry by
  // its stamp against the cycle's time, in the supervisor)
  const ros::Time received = ros::Time::now();
  const double stamp_s = msg->header.stamp.isZero() ? received.toSec() : msg->header.stamp.toSec();
  const double now_s = input_cycles_ ? std::numeric_limits<double>::quiet_NaN() : received.toSec();
  const Verdict verdict = odom_gate_.check(stamp_s, now_s, pose);
  if (!verdict.ok)
  {
    ROS_WARN_STREAM_THROTTLE(kWarnPeriodS, name_ << ": odom implausible: " << verdict.reason << ": refused ("
                                                 << odom_gate_.refused() << " so far), braking");
    odom_invalid_ = true;
    last_refusal_ = "odom: " + verdict.reason;
    return;
  }
  pose_ = pose;
  odom_invalid_ = false;
  have_odom_ = true;
  // input cycles age it by its stamp (repeatable); timer cycles by its arrival
  odom_arrival_ = input_cycles_ && !msg->header.stamp.isZero() ? msg->header.stamp : ros::Time::now();
  odom_frame_ = msg->header.frame_id;
}

// runs on the nodelet's queue
void ControllerRos::leaderCallback(const convoy_msgs::Breadcrumb::ConstPtr& msg)
{
  std::lock_guard<std::mutex> lock(state_mutex_);
  if (!msg->valid || !std::isfinite(msg->position.x) || !std::isfinite(msg->position.y))
    return;  // no measurement: the pursuit's input goes stale (and the snake says lost)
  have_leader_ = true;
  leader_ = Eigen::Vector2d(msg->position.x, msg->position.y);
  leader_stamp_ = msg->header.stamp.isZero() ? ros::Time::now() : msg->header.stamp;
}

// runs on a manager thread
void ControllerRos::snakeCallback(const convoy_msgs::SnakeState::ConstPtr& msg)
{
  std::lock_guard<std::mutex> lock(state_mutex_);
  have_snake_ = true;
  // input cycles age it by its stamp (repeatable, the frame's own); timer cycles by its arrival
  snake_arrival_ = input_cycles_ && !msg->header.stamp.isZero() ? msg->header.stamp : ros::Time::now();
  // a candidate being confirmed is not the target: no measurement, like lost
  snake_lost_ = msg->status == convoy_msgs::SnakeState::STATUS_LOST ||
                msg->status == convoy_msgs::SnakeState::STATUS_ACQUIRING;
}

// runs on a manager thread
void ControllerRos::reconfigureCallback(ControllerConfig& config, uint32_t /*level*/)
{
  std::lock_guard<std::mutex> lock(state_mutex_);
  ControllerParams p = params_;
  if (!parseLaw(config.law, &p.law))
  {
    ROS_WARN_STREAM(name_ << ": reconfigure law = '" << config.law << "' unknown; keeping " << lawName(params_.law));
    config.law = lawName(params_.law);
  }
  p.lambda = Eigen::Vector3d(config.lambda_x, config.lambda_y, config.lambda_theta);
  p.k = Eigen::Vector3d(config.k_x, config.k_y, config.k_theta);
  p.epsilon = config.epsilon;
  p.cutoff_hz = config.cutoff_hz;
  p.path_lambda_theta = config.path_lambda_theta;
  p.path_k_theta = config.path_k_theta;
  p.cross_track_gain = config.cross_track_gain;
  p.max_heading_offset_rad = config.max_heading_offset_rad;
  const std::string problems = p.validate();
  if (!problems.empty())
  {
    // refused, never clamped: the server goes back to the last valid configuration (dynamic_reconfigure
    // publishes and keeps what the callback leaves in `config`)
    ROS_ERROR_STREAM(name_ << ": reconfigure refused: " << problems << "; kept the last valid configuration");
    config = last_config_;
    return;
  }
  last_config_ = config;
  params_ = p;
  controller_->setParams(params_);
  ROS_INFO_STREAM(name_ << ": reconfigured: law " << lawName(p.law) << ", lambda " << p.lambda.transpose() << ", k "
                        << p.k.transpose() << ", epsilon " << p.epsilon << ", cutoff " << p.cutoff_hz << " Hz");
}

// runs on a manager thread, at rate_hz of ROS time
void ControllerRos::timerCallback(const ros::TimerEvent&)
{
  const ros::Time now = ros::Time::now();
  if (input_cycles_)
  {
    // the watchdog of input cycles: no desired state for timeout_s -> a cycle now (it brakes: stale)
    std::unique_lock<std::mutex> lock(state_mutex_);
    const double watchdog_s = inputCycleWatchdogS(have_snake_, ros_params_.timeout_s, ros_params_.camera_timeout_s);
    const bool silent = last_cycle_.isZero() ? now.toSec() > watchdog_s : (now - last_cycle_).toSec() > watchdog_s;
    if (!silent || now.isZero())
      return;
    lock.unlock();
    cycle(now, nullptr);
    return;
  }
  const convoy_common::StageClock clock;
  cycle(now, &clock);
}

double ControllerRos::inputAge(const ros::Time& now, const ros::Time& stamp, double timeout_s) const
{
  const double age = (now - stamp).toSec();
  // an input cycle runs at its camera frame's stamp, and an input stamped after it is normal (the
  // frame's own latency; a bag replayed beside the pipeline): fresh, not a clock that went back.
  // Newer than the frame by more than the timeout is not trusted (the supervisor calls it stale).
  if (input_cycles_ && age < 0.0 && age >= -timeout_s)
    return 0.0;
  return age;
}

void ControllerRos::cycle(const ros::Time& now, const convoy_common::StageClock* clock)
{
  auto cmd = boost::make_shared<geometry_msgs::Twist>();
  auto state = boost::make_shared<convoy_msgs::ControllerState>();
  ros::Time source;
  {
    std::lock_guard<std::mutex> lock(state_mutex_);
    const double dt = last_cycle_.isZero() ? 0.0 : (now - last_cycle_).toSec();
    if (!last_cycle_.isZero() && now < last_cycle_)
    {
      ROS_WARN_STREAM(name_ << ": time went backwards (" << last_cycle_ << " -> " << now
                            << "): controller and inputs reset");
      resetInputs();
    }
    last_cycle_ = now;

    SupervisorInput in;
    in.have_desired = have_desired_;
    in.have_odom = have_odom_;
    in.desired_age_s = have_desired_ ? (now - desired_arrival_).toSec() : 0.0;
    in.odom_age_s = have_odom_ ? inputAge(now, odom_arrival_, ros_params_.timeout_s) : 0.0;
    in.desired_invalid = desired_invalid_;
    in.odom_invalid = odom_invalid_;
    in.planner_status = planner_status_;
    in.have_snake = have_snake_;
    in.snake_lost = snake_lost_;
    in.snake_age_s = have_snake_ ? inputAge(now, snake_arrival_, ros_params_.camera_timeout_s) : 0.0;
    const bool pursuit = params_.law == ControlLaw::PURSUIT;
    if (pursuit)
    {
      // the baseline steers at the leader's relative position, not at the planner's point: it runs
      // on a fresh leader position whatever the planner says
      in.have_desired = have_leader_;
      in.desired_age_s = have_leader_ ? (now - leader_stamp_).toSec() : 0.0;
      in.desired_invalid = false;
      in.planner_status = PlannerStatus::Tracking;
    }
    ControlStatus status = supervise(in, ros_params_.timeout_s, ros_params_.camera_timeout_s);

    if (!desired_frame_.empty() && !odom_frame_.empty() && desired_frame_ != odom_frame_)
      ROS_WARN_STREAM_THROTTLE(kWarnPeriodS, name_ << ": desired_state is in '" << desired_frame_ << "' but odom in '"
                                                   << odom_frame_ << "': both must be the odometry frame");
    ControlOutput out;
    if (commands(status))
    {
      // the braking governor: from this frame's range to the vehicle ahead (a range older than the
      // watchdog's timeout is none: stop)
      double cap = std::numeric_limits<double>::infinity();
      if (params_.governor)
      {
        const bool fresh = have_leader_ && std::abs((now - leader_stamp_).toSec()) <= ros_params_.timeout_s;
        const GovernorParams g = params_.governorParams();
        // the worst case assumed of the leader, and once it is seen braking, its estimated braking
        cap = fresh ? std::min(governedSpeed(leader_.norm(), leader_speed_, g),
                               brakingLeaderSpeed(leader_.norm(), leader_speed_, leader_accel_, g))
                    : 0.0;
      }
      out = pursuit ? controller_->pursue(now.toSec(), leader_) : controller_->update(now.toSec(), pose_, cap);
      if (!out.valid)
      {
        status = ControlStatus::STOPPED_INVALID;
        out = controller_->stop();
      }
    }
    else if (status == ControlStatus::STOPPED_INVALID)
      out = brake(dt);  // a refused input: decelerate to zero within the limits, not act on it
    else
      out = controller_->stop();
    if (status != status_)
    {
      if (commands(status))
        ROS_INFO_STREAM(name_ << ": " << statusName(status));
      else
        ROS_WARN_STREAM(name_ << ": " << statusName(status)
                              << (status == ControlStatus::STOPPED_INVALID ? ": braking to zero" : ": zero command"));
    }
    status_ = status;
    last_output_ = out;

    cmd->linear.x = out.v;
    cmd->angular.z = out.omega;
    // the command answers the newest camera image behind the desired state (the cycle's time if none)
    // (a watchdog's stop answers no image: stamped with the cycle's time)
    source = have_desired_ && !desired_source_.isZero() && status != ControlStatus::STOPPED_STALE &&
                     status != ControlStatus::STOPPED_CAMERA
                 ? desired_source_
                 : now;
    state->header.stamp = now;
    state->source_stamp = source;
    state->header.frame_id = !desired_frame_.empty() ? desired_frame_ : odom_frame_;
    state->law = lawName(params_.law);
    state->status = static_cast<uint8_t>(status);
    for (int i = 0; i < 3; ++i)
    {
      state->error[i] = out.error(i);
      state->error_integral[i] = out.error_integral(i);
      state->sliding_surface[i] = out.sliding_surface(i);
      state->desired_rate[i] = out.desired_rate(i);
    }
    for (int i = 0; i < 2; ++i)
    {
      state->u_eq[i] = out.u_eq(i);
      state->wheel_rates[i] = out.wheel_rates(i);
    }
    state->v = out.v;
    state->omega = out.omega;
    state->saturated = out.saturated;
  }
  if (ros_params_.cmd_vel_stamped)
  {
    auto stamped = boost::make_shared<geometry_msgs::TwistStamped>();
    stamped->header.stamp = source;
    stamped->header.frame_id = odom_frame_.empty() ? std::string() : odom_frame_;
    stamped->twist = *cmd;
    cmd_pub_.publish(stamped);
  }
  else
    cmd_pub_.publish(cmd);
  state_pub_.publish(state);
  if (clock && timing_pub_.getNumSubscribers() > 0)
  {
    auto timing = boost::make_shared<convoy_msgs::StageTiming>();
    timing->header.stamp = source;
    timing->stage = "controller";
    timing->cpu_ms = clock->cpuMs();
    timing->start_mono_s = clock->startMonoS();
    timing->end_mono_s = convoy_common::StageClock::monoS();
    timing_pub_.publish(timing);
  }
  cmd_freq_->tick();
  diagnostics_.update();
}

ControlOutput ControllerRos::brake(double dt_s)
{
  ControlOutput out = controller_->stop();
  out.v = last_output_.v;
  out.omega = last_output_.omega;
  CommandLimits limits;
  limits.max_accel_mps2 = params_.max_accel_mps2;
  limits.max_angular_accel_radps2 = params_.max_angular_accel_radps2;
  brakeStep(&out.v, &out.omega, dt_s, limits);
  return out;
}

void ControllerRos::diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat)
{
  std::lock_guard<std::mutex> lock(state_mutex_);
  using diagnostic_msgs::DiagnosticStatus;
  const unsigned char level = status_ == ControlStatus::RUNNING               ? DiagnosticStatus::OK
                              : status_ == ControlStatus::LOST_FOLLOWING_PATH ? DiagnosticStatus::WARN
                              : status_ == ControlStatus::STOPPED_IDLE        ? DiagnosticStatus::OK
                              : status_ == ControlStatus::STOPPED_CAMERA      ? DiagnosticStatus::ERROR
                                                                              : DiagnosticStatus::WARN;
  stat.summary(level, statusName(status_));
  stat.add("law", lawName(params_.law));
  stat.add("error x (m)", last_output_.error.x());
  stat.add("error y (m)", last_output_.error.y());
  stat.add("error theta (rad)", last_output_.error.z());
  stat.add("v (m/s)", last_output_.v);
  stat.add("omega (rad/s)", last_output_.omega);
  stat.add("saturated", last_output_.saturated);
  stat.add("desired states refused (implausible)", desired_gate_.refused());
  stat.add("desired states refused (non-finite)", desired_nonfinite_);
  stat.add("odometry refused (implausible)", odom_gate_.refused());
  stat.add("odometry refused (non-finite)", odom_nonfinite_);
  stat.add("last refusal", last_refusal_.empty() ? std::string("none") : last_refusal_);
}

}  // namespace convoy_control
