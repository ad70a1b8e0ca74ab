#include "convoy_planner/planner_ros.h"

#include <convoy_common/param_io.h>
#include <convoy_common/validation.h>
#include "convoy_planner/crumb_intake.h"
#include "convoy_planner/planner_conversions.h"

#include <convoy_msgs/DesiredState.h>
#include <convoy_msgs/StageTiming.h>
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Path.h>
#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace convoy_planner
{
namespace
{
/// input cycles: a frame at most this much older than the last cycle is skipped; further back, the
/// clock was restarted (a new run, a bag looped) and the planner resets
constexpr double kLateFrameS = 1.0;
}  // namespace
namespace
{
std_msgs::ColorRGBA colour(float r, float g, float b, float a = 1.0f)
{
  std_msgs::ColorRGBA c;
  c.r = r;
  c.g = g;
  c.b = b;
  c.a = a;
  return c;
}
}  // namespace

std::string RosParams::validate() const
{
  RosParams copy = *this;  // forEachParam takes fields by reference
  convoy_common::ParamErrors errors;
  copy.forEachParam(errors);
  errors.checkChoice("cycle", cycle, { "timer", "leader_position" });
  for (const auto& frame : { std::make_pair("odom_frame", odom_frame), std::make_pair("base_frame", base_frame) })
    errors.require(!frame.second.empty() && frame.second[0] != '/', frame.first, "'" + frame.second + "'",
                   "a tf2 frame name (non-empty, no leading '/')");
  return errors.str();
}

namespace
{
PlannerParams readCore(ros::NodeHandle& pnh, std::vector<std::string>* known)
{
  PlannerParams p;
  convoy_common::readParams(pnh, &p, known);
  convoy_common::throwIfInvalid(p.validate(), pnh.getNamespace() + ": invalid parameters");
  return p;
}

RosParams readRos(ros::NodeHandle& pnh, std::vector<std::string>* known)
{
  RosParams r;
  convoy_common::readParams(pnh, &r, known);
  convoy_common::throwIfInvalid(r.validate(), pnh.getNamespace() + ": invalid parameters");
  return r;
}
}  // namespace

PlannerRos::PlannerRos(ros::NodeHandle nh, ros::NodeHandle pnh, const std::string& name)
  : nh_(nh)
  , pnh_(pnh)
  , name_(name)
  , ros_params_(readRos(pnh_, &known_params_))
  , planner_(readCore(pnh_, &known_params_))
  , tf_listener_(tf_buffer_, nh_, false)  // on the nodelet's queue: tf in order with the crumbs
  , diagnostics_(nh_, pnh_, name)
{
  // a misspelled key is an error, as an out-of-range value is: the planner would run on a default the user
  // meant to change (an error names the key and the nearest known one)
  known_params_.push_back("breadcrumb_sigma_m");  // in the noise file of ./convoy calibrate --noise, for the record
  std::vector<std::string> given;
  pnh_.getParamNames(given);
  convoy_common::throwIfInvalid(
      convoy_common::unknownNames(convoy_common::namesUnder(given, pnh_.getNamespace()), known_params_),
      pnh_.getNamespace());
  convoy_common::writeParams(pnh_, planner_.params());
  convoy_common::writeParams(pnh_, ros_params_);
  input_cycles_ = ros_params_.cycle == "leader_position";
  ROS_INFO_STREAM(name_ << ": " << planner_.params().describe() << "; cycle " << ros_params_.cycle << ", rate "
                        << ros_params_.rate_hz << " Hz, frames " << ros_params_.odom_frame << " <- "
                        << ros_params_.base_frame << ", path_samples " << ros_params_.path_samples << ", tf_wait "
                        << ros_params_.tf_wait_s << " s");
  planner_.reset(ros::Time::now().toSec());
  last_cycle_ = ros::Time::now();

  path_pub_ = nh_.advertise<nav_msgs::Path>("planned_path", 1);
  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("breadcrumb_markers", 1);
  state_pub_ = nh_.advertise<convoy_msgs::DesiredState>("desired_state", 10);
  pose_pub_ = nh_.advertise<geometry_msgs::PoseStamped>("desired_pose", 10);
  timing_pub_ = nh_.advertise<convoy_msgs::StageTiming>("pipeline_timing", 20);

  // the server reads the starting values from the parameter server and calls reconfigure() once
  reconfigure_server_ = std::make_unique<dynamic_reconfigure::Server<PlannerConfig>>(reconfigure_mutex_, pnh_);
  reconfigure_server_->setCallback([this](PlannerConfig& config, uint32_t level) { reconfigure(config, level); });

  diagnostics_.setHardwareID(name_);
  diagnostics_.add("planner", this, &PlannerRos::diagnose);

  crumb_sub_ = nh_.subscribe("breadcrumb", 10, &PlannerRos::crumbCallback, this);
  if (ros_params_.use_leader_position || input_cycles_)
    position_sub_ = nh_.subscribe("leader_position", 10, &PlannerRos::leaderPositionCallback, this);
  odom_sub_ = nh_.subscribe("odom", 10, &PlannerRos::odomCallback, this);
  if (!input_cycles_)
    timer_ = nh_.createTimer(ros::Duration(1.0 / ros_params_.rate_hz), &PlannerRos::timerCallback, this);
}

void PlannerRos::reconfigure(PlannerConfig& config, uint32_t /*level*/)
{
  std::lock_guard<std::mutex> lock(planner_mutex_);
  PlannerParams p = planner_.params();
  p.follow_distance_m = config.follow_distance_m;
  p.forget_distance_m = config.forget_distance_m;
  p.cutoff_hz = config.cutoff_hz;
  p.uniqueness_radius_m = config.uniqueness_radius_m;
  p.time_headway_s = config.time_headway_s;
  try
  {
    planner_.setParams(p);
    ROS_INFO_STREAM(name_ << ": reconfigured: follow " << p.follow_distance_m << " m, forget " << p.forget_distance_m
                          << " m, cutoff " << p.cutoff_hz << " Hz, uniqueness " << p.uniqueness_radius_m
                          << " m, headway " << p.time_headway_s << " s (" << spacingPolicyName(p.spacing) << ")");
  }
  catch (const std::invalid_argument& e)
  {
    // refused (PathPlanner::setParams throws on what validate() reports), never clamped: the server goes back to the values in use
    ROS_ERROR_STREAM(name_ << ": reconfigure refused: " << e.what() << "; kept the last valid configuration");
    const PlannerParams& cur = planner_.params();
    config.follow_distance_m = cur.follow_distance_m;
    config.forget_distance_m = cur.forget_distance_m;
    config.cutoff_hz = cur.cutoff_hz;
    config.uniqueness_radius_m = cur.uniqueness_radius_m;
    config.time_headway_s = cur.time_headway_s;
  }
}

void PlannerRos::odomCallback(const nav_msgs::OdometryConstPtr& msg)
{
  Eigen::Vector2d position;
  double yaw = 0.0;
  const OdomCheck check = fromMsg(*msg, ros_params_.odom_frame, &position, &yaw);
  if (check == OdomCheck::NonFinite)
  {
    ROS_WARN_THROTTLE(5.0, "%s: non-finite pose in %s: ignored", name_.c_str(), odom_sub_.getTopic().c_str());
    return;
  }
  if (check == OdomCheck::WrongFrame)
  {
    ROS_WARN_THROTTLE(5.0, "%s: %s is in frame '%s', expected '%s' (~odom_frame): ignored", name_.c_str(),
                      odom_sub_.getTopic().c_str(), msg->header.frame_id.c_str(), ros_params_.odom_frame.c_str());
    return;
  }
  std::lock_guard<std::mutex> lock(planner_mutex_);
  have_odom_ = true;
  odom_stamp_ = msg->header.stamp;
  odom_pose_.p = position;
  odom_pose_.yaw = yaw;
  planner_.observeFollowerSpeed(msg->twist.twist.linear.x);  // the time-headway policy's v (non-finite ignored)
}

void PlannerRos::crumbCallback(const convoy_msgs::BreadcrumbConstPtr& msg)
{
  const CrumbCheck check = checkCrumb(*msg);
  if (check == CrumbCheck::Lost)
  {
    // target lost (or a candidate not confirmed yet): no measurement; path memory (docs/planner.md)
    std::lock_guard<std::mutex> lock(planner_mutex_);
    planner_.markLost(msg->header.stamp.isZero() ? ros::Time::now().toSec() : msg->header.stamp.toSec());
    return;
  }
  if (check == CrumbCheck::NonFiniteOrZeroStamp)
  {
    std::lock_guard<std::mutex> lock(planner_mutex_);
    ++rejected_nonfinite_;
    ROS_WARN_THROTTLE(2.0, "%s: %s: non-finite position or zero stamp in a valid breadcrumb: rejected", name_.c_str(),
                      crumb_sub_.getTopic().c_str());
    return;
  }
  if (check == CrumbCheck::NoFrame)
  {
    std::lock_guard<std::mutex> lock(planner_mutex_);
    ++rejected_tf_;
    ROS_WARN_THROTTLE(2.0, "%s: %s: breadcrumb without header.frame_id: rejected", name_.c_str(),
                      crumb_sub_.getTopic().c_str());
    return;
  }
  std::lock_guard<std::mutex> lock(planner_mutex_);
  if (pending_.size() >= kMaxCrumbsAwaitingTf)
  {
    pending_.pop_front();
    ++rejected_tf_;
    ROS_WARN_THROTTLE(2.0, "%s: more than %zu breadcrumbs waiting for tf: the oldest dropped", name_.c_str(),
                      kMaxCrumbsAwaitingTf);
  }
  pending_.push_back(msg);
  source_ = std::max(source_, msg->header.stamp);
  if (!input_cycles_)
    processPending(ros::Time::now());  // input cycles: the frame's leader position follows and runs the cycle
}

void PlannerRos::leaderPositionCallback(const convoy_msgs::BreadcrumbConstPtr& msg)
{
  const convoy_common::StageClock clock;
  {
    std::lock_guard<std::mutex> lock(planner_mutex_);
    if (!msg->valid)  // no measurement this frame: path memory (docs/planner.md)
      planner_.markLost(msg->header.stamp.isZero() ? ros::Time::now().toSec() : msg->header.stamp.toSec());
    // not a breadcrumb: where the leader is now, for the follow-distance cap only; anything doubtful is skipped
    if (ros_params_.use_leader_position && checkCrumb(*msg) == CrumbCheck::Ok)
    {
      Eigen::Vector2d pos;
      Pose2 follower;
      std::string err;
      if (toOdom(*msg, &pos, &follower, &err))
        planner_.observeLeader(msg->header.stamp.toSec(), pos);
    }
    if (!msg->header.stamp.isZero())
      source_ = std::max(source_, msg->header.stamp);
    if (!input_cycles_)
      return;
    // one cycle per camera frame, at the frame's stamp, answering that frame
    const ros::Time stamp = msg->header.stamp.isZero() ? ros::Time::now() : msg->header.stamp;
    cycle(stamp, stamp);
  }
  if (timing_pub_.getNumSubscribers() > 0)
  {
    auto timing = boost::make_shared<convoy_msgs::StageTiming>();
    timing->header.stamp = msg->header.stamp;
    timing->stage = "planner";
    timing->cpu_ms = clock.cpuMs();
    timing->start_mono_s = clock.startMonoS();
    timing->end_mono_s = convoy_common::StageClock::monoS();
    timing_pub_.publish(timing);
  }
  diagnostics_.update();
}

bool PlannerRos::toOdom(const convoy_msgs::Breadcrumb& msg, Eigen::Vector2d* position, Pose2* follower,
                        std::string* error) const
{
  geometry_msgs::TransformStamped base_tf, crumb_tf;
  const bool in_base = msg.header.frame_id == ros_params_.base_frame;
  if (!lookupPose(ros_params_.base_frame, msg.header.stamp, &base_tf, error) ||
      (!in_base && !lookupPose(msg.header.frame_id, msg.header.stamp, &crumb_tf, error)))
  {
    return false;
  }
  follower->p = Eigen::Vector2d(base_tf.transform.translation.x, base_tf.transform.translation.y);
  follower->yaw = tf2::getYaw(base_tf.transform.rotation);
  if (in_base)
  {
    *position = PathPlanner::bodyToOdom(follower->p, follower->yaw, Eigen::Vector2d(msg.position.x, msg.position.y));
  }
  else
  {
    geometry_msgs::Point out;
    tf2::doTransform(msg.position, out, crumb_tf);
    *position = Eigen::Vector2d(out.x, out.y);
  }
  return true;
}

bool PlannerRos::lookupPose(const std::string& frame, const ros::Time& stamp, geometry_msgs::TransformStamped* tf,
                            std::string* error) const
{
  // no timeout: tf arrives on this nodelet's queue, so waiting here could only wait for nothing
  if (!tf_buffer_.canTransform(ros_params_.odom_frame, frame, stamp, error))
  {
    return false;
  }
  try
  {
    *tf = tf_buffer_.lookupTransform(ros_params_.odom_frame, frame, stamp);
    return true;
  }
  catch (const tf2::TransformException& e)
  {
    *error = e.what();
    return false;
  }
}

PlannerRos::Pose2 PlannerRos::currentFollower(const ros::Time& now) const
{
  if (have_odom_ && (now - odom_stamp_).toSec() < ros_params_.odom_timeout_s)
  {
    return odom_pose_;
  }
  Pose2 pose;
  try
  {
    const auto tf = tf_buffer_.lookupTransform(ros_params_.odom_frame, ros_params_.base_frame, ros::Time(0));
    pose.p = Eigen::Vector2d(tf.transform.translation.x, tf.transform.translation.y);
    pose.yaw = tf2::getYaw(tf.transform.rotation);
  }
  catch (const tf2::TransformException&)
  {
    if (have_odom_)
    {
      pose = odom_pose_;
    }
  }
  return pose;
}

void PlannerRos::processPending(const ros::Time& now)
{
  while (!pending_.empty())
  {
    const convoy_msgs::BreadcrumbConstPtr msg = pending_.front();
    const ros::Time stamp = msg->header.stamp;
    Eigen::Vector2d crumb;
    Pose2 then;
    std::string err;
    if (!toOdom(*msg, &crumb, &then, &err))
    {
      if ((now - stamp).toSec() <= ros_params_.tf_wait_s)
      {
        return;  // the tf may still come: retried next cycle, in order
      }
      ++rejected_tf_;
      ROS_WARN_THROTTLE(2.0, "%s: no tf %s <- %s (and %s) at the breadcrumb stamp %.3f: breadcrumb dropped (%s)",
                        name_.c_str(), ros_params_.odom_frame.c_str(), msg->header.frame_id.c_str(),
                        ros_params_.base_frame.c_str(), stamp.toSec(), err.c_str());
      pending_.pop_front();
      continue;
    }
    pending_.pop_front();
    // forgetting measures from where the follower is now (Sec 4.1.2); the initial line from its
    // position at the image time (crumb_intake.h)
    const Pose2 now_pose = forgetsFromImagePose(planner_.status()) ? then : currentFollower(now);
    const auto rep = planner_.addCrumb(stamp.toSec(), crumb, now_pose.p, now_pose.yaw);
    switch (rep.result)
    {
      case PathPlanner::CrumbResult::NonFinite:
        ++rejected_nonfinite_;
        ROS_WARN_THROTTLE(2.0, "%s: breadcrumb non-finite after the transform: rejected", name_.c_str());
        break;
      case PathPlanner::CrumbResult::OutOfOrder:
        ROS_WARN_THROTTLE(2.0, "%s: breadcrumb stamp %.3f not newer than the last one: rejected", name_.c_str(),
                          stamp.toSec());
        break;
      case PathPlanner::CrumbResult::NotUnique:
        ++not_unique_;
        break;
      case PathPlanner::CrumbResult::Refused:
        ROS_WARN_THROTTLE(2.0,
                          "%s: breadcrumb at %.3f s (%.2f, %.2f) refused: not where the vehicle ahead can be "
                          "(NIS %.1f > %.1f, or older than leader_late_s): another vehicle's plate?",
                          name_.c_str(), stamp.toSec(), crumb.x(), crumb.y(), planner_.leaderTrack().lastNis(),
                          planner_.params().leader.gate_nis);
        break;
      default:
        break;
    }
    if (rep.overflow)
    {
      ++overflows_;
      ROS_WARN_THROTTLE(5.0, "%s: breadcrumb buffer full (capacity %d): the oldest dropped", name_.c_str(),
                        planner_.params().capacity);
    }
  }
}

void PlannerRos::timerCallback(const ros::TimerEvent& /*ev*/)
{
  {
    std::lock_guard<std::mutex> lock(planner_mutex_);
    cycle(ros::Time::now(), source_);
  }
  diagnostics_.update();
}

void PlannerRos::cycle(const ros::Time& now, const ros::Time& source)
{
  if (input_cycles_ && now < last_cycle_ && (last_cycle_ - now).toSec() < kLateFrameS)
  {
    // a frame older than the last cycle (out of order, or a message without a stamp that ran at
    // "now" before it): skipped, not a reason to forget the path. Further back is a restart.
    ROS_WARN_THROTTLE(2.0, "%s: frame at %.3f s older than the last cycle (%.3f s): skipped", name_.c_str(),
                      now.toSec(), last_cycle_.toSec());
    return;
  }
  if (now < last_cycle_)
  {
    ROS_WARN("%s: time went backwards (%.3f -> %.3f s): planner reset, tf buffer cleared", name_.c_str(),
             last_cycle_.toSec(), now.toSec());
    planner_.reset(now.toSec());
    pending_.clear();
    have_odom_ = false;
    tf_buffer_.clear();
  }
  last_cycle_ = now;
  processPending(now);
  publish(planner_.propagate(now.toSec()), now, source);
}

void PlannerRos::publish(const PathPlanner::Output& out, const ros::Time& now, const ros::Time& source)
{
  convoy_msgs::DesiredStatePtr state = boost::make_shared<convoy_msgs::DesiredState>();
  state->header.stamp = now;
  state->source_stamp = source;
  state->header.frame_id = ros_params_.odom_frame;
  state->status = static_cast<uint8_t>(out.status);
  // no path yet: hold still where the follower is (crumb_intake.h)
  const Pose2 f = holdsStillAtFollower(out.status) ? currentFollower(now) : Pose2();
  const DesiredPose d = desiredPose(out, f.p, f.yaw);
  state->x = d.position.x();
  state->y = d.position.y();
  state->path_angle = d.path_angle;
  state->speed = out.speed;
  state->filtered_speed = out.filtered_speed;
  state->path_angle_rate = out.path_angle_rate;
  state->tau = out.tau;
  state->crumbs_in_buffer = static_cast<uint32_t>(out.crumbs_in_buffer);
  state->crumbs_accepted = static_cast<uint32_t>(out.crumbs_accepted);
  state->crumbs_refused = static_cast<uint32_t>(out.crumbs_refused);
  state->positions_refused = static_cast<uint32_t>(out.positions_refused);
  state->leader_speed = out.leader_speed;
  state->leader_accel = out.leader_accel;

  geometry_msgs::PoseStampedPtr pose = boost::make_shared<geometry_msgs::PoseStamped>();
  pose->header = state->header;
  pose->pose.position.x = state->x;
  pose->pose.position.y = state->y;
  pose->pose.orientation = yawToQuaternionMsg(state->path_angle);

  state_pub_.publish(state);
  pose_pub_.publish(pose);
  if (path_pub_.getNumSubscribers() > 0)
  {
    publishPath(now);
  }
  if (markers_pub_.getNumSubscribers() > 0)
  {
    publishMarkers(now, out);
  }
}

void PlannerRos::publishPath(const ros::Time& now)
{
  nav_msgs::PathPtr path = boost::make_shared<nav_msgs::Path>();
  path->header.stamp = now;
  path->header.frame_id = ros_params_.odom_frame;
  const CubicPath& c = planner_.path();
  if (planner_.status() != PathPlanner::Status::Idle && c.valid())
  {
    const int n = ros_params_.path_samples;
    path->poses.resize(static_cast<std::size_t>(n));
    double angle = 0.0;
    for (int i = 0; i < n; ++i)
    {
      const double tau = static_cast<double>(i) / (n - 1);
      const Eigen::Vector2d p = c.position(tau);
      angle = c.pathAngle(tau, angle);
      auto& ps = path->poses[static_cast<std::size_t>(i)];
      ps.header = path->header;
      ps.pose.position.x = p.x();
      ps.pose.position.y = p.y();
      ps.pose.orientation = yawToQuaternionMsg(angle);
    }
  }
  path_pub_.publish(path);
}

void PlannerRos::publishMarkers(const ros::Time& now, const PathPlanner::Output& out)
{
  visualization_msgs::MarkerArrayPtr array = boost::make_shared<visualization_msgs::MarkerArray>();
  auto make = [&](const std::string& ns, int type, const std_msgs::ColorRGBA& col, double size) {
    visualization_msgs::Marker m;
    m.header.stamp = now;
    m.header.frame_id = ros_params_.odom_frame;
    m.ns = ns;
    m.id = 0;
    m.type = type;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.orientation.w = 1.0;
    m.scale.x = m.scale.y = m.scale.z = size;
    m.color = col;
    return m;
  };
  auto point = [](const Eigen::Vector2d& p) {
    geometry_msgs::Point q;
    q.x = p.x();
    q.y = p.y();
    return q;
  };
  visualization_msgs::Marker accepted = make("accepted", visualization_msgs::Marker::SPHERE_LIST,
                                             colour(0.1f, 0.8f, 0.2f), 0.05);
  visualization_msgs::Marker artificial = make("artificial", visualization_msgs::Marker::SPHERE_LIST,
                                               colour(0.6f, 0.6f, 0.6f), 0.04);
  visualization_msgs::Marker forgotten = make("forgotten", visualization_msgs::Marker::SPHERE_LIST,
                                              colour(0.9f, 0.1f, 0.1f, 0.6f), 0.03);
  const BreadcrumbBuffer& b = planner_.buffer();
  for (std::size_t i = 0; i < b.size(); ++i)
  {
    (b.at(i).artificial ? artificial : accepted).points.push_back(point(b.at(i).p));
  }
  for (const Crumb& c : planner_.forgotten())
  {
    forgotten.points.push_back(point(c.p));
  }
  for (visualization_msgs::Marker* m : { &accepted, &artificial, &forgotten })
  {
    if (m->points.empty())
    {
      m->action = visualization_msgs::Marker::DELETE;
    }
    array->markers.push_back(*m);
  }
  visualization_msgs::Marker desired = make("desired", visualization_msgs::Marker::ARROW, colour(1.0f, 0.85f, 0.0f),
                                            0.05);
  visualization_msgs::Marker leader = make("leader_point", visualization_msgs::Marker::SPHERE, colour(0.2f, 0.4f, 1.0f),
                                           0.08);
  if (out.status == PathPlanner::Status::Idle || !planner_.path().valid())
  {
    desired.action = leader.action = visualization_msgs::Marker::DELETE;
  }
  else
  {
    desired.pose.position = point(out.position);
    desired.pose.orientation = yawToQuaternionMsg(out.path_angle);
    desired.scale.x = 0.3;
    leader.pose.position = point(planner_.path().position(planner_.closestTau()));
  }
  array->markers.push_back(desired);
  array->markers.push_back(leader);
  markers_pub_.publish(array);
}

void PlannerRos::diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat)
{
  std::lock_guard<std::mutex> lock(planner_mutex_);
  static const char* names[] = { "IDLE", "INITIALIZING", "TRACKING", "STALE", "LOST_FOLLOWING_PATH", "LOST_STOPPED" };
  const auto st = planner_.status();
  const bool warn = st == PathPlanner::Status::Stale || st == PathPlanner::Status::LostFollowingPath ||
                    st == PathPlanner::Status::LostStopped;
  stat.summary(warn ? diagnostic_msgs::DiagnosticStatus::WARN : diagnostic_msgs::DiagnosticStatus::OK,
               names[static_cast<int>(st)]);
  stat.add("target lost for (s)", planner_.lostElapsedS());
  stat.add("path memory left to the stop point (m)", planner_.lostRemainingM());
  stat.add("crumbs accepted", planner_.crumbsAccepted());
  stat.add("crumbs in buffer", planner_.buffer().size());
  stat.add("not unique", not_unique_);
  stat.add("refused (not where the vehicle ahead can be)", planner_.output().crumbs_refused);
  stat.add("leader positions refused", planner_.output().positions_refused);
  stat.add("leader speed (m/s)", planner_.output().leader_speed);
  stat.add("rejected non-finite", rejected_nonfinite_);
  stat.add("dropped (tf)", rejected_tf_);
  stat.add("buffer overflows", overflows_);
  stat.add("desired speed (m/s)", planner_.output().speed);
  stat.add("filtered speed v_f (m/s)", planner_.output().filtered_speed);
}

}  // namespace convoy_planner
