#include "convoy_sim/base_sim_ros.h"

#include "odometry_msg.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <tf2/LinearMath/Quaternion.h>

#include "convoy_sim/scenario.h"

namespace convoy_sim
{
namespace
{
void require(bool ok, const std::string& name, const std::string& value, const std::string& range)
{
  if (!ok)
    throw std::invalid_argument(name + " = '" + value + "': must be " + range);
}

/// The base's odometry or ground truth, with the planar covariance
void fillOdometry(nav_msgs::Odometry& m, const ros::Time& stamp, const std::string& frame, const std::string& child,
                  const Pose2D& pose, const BodyTwist& twist)
{
  convoy_sim::fillOdometry(m, stamp, frame, child, pose.x, pose.y, pose.yaw, twist.v, twist.omega);
  setPlanarCovariance(m);
}
}  // namespace

void BaseSimParams::validate() const
{
  drive.validate();
  require(contract == "stage" || contract == "p2os", "contract", contract, "\"stage\" or \"p2os\"");
  for (const auto& f : { std::make_pair("odom_frame", odom_frame), std::make_pair("base_frame", base_frame),
                         std::make_pair("world_frame", world_frame) })
    require(!f.second.empty() && f.second[0] != '/', f.first, f.second, "a non-empty frame id without a leading '/'");
  require(publish_rate_hz > 0.0 && publish_rate_hz <= 1000.0, "publish_rate_hz", std::to_string(publish_rate_hz),
          "in (0, 1000] Hz");
  require(integration_rate_hz >= 100.0 && integration_rate_hz <= 1000.0, "integration_rate_hz",
          std::to_string(integration_rate_hz), "in [100, 1000] Hz");
  require(std::isfinite(initial_pose.x) && std::isfinite(initial_pose.y) && std::isfinite(initial_pose.yaw),
          "initial_pose", "non-finite", "finite");
  require(scenario_file.empty() || !vehicle.empty(), "vehicle", vehicle,
          "\"leader\" or a follower name when scenario_file is set");
}

void readDiffDriveParams(const ros::NodeHandle& nh, DiffDriveParams& d)
{
  nh.param("axle_track_m", d.axle_track_m, d.axle_track_m);
  nh.param("wheel_diameter_m", d.wheel_diameter_m, d.wheel_diameter_m);
  nh.param("max_speed_mps", d.max_speed_mps, d.max_speed_mps);
  nh.param("max_yaw_rate_dps", d.max_yaw_rate_dps, d.max_yaw_rate_dps);
  nh.param("max_accel_mps2", d.max_accel_mps2, d.max_accel_mps2);
  nh.param("max_yaw_accel_dps2", d.max_yaw_accel_dps2, d.max_yaw_accel_dps2);
  nh.param("cmd_timeout_s", d.cmd_timeout_s, d.cmd_timeout_s);
  nh.param("wheel_radius_error_right", d.wheel_radius_error_right, d.wheel_radius_error_right);
  nh.param("wheel_radius_error_left", d.wheel_radius_error_left, d.wheel_radius_error_left);
  nh.param("slip_noise", d.slip_noise, d.slip_noise);
  nh.param("encoder_ticks_per_m", d.encoder_ticks_per_m, d.encoder_ticks_per_m);
}

BaseSimParams loadBaseSimParams(const ros::NodeHandle& pnh)
{
  BaseSimParams p;
  DiffDriveParams& d = p.drive;
  readDiffDriveParams(pnh, d);
  int seed = static_cast<int>(d.seed);
  const bool seed_given = pnh.getParam("seed", seed);
  d.seed = static_cast<std::uint32_t>(seed);
  pnh.param("initial_pose_x", p.initial_pose.x, p.initial_pose.x);
  pnh.param("initial_pose_y", p.initial_pose.y, p.initial_pose.y);
  pnh.param("initial_pose_yaw", p.initial_pose.yaw, p.initial_pose.yaw);
  pnh.param("odom_frame", p.odom_frame, p.odom_frame);
  pnh.param("base_frame", p.base_frame, p.base_frame);
  pnh.param("world_frame", p.world_frame, p.world_frame);
  pnh.param("contract", p.contract, p.contract);
  pnh.param("publish_rate_hz", p.publish_rate_hz, p.publish_rate_hz);
  pnh.param("integration_rate_hz", p.integration_rate_hz, p.integration_rate_hz);
  pnh.param("publish_tf", p.publish_tf, p.publish_tf);
  pnh.param("scenario_file", p.scenario_file, p.scenario_file);
  pnh.param("vehicle", p.vehicle, p.vehicle);

  if (!p.scenario_file.empty() && !p.vehicle.empty())
  {
    const Scenario s = loadScenario(p.scenario_file);  // throws ScenarioError naming the key
    int index = -1;
    if (p.vehicle == "leader")
    {
      p.initial_pose = s.leader.start;
      index = 0;
    }
    else
    {
      for (std::size_t i = 0; i < s.followers.size(); ++i)
        if (s.followers[i].name == p.vehicle)
        {
          const Follower& f = s.followers[i];
          p.initial_pose = f.start;
          d.wheel_radius_error_right = f.odometry.wheel_radius_error_right;
          d.wheel_radius_error_left = f.odometry.wheel_radius_error_left;
          d.slip_noise = f.odometry.slip_noise;
          index = static_cast<int>(i) + 1;
        }
      if (index < 0)
        throw std::invalid_argument("vehicle = '" + p.vehicle + "': not \"leader\" nor a follower of " +
                                    p.scenario_file);
    }
    // one RNG stream per vehicle, fixed by the scenario's seed, unless ~seed is given
    if (!seed_given)
      d.seed = static_cast<std::uint32_t>(s.seed) * 1000u + static_cast<std::uint32_t>(index);
  }
  p.validate();
  return p;
}

BaseSimRos::BaseSimRos(ros::NodeHandle nh, ros::NodeHandle pnh) : params_(loadBaseSimParams(pnh)), nh_(nh), pnh_(pnh)
{
  core_ = std::make_unique<DiffDrive>(params_.drive, params_.initial_pose);
  const bool p2os = params_.contract == "p2os";
  core_->setEnabled(!p2os);  // p2os: motors start disabled
  ROS_INFO_STREAM("base_sim [" << nh_.getNamespace() << "]: contract " << params_.contract << ", frames "
                               << params_.odom_frame << " -> " << params_.base_frame << " (truth in "
                               << params_.world_frame << "), start (" << params_.initial_pose.x << " m, "
                               << params_.initial_pose.y << " m, " << params_.initial_pose.yaw << " rad), publish "
                               << params_.publish_rate_hz << " Hz, integrate " << params_.integration_rate_hz << " Hz; "
                               << params_.drive.describe());

  odom_pub_ = nh_.advertise<nav_msgs::Odometry>(p2os ? "pose" : "odom", 10);
  truth_pub_ = nh_.advertise<nav_msgs::Odometry>("base_pose_ground_truth", 10);
  if (p2os)
  {
    motor_pub_ = nh_.advertise<std_msgs::Int32>("motor_state", 1, true);
    motor_sub_ = nh_.subscribe("cmd_motor_state", 10, &BaseSimRos::motorStateCallback, this);
    publishMotorState();
  }
  cmd_sub_ = nh_.subscribe("cmd_vel", 10, &BaseSimRos::cmdVelCallback, this, ros::TransportHints().tcpNoDelay());
  integrate_timer_ = nh_.createTimer(ros::Duration(1.0 / params_.integration_rate_hz), &BaseSimRos::integrateTimer,
                                     this);
  publish_timer_ = nh_.createTimer(ros::Duration(1.0 / params_.publish_rate_hz), &BaseSimRos::publishTimer, this);
}

bool BaseSimRos::syncTime(const ros::Time& now)
{
  if (now.isZero())
    return false;  // sim time not started yet
  if (!core_->started())
  {
    core_->start(now.toSec());
    last_stamp_ = now;
    return true;
  }
  if (now.toSec() < core_->time())
  {
    ROS_WARN_STREAM_THROTTLE(1.0, "base_sim [" << nh_.getNamespace() << "]: time went backwards (" << core_->time()
                                               << " s -> " << now.toSec()
                                               << " s); keeping the pose, dropping the command");
    core_->resetTime(now.toSec());
  }
  core_->advance(now.toSec());
  last_stamp_ = now;
  return true;
}

void BaseSimRos::cmdVelCallback(const geometry_msgs::Twist::ConstPtr& msg)
{
  const ros::Time now = ros::Time::now();
  std::lock_guard<std::mutex> lock(core_mutex_);
  if (!syncTime(now))
    return;
  const unsigned long clipped_before = core_->clippedCommands();
  if (!core_->setCommand(now.toSec(), msg->linear.x, msg->angular.z))
    ROS_WARN_STREAM_THROTTLE(1.0, "base_sim [" << nh_.getNamespace() << "]: ignoring cmd_vel with non-finite "
                                               << "linear.x = " << msg->linear.x
                                               << " / angular.z = " << msg->angular.z);
  else if (core_->clippedCommands() != clipped_before)
    ROS_WARN_STREAM_THROTTLE(1.0, "base_sim [" << nh_.getNamespace() << "]: cmd_vel linear.x = " << msg->linear.x
                                               << " m/s / angular.z = " << msg->angular.z << " rad/s beyond the limits "
                                               << core_->params().max_speed_mps << " m/s / "
                                               << core_->params().maxYawRate() << " rad/s: clipped ("
                                               << core_->clippedCommands() << " so far)");
  if (msg->linear.y != 0.0 || msg->linear.z != 0.0 || msg->angular.x != 0.0 || msg->angular.y != 0.0)
    ROS_WARN_STREAM_THROTTLE(
        5.0, "base_sim [" << nh_.getNamespace() << "]: cmd_vel linear.y/z, angular.x/y ignored (differential drive)");
  if (!core_->enabled())
    ROS_WARN_STREAM_THROTTLE(
        5.0, "base_sim [" << nh_.getNamespace() << "]: motors disabled: publish 1 on cmd_motor_state to enable");
}

void BaseSimRos::motorStateCallback(const std_msgs::Int32::ConstPtr& msg)
{
  {
    std::lock_guard<std::mutex> lock(core_mutex_);
    syncTime(ros::Time::now());
    core_->setEnabled(msg->data > 0);
  }
  ROS_INFO_STREAM("base_sim [" << nh_.getNamespace() << "]: motors " << (msg->data > 0 ? "enabled" : "disabled"));
  publishMotorState();
}

void BaseSimRos::publishMotorState()
{
  std_msgs::Int32Ptr m(new std_msgs::Int32);
  {
    std::lock_guard<std::mutex> lock(core_mutex_);
    m->data = core_->enabled() ? 1 : 0;
  }
  motor_pub_.publish(m);
}

void BaseSimRos::integrateTimer(const ros::TimerEvent&)
{
  std::lock_guard<std::mutex> lock(core_mutex_);
  syncTime(ros::Time::now());
}

void BaseSimRos::publishTimer(const ros::TimerEvent&)
{
  nav_msgs::OdometryPtr odom(new nav_msgs::Odometry);
  nav_msgs::OdometryPtr truth(new nav_msgs::Odometry);
  {
    std::lock_guard<std::mutex> lock(core_mutex_);
    if (!syncTime(ros::Time::now()) || last_stamp_ <= last_published_)
      return;  // no sim time yet, or a timer catching up within the same clock tick (tf rejects repeats)
    last_published_ = last_stamp_;
    fillOdometry(*odom, last_stamp_, params_.odom_frame, params_.base_frame, core_->odomPose(), core_->odomTwist());
    fillOdometry(*truth, last_stamp_, params_.world_frame, params_.base_frame, core_->truePose(), core_->trueTwist());
  }
  if (params_.publish_tf)
  {
    geometry_msgs::TransformStamped t;
    t.header = odom->header;
    t.child_frame_id = odom->child_frame_id;
    t.transform.translation.x = odom->pose.pose.position.x;
    t.transform.translation.y = odom->pose.pose.position.y;
    t.transform.rotation = odom->pose.pose.orientation;
    tf_.sendTransform(t);
  }
  odom_pub_.publish(odom);
  truth_pub_.publish(truth);
}

}  // namespace convoy_sim
