#include "convoy_sim/world_ros.h"

#include <chrono>
#include <map>
#include <set>
#include <cmath>
#include <stdexcept>
#include <thread>

#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Twist.h>
#include <ros/master.h>
#include <rosgraph_msgs/Clock.h>
#include <std_msgs/Bool.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <visualization_msgs/MarkerArray.h>

namespace convoy_sim
{
namespace
{
geometry_msgs::Quaternion yawQuaternion(double yaw)
{
  geometry_msgs::Quaternion q;
  q.z = std::sin(0.5 * yaw);
  q.w = std::cos(0.5 * yaw);
  return q;
}

double yawOf(const geometry_msgs::Quaternion& q)
{
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

void require(bool ok, const std::string& name, double value, const std::string& range)
{
  if (!ok || !std::isfinite(value))
    throw std::invalid_argument(name + " = " + std::to_string(value) + ": must be " + range);
}

std_msgs::ColorRGBA rgba(const int c[3], double a = 1.0)
{
  std_msgs::ColorRGBA col;
  col.r = c[0] / 255.0f;
  col.g = c[1] / 255.0f;
  col.b = c[2] / 255.0f;
  col.a = static_cast<float>(a);
  return col;
}
}  // namespace

void WorldParams::validate() const
{
  if (scenario_file.empty())
    throw std::invalid_argument("scenario_file = '': required (a scenario YAML, docs/scenarios.md)");
  if (rate_factor >= 0.0)
    require(rate_factor > 0.0 && rate_factor <= 100.0, "rate_factor", rate_factor, "in (0, 100] (sim s per wall s)");
  require(step_s > 0.0 && step_s <= 0.01, "step_s", step_s, "in (0, 0.01] s");
  require(leader_cmd_rate_hz >= 10.0 && leader_cmd_rate_hz <= 1000.0, "leader_cmd_rate_hz", leader_cmd_rate_hz,
          "in [10, 1000] Hz");
  require(startup_timeout_s >= 0.0, "startup_timeout_s", startup_timeout_s, ">= 0 s");
  driver.validate();
}

WorldParams loadWorldParams(const ros::NodeHandle& pnh)
{
  WorldParams p;
  pnh.param("scenario_file", p.scenario_file, p.scenario_file);
  pnh.param("rate_factor", p.rate_factor, p.rate_factor);
  pnh.param("step_s", p.step_s, p.step_s);
  pnh.param("leader_cmd_rate_hz", p.leader_cmd_rate_hz, p.leader_cmd_rate_hz);
  pnh.param("leader_name", p.leader_name, p.leader_name);
  pnh.param("world_frame", p.world_frame, p.world_frame);
  pnh.param("leader_feedback", p.leader_feedback, p.leader_feedback);
  pnh.param("leader_accel_mps2", p.driver.accel_mps2, p.driver.accel_mps2);
  pnh.param("leader_k_x", p.driver.k_x, p.driver.k_x);
  pnh.param("leader_k_y", p.driver.k_y, p.driver.k_y);
  pnh.param("leader_k_theta", p.driver.k_theta, p.driver.k_theta);
  pnh.param("startup_timeout_s", p.startup_timeout_s, p.startup_timeout_s);
  p.wait_for_subscribers.clear();
  pnh.param("wait_for_subscribers", p.wait_for_subscribers, p.wait_for_subscribers);
  p.validate();
  return p;
}

WorldRos::WorldRos(ros::NodeHandle nh, ros::NodeHandle pnh) : params_(loadWorldParams(pnh)), nh_(nh), pnh_(pnh)
{
  scenario_ = loadScenario(params_.scenario_file);  // throws ScenarioError naming the key
  if (params_.rate_factor < 0.0)
    params_.rate_factor = scenario_.rate_factor;
  require(params_.rate_factor > 0.0, "rate_factor", params_.rate_factor, "> 0");
  const std::string leader = "/" + params_.leader_name;
  if (scenario_.leader.mode == "path")
  {
    reference_ = std::make_unique<LeaderReference>(scenario_.leader.start, scenario_.leader.path, params_.driver.accel_mps2);
    cmd_pub_ = nh_.advertise<geometry_msgs::Twist>(leader + "/cmd_vel", 10);
    truth_sub_ = nh_.subscribe(leader + "/base_pose_ground_truth", 10, &WorldRos::truthCallback, this,
                               ros::TransportHints().tcpNoDelay());
    if (!pnh_.hasParam("wait_for_subscribers"))
      params_.wait_for_subscribers.push_back(leader + "/cmd_vel");
  }
  clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  markers_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("markers", 1, true);
  done_pub_ = pnh_.advertise<std_msgs::Bool>("done", 1, true);
  ROS_INFO_STREAM("world: scenario '" << scenario_.name << "' (" << params_.scenario_file << "), duration "
                  << scenario_.duration_s << " s, rate factor " << params_.rate_factor << ", step " << params_.step_s
                  << " s, leader mode " << scenario_.leader.mode << " (" << scenario_.leader.path.size()
                  << " segments), " << scenario_.followers.size() << " follower(s)");
}

void WorldRos::truthCallback(const nav_msgs::Odometry::ConstPtr& msg)
{
  const auto& p = msg->pose.pose;
  const double yaw = yawOf(p.orientation);
  if (!std::isfinite(p.position.x) || !std::isfinite(p.position.y) || !std::isfinite(yaw))
  {
    ROS_WARN_THROTTLE(1.0, "world: non-finite leader ground truth ignored");
    return;
  }
  std::lock_guard<std::mutex> lock(truth_mutex_);
  truth_ = Pose2D{ p.position.x, p.position.y, yaw };
  truth_stamp_ = msg->header.stamp.toSec();
}

void WorldRos::publishStatic()
{
  static tf2_ros::StaticTransformBroadcaster static_tf;
  std::vector<geometry_msgs::TransformStamped> tfs;
  auto add = [&](const std::string& child, const Pose2D& p) {
    geometry_msgs::TransformStamped t;
    t.header.stamp = ros::Time(0);
    t.header.frame_id = params_.world_frame;
    t.child_frame_id = child;
    t.transform.translation.x = p.x;
    t.transform.translation.y = p.y;
    t.transform.rotation = yawQuaternion(p.yaw);
    tfs.push_back(t);
  };
  add(params_.leader_name + "/odom", scenario_.leader.start);
  for (const Follower& f : scenario_.followers)
    add(f.name + "/odom", f.start);
  static_tf.sendTransform(tfs);

  visualization_msgs::MarkerArrayPtr markers(new visualization_msgs::MarkerArray);
  int id = 0;
  for (const Obstacle& o : scenario_.obstacles)
  {
    visualization_msgs::Marker m;
    m.header.frame_id = params_.world_frame;
    m.ns = "obstacles";
    m.id = id++;
    m.type = visualization_msgs::Marker::CUBE;
    m.pose.position.x = o.x;
    m.pose.position.y = o.y;
    m.pose.position.z = 0.5 * o.height;
    m.pose.orientation = yawQuaternion(o.yaw);
    m.scale.x = o.size_x;
    m.scale.y = o.size_y;
    m.scale.z = o.height;
    m.color.r = m.color.g = m.color.b = 0.6f;
    m.color.a = 0.8f;
    markers->markers.push_back(m);
  }
  // the plate: faces backwards (-x of the leader), centred on the leader at the camera's height
  const Target& tg = scenario_.leader.target;
  for (int layer = 0; layer < 2; ++layer)
  {
    visualization_msgs::Marker m;
    m.header.frame_id = params_.leader_name + "/base_link";
    m.ns = "target";
    m.id = layer;
    m.type = visualization_msgs::Marker::CUBE;
    m.pose.position.x = layer == 0 ? 0.0 : -0.002;  // the plate a little in front of its border
    m.pose.position.z = scenario_.camera.mount_z;
    m.pose.orientation.w = 1.0;
    m.scale.x = 0.002;
    m.scale.y = layer == 0 ? tg.width_m + 2.0 * tg.border_m : tg.width_m;
    m.scale.z = layer == 0 ? tg.height_m + 2.0 * tg.border_m : tg.height_m;
    m.color = layer == 0 ? rgba(tg.border_colour) : rgba(tg.colour);
    markers->markers.push_back(m);
  }
  if (reference_)
  {
    visualization_msgs::Marker m;
    m.header.frame_id = params_.world_frame;
    m.ns = "leader_path";
    m.id = 0;
    m.type = visualization_msgs::Marker::LINE_STRIP;
    m.pose.orientation.w = 1.0;
    m.scale.x = 0.01;
    m.color.r = 1.0f;
    m.color.g = 0.8f;
    m.color.a = 1.0f;
    for (const Pose2D& p : LeaderReference::samplePath(scenario_.leader.start, scenario_.leader.path, 0.02))
    {
      geometry_msgs::Point pt;
      pt.x = p.x;
      pt.y = p.y;
      m.points.push_back(pt);
    }
    markers->markers.push_back(m);
  }
  markers_pub_.publish(markers);
  std_msgs::BoolPtr done(new std_msgs::Bool);
  done->data = false;
  done_pub_.publish(done);
}

namespace
{
/// Subscribers (node names) of each topic, from the master's system state.
std::map<std::string, std::set<std::string>> subscribersByTopic()
{
  std::map<std::string, std::set<std::string>> out;
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  if (!ros::master::execute("getSystemState", args, result, payload, false) || payload.size() < 2)
    return out;
  XmlRpc::XmlRpcValue& subs = payload[1];
  for (int i = 0; i < subs.size(); ++i)
    for (int j = 0; j < subs[i][1].size(); ++j)
      out[static_cast<std::string>(subs[i][0])].insert(static_cast<std::string>(subs[i][1][j]));
  return out;
}
}  // namespace

void WorldRos::waitForSubscribers()
{
  // The clock does not start before the bases listen, so the leader starts its path at t = 0.
  std::vector<ros::Publisher> probes;
  for (const std::string& topic : params_.wait_for_subscribers)
    probes.push_back(topic == cmd_pub_.getTopic() ? cmd_pub_ : nh_.advertise<geometry_msgs::Twist>(topic, 1));
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(params_.startup_timeout_s);
  while (ros::ok())
  {
    bool all = true;
    std::string missing;
    for (std::size_t i = 0; i < probes.size(); ++i)
      if (probes[i].getNumSubscribers() == 0)
      {
        all = false;
        missing += " " + params_.wait_for_subscribers[i];
      }
    if (all && !probes.empty())
    {
      // ... and every node behind them listens to /clock, connected, so it sees t = 0 on
      auto subs = subscribersByTopic();
      const auto& clock_nodes = subs["/clock"];
      for (const std::string& topic : params_.wait_for_subscribers)
        for (const std::string& node : subs[ros::names::resolve(topic)])
          if (!clock_nodes.count(node))
          {
            all = false;
            missing += " /clock (by " + node + ")";
          }
      if (clock_pub_.getNumSubscribers() < clock_nodes.size())
      {
        all = false;
        missing += " /clock (connecting)";
      }
    }
    if (all)
      break;
    if (ros::WallTime::now() > deadline)
    {
      ROS_WARN_STREAM("world: starting the clock although nobody subscribes to" << missing << " after "
                      << params_.startup_timeout_s << " s");
      break;
    }
    ros::WallDuration(0.01).sleep();
  }
  ros::WallDuration(0.1).sleep();  // let the new subscribers' /clock connections settle
}

void WorldRos::driveLeader(double t)
{
  BodyTwist cmd;
  if (!reference_->finished())
  {
    // hold each command for one period: take the reference half a period ahead
    const double lead = 0.5 / params_.leader_cmd_rate_hz;
    const BodyTwist ff = reference_->twistAhead(lead);
    cmd = ff;
    Pose2D truth;
    double stamp;
    {
      std::lock_guard<std::mutex> lock(truth_mutex_);
      truth = truth_;
      stamp = truth_stamp_;
    }
    if (params_.leader_feedback && stamp >= 0.0 && stamp <= t && !ref_history_.empty() &&
        stamp >= ref_history_.front().first)
    {
      // the reference at the truth's stamp (history is in 1-step increments)
      const std::size_t i = std::min(ref_history_.size() - 1,
                                     static_cast<std::size_t>(std::lround((stamp - ref_history_.front().first) / params_.step_s)));
      cmd = trackReference(ref_history_[i].second, ff, truth, params_.driver);
    }
  }
  geometry_msgs::TwistPtr msg(new geometry_msgs::Twist);
  msg->linear.x = cmd.v;
  msg->angular.z = cmd.omega;
  cmd_pub_.publish(msg);
}

void WorldRos::run()
{
  publishStatic();
  waitForSubscribers();
  const double step = params_.step_s;
  const long cmd_every = std::max(1L, std::lround(1.0 / (params_.leader_cmd_rate_hz * step)));
  const long history = std::lround(2.0 / step);  // 2 s of reference poses for the feedback
  bool done = false;
  auto wall_start = std::chrono::steady_clock::now();
  long k_anchor = 0;
  for (long k = 0; ros::ok(); ++k)
  {
    const double t = k * step;
    // pace: step k is due at wall_start + (k - k_anchor) * step / rate
    const auto due = wall_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                      std::chrono::duration<double>((k - k_anchor) * step / params_.rate_factor));
    const auto now = std::chrono::steady_clock::now();
    if (due > now)
      std::this_thread::sleep_until(due);
    else if (now - due > std::chrono::milliseconds(200))
    {
      ROS_WARN_THROTTLE(5.0, "world: %.0f ms behind the rate factor %.2f; not catching up (the machine is too slow)",
                        std::chrono::duration<double, std::milli>(now - due).count(), params_.rate_factor);
      wall_start = now;
      k_anchor = k;
    }
    rosgraph_msgs::ClockPtr clock(new rosgraph_msgs::Clock);
    clock->clock = ros::Time(t);
    clock_pub_.publish(clock);

    if (reference_)
    {
      if (k > 0)
        reference_->step(step);
      ref_history_.emplace_back(t, reference_->pose());
      if (static_cast<long>(ref_history_.size()) > history)
        ref_history_.pop_front();
      if (k % cmd_every == 0)
        driveLeader(t);
    }
    if (!done && t >= scenario_.duration_s)
    {
      done = true;
      std_msgs::BoolPtr msg(new std_msgs::Bool);
      msg->data = true;
      done_pub_.publish(msg);
      ROS_INFO_STREAM("world: scenario '" << scenario_.name << "' done at sim time " << t << " s");
    }
  }
}

}  // namespace convoy_sim
