#include "convoy_sim/world_ros.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <convoy_sim/WorldState.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/master.h>
#include <rosgraph_msgs/Clock.h>
#include <std_msgs/Bool.h>
#include <std_msgs/Header.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <visualization_msgs/MarkerArray.h>

#include "convoy_sim/base_sim_ros.h"
#include "convoy_sim/metrics.h"
#include "odometry_msg.h"

namespace convoy_sim
{
namespace
{
// the stage vehicle_sim reports on pipeline_timing for a frame its camera did not take (a fault)
const char* const kCameraSilentStage = "camera_silent";
}  // namespace

namespace
{
constexpr std::int64_t kNsPerS = 1000000000LL;

void require(bool ok, const std::string& name, double value, const std::string& range)
{
  if (!ok || std::isnan(value))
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

ros::Time toTime(std::int64_t ns)
{
  ros::Time t;
  t.fromNSec(static_cast<std::uint64_t>(ns));
  return t;
}

double toSec(std::int64_t ns)
{
  return static_cast<double>(ns) / static_cast<double>(kNsPerS);
}

void fillOdometry(nav_msgs::Odometry& m, const ros::Time& stamp, const std::string& frame, const std::string& child,
                  const Pose2D& pose, const BodyTwist& twist)
{
  convoy_sim::fillOdometry(m, stamp, frame, child, pose.x, pose.y, pose.yaw, twist.v, twist.omega);
}

/// The stages of a follower's chain in the order a frame passes them, with the nodelet that does each.
const std::vector<std::pair<std::string, std::string>>& chainStages()
{
  static const std::vector<std::pair<std::string, std::string>> stages = { { "camera", "vehicle_sim" },
                                                                           { "tracker", "snake_tracker" },
                                                                           { "interface", "interface" },
                                                                           { "planner", "planner" },
                                                                           { "controller", "controller" } };
  return stages;
}
}  // namespace

void WorldParams::validate() const
{
  if (scenario_file.empty())
    throw std::invalid_argument("scenario_file = '': required (a scenario YAML, docs/scenarios.md)");
  if (rate_factor >= 0.0 && !std::isinf(rate_factor))
    require(rate_factor > 0.0 && rate_factor <= 1000.0, "rate_factor", rate_factor,
            "in (0, 1000] (sim s per wall s), \"max\", or < 0 for the scenario's");
  require(lockstep >= -1 && lockstep <= 1, "lockstep", lockstep, "-1 (the scenario's), 0 or 1");
  require(lockstep_timeout_s > 0.0 && lockstep_timeout_s <= 3600.0, "lockstep_timeout_s", lockstep_timeout_s,
          "in (0, 3600] s (wall)");
  require(startup_timeout_s > 0.0 && startup_timeout_s <= 3600.0, "startup_timeout_s", startup_timeout_s,
          "in (0, 3600] s (wall)");
  require(state_rate_hz >= 1.0 && state_rate_hz <= 1000.0, "state_rate_hz", state_rate_hz, "in [1, 1000] Hz");
  require(leader_cmd_rate_hz >= 10.0 && leader_cmd_rate_hz <= 1000.0, "leader_cmd_rate_hz", leader_cmd_rate_hz,
          "in [10, 1000] Hz");
  require(reference_step_s > 0.0 && reference_step_s <= 0.01, "reference_step_s", reference_step_s, "in (0, 0.01] s");
  require(std::isnan(pipeline_latency_s) || pipeline_latency_s < 0.0 || pipeline_latency_s <= 1.0, "pipeline_latency_s",
          pipeline_latency_s, "in [0, 1] s, or < 0 for the scenario's");
  driver.validate();
  leader_base.validate();
  follower_base.validate();
}

WorldParams loadWorldParams(const ros::NodeHandle& pnh)
{
  WorldParams p;
  pnh.param("scenario_file", p.scenario_file, p.scenario_file);
  XmlRpc::XmlRpcValue rate;
  if (pnh.getParam("rate_factor", rate))
  {
    if (rate.getType() == XmlRpc::XmlRpcValue::TypeString && static_cast<std::string>(rate) == "max")
      p.rate_factor = std::numeric_limits<double>::infinity();
    else if (rate.getType() == XmlRpc::XmlRpcValue::TypeDouble)
      p.rate_factor = static_cast<double>(rate);
    else if (rate.getType() == XmlRpc::XmlRpcValue::TypeInt)
      p.rate_factor = static_cast<int>(rate);
    else
      throw std::invalid_argument("rate_factor: must be a number or \"max\"");
  }
  pnh.param("lockstep", p.lockstep, p.lockstep);
  pnh.param("pipeline_latency_s", p.pipeline_latency_s, p.pipeline_latency_s);
  pnh.param("lockstep_timeout_s", p.lockstep_timeout_s, p.lockstep_timeout_s);
  pnh.param("startup_timeout_s", p.startup_timeout_s, p.startup_timeout_s);
  pnh.param("state_rate_hz", p.state_rate_hz, p.state_rate_hz);
  pnh.param("leader_cmd_rate_hz", p.leader_cmd_rate_hz, p.leader_cmd_rate_hz);
  pnh.param("reference_step_s", p.reference_step_s, p.reference_step_s);
  pnh.param("leader_name", p.leader_name, p.leader_name);
  pnh.param("world_frame", p.world_frame, p.world_frame);
  pnh.param("leader_feedback", p.leader_feedback, p.leader_feedback);
  pnh.param("leader_accel_mps2", p.driver.accel_mps2, p.driver.accel_mps2);
  pnh.param("leader_k_x", p.driver.k_x, p.driver.k_x);
  pnh.param("leader_k_y", p.driver.k_y, p.driver.k_y);
  pnh.param("leader_k_theta", p.driver.k_theta, p.driver.k_theta);
  readDiffDriveParams(ros::NodeHandle(pnh, "leader_base"), p.leader_base);
  readDiffDriveParams(ros::NodeHandle(pnh, "follower_base"), p.follower_base);
  p.wait_for_subscribers.clear();
  pnh.param("wait_for_subscribers", p.wait_for_subscribers, p.wait_for_subscribers);
  pnh.param("state_subscribers", p.state_subscribers, p.state_subscribers);
  pnh.param("chain_topics", p.chain_topics, p.chain_topics);
  pnh.param("lockstep_observers", p.lockstep_observers, p.lockstep_observers);
  pnh.param("error_file", p.error_file, p.error_file);
  pnh.param("latency_file", p.latency_file, p.latency_file);
  p.validate();
  return p;
}

WorldRos::WorldRos(ros::NodeHandle nh, ros::NodeHandle pnh) : params_(loadWorldParams(pnh)), nh_(nh), pnh_(pnh)
{
  scenario_ = loadScenario(params_.scenario_file);  // throws ScenarioError naming the key
  rate_ = params_.rate_factor < 0.0 ? scenario_.rate_factor : params_.rate_factor;
  lockstep_ = params_.lockstep < 0 ? scenario_.lockstep : params_.lockstep == 1;
  latency_s_ = params_.pipeline_latency_s < 0.0 ? scenario_.pipeline_latency_s : params_.pipeline_latency_s;
  if (std::isinf(rate_) && !lockstep_)
    throw std::invalid_argument("rate_factor = max needs lock-step (a free-running world is paced by the wall clock)");

  // the vehicles: leader first (index 0), then the followers; one RNG stream each from the scenario's seed
  const auto seed_of = [this](std::size_t index) {
    return static_cast<std::uint32_t>(scenario_.seed) * 1000u + static_cast<std::uint32_t>(index);
  };
  DiffDriveParams lp = params_.leader_base;
  lp.seed = seed_of(0);
  plants_.emplace_back(params_.leader_name, lp, scenario_.leader.start);
  for (std::size_t i = 0; i < scenario_.followers.size(); ++i)
  {
    const Follower& f = scenario_.followers[i];
    DiffDriveParams fp = params_.follower_base;
    fp.wheel_radius_error_right = f.odometry.wheel_radius_error_right;
    fp.wheel_radius_error_left = f.odometry.wheel_radius_error_left;
    fp.slip_noise = f.odometry.slip_noise;
    fp.seed = seed_of(i + 1);
    plants_.emplace_back(f.name, fp, f.start);
  }

  const std::string leader = "/" + params_.leader_name;
  if (scenario_.leader.mode == "path")
    reference_ = std::make_unique<LeaderReference>(
        scenario_.leader.start, scenario_.leader.path,
        scenario_.leader.accel_mps2 > 0.0 ? scenario_.leader.accel_mps2 : params_.driver.accel_mps2);
  else
    leader_cmd_sub_ = nh_.subscribe(leader + "/cmd_vel", 10, &WorldRos::leaderCmdCallback, this,
                                    ros::TransportHints().tcpNoDelay());

  followers_.resize(scenario_.followers.size());
  for (std::size_t i = 0; i < followers_.size(); ++i)
  {
    FollowerLink& f = followers_[i];
    f.name = scenario_.followers[i].name;
    f.plant = i + 1;
    const std::string ns = "/" + f.name + "/";
    f.cmd_sub = nh_.subscribe<topic_tools::ShapeShifter>(
        ns + "cmd_vel", 10,
        boost::function<void(const topic_tools::ShapeShifter::ConstPtr&)>(
            [this, i](const topic_tools::ShapeShifter::ConstPtr& m) { cmdCallback(i, m); }),
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
    if (lockstep_)
      f.timing_sub = nh_.subscribe<convoy_msgs::StageTiming>(
          ns + "pipeline_timing", 50,
          boost::function<void(const convoy_msgs::StageTiming::ConstPtr&)>(
              [this, i](const convoy_msgs::StageTiming::ConstPtr& m) { timingCallback(i, m); }));
  }

  if (lockstep_)
  {
    std::vector<std::string> observers = params_.lockstep_observers;
    // a camera on a pan joint: each follower's vehicle_sim acknowledges that frame's pan command
    // (docs/pan.md), so the command is in its queue before the next state
    if (scenario_.camera.pan.enabled)
      for (const Follower& f : scenario_.followers)
        observers.push_back("/" + f.name + "/pan/ack");
    observers_.resize(observers.size());
    for (std::size_t i = 0; i < observers_.size(); ++i)
    {
      observers_[i].topic = observers[i];
      observers_[i].sub = nh_.subscribe<std_msgs::Header>(
          observers_[i].topic, 100,
          boost::function<void(const std_msgs::Header::ConstPtr&)>([this, i](const std_msgs::Header::ConstPtr& m) {
            std::lock_guard<std::mutex> lock(mutex_);
            observers_[i].acked_ns = std::max(observers_[i].acked_ns, static_cast<std::int64_t>(m->stamp.toNSec()));
            answered_.notify_all();
          }),
          ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
    }
  }
  clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  state_pub_ = nh_.advertise<convoy_sim::WorldState>("/world/state", 100);
  leader_odom_pub_ = nh_.advertise<nav_msgs::Odometry>(leader + "/odom", 10);
  leader_truth_pub_ = nh_.advertise<nav_msgs::Odometry>(leader + "/base_pose_ground_truth", 10);
  markers_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("markers", 1, true);
  done_pub_ = pnh_.advertise<std_msgs::Bool>("done", 1, true);
  ROS_INFO_STREAM(
      "world: scenario '" << scenario_.name << "' (" << params_.scenario_file << "), duration " << scenario_.duration_s
                          << " s, " << (lockstep_ ? "lock-step" : "free-running") << ", rate factor "
                          << (std::isinf(rate_) ? std::string("max") : std::to_string(rate_)) << ", pipeline latency "
                          << latency_s_ << " s, camera frames at " << scenario_.camera.rate_hz << " Hz, states at "
                          << params_.state_rate_hz << " Hz, leader mode " << scenario_.leader.mode << " ("
                          << scenario_.leader.path.size() << " segments), " << scenario_.followers.size()
                          << " follower(s)");
}

void WorldRos::cmdCallback(std::size_t index, const topic_tools::ShapeShifter::ConstPtr& msg)
{
  double v = 0.0, w = 0.0;
  bool stamped = false;
  std::int64_t stamp_ns = 0;
  try
  {
    if (msg->getDataType() == "geometry_msgs/TwistStamped")
    {
      const auto m = msg->instantiate<geometry_msgs::TwistStamped>();
      v = m->twist.linear.x;
      w = m->twist.angular.z;
      stamped = true;
      stamp_ns = static_cast<std::int64_t>(m->header.stamp.toNSec());
    }
    else if (msg->getDataType() == "geometry_msgs/Twist")
    {
      const auto m = msg->instantiate<geometry_msgs::Twist>();
      v = m->linear.x;
      w = m->angular.z;
    }
    else
    {
      ROS_WARN_THROTTLE(5.0, "world: /%s/cmd_vel of type %s ignored: Twist or TwistStamped expected",
                        followers_[index].name.c_str(), msg->getDataType().c_str());
      return;
    }
  }
  catch (const std::exception& e)
  {
    ROS_WARN_THROTTLE(5.0, "world: /%s/cmd_vel unreadable (%s): ignored", followers_[index].name.c_str(), e.what());
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  FollowerLink& f = followers_[index];
  ++f.commands;
  // lock-step: the command of the frame at `stamp` reaches the wheels at stamp + latency; free-running
  // (or an unstamped command): now, as it arrives
  const double apply = lockstep_ && stamped ? toSec(stamp_ns) + latency_s_ : now_s_;
  if (lockstep_ && !stamped)
    ROS_WARN_THROTTLE(5.0,
                      "world: /%s/cmd_vel is an unstamped Twist: lock-step cannot tell which frame it answers "
                      "(run the controller with cmd_vel_stamped: true); applied as it arrives",
                      f.name.c_str());
  if (apply < now_s_ - 1e-9)
    ++f.late;
  if (!lockstep_ && stamped && stamp_ns > 0)
  {
    // sim time of the arrival: the world's time plus the wall time since it got there, at the rate
    const double since = std::chrono::duration<double>(std::chrono::steady_clock::now() - now_wall_).count();
    f.latency_s.push_back(now_s_ + std::min(since * rate_, 0.1) - toSec(stamp_ns));
  }
  if (!plants_[f.plant].command(apply, v, w))
  {
    ROS_WARN_THROTTLE(5.0, "world: /%s/cmd_vel non-finite (%g, %g): ignored", f.name.c_str(), v, w);
    return;
  }
  // the answer to the frame being waited for (a command stamped earlier, e.g. a controller's zero at
  // start-up, answers nothing)
  if (stamped && stamp_ns == awaited_ns_)
  {
    f.last_cmd_ns = stamp_ns;
    answered_.notify_all();
  }
}

void WorldRos::timingCallback(std::size_t index, const convoy_msgs::StageTiming::ConstPtr& msg)
{
  std::lock_guard<std::mutex> lock(mutex_);
  std::int64_t& s = followers_[index].stage_ns[msg->stage];
  s = std::max(s, static_cast<std::int64_t>(msg->header.stamp.toNSec()));
  if (msg->stage == kCameraSilentStage && s == awaited_ns_)
    answered_.notify_all();
}

void WorldRos::leaderCmdCallback(const geometry_msgs::Twist::ConstPtr& msg)
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (!plants_[0].command(now_s_, msg->linear.x, msg->angular.z))
    ROS_WARN_THROTTLE(5.0, "world: /%s/cmd_vel non-finite: ignored", params_.leader_name.c_str());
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

bool WorldRos::waitForNodes()
{
  // The clock does not start before everything that must see t = 0 listens: the topics the
  // launch file names (the recorder's gate), every /world/state subscriber (at least one per follower:
  // its vehicle nodelet) and, in lock-step, every follower's whole chain and its command connection.
  const std::size_t state_subs = params_.state_subscribers >= 0 ? static_cast<std::size_t>(params_.state_subscribers)
                                                                : followers_.size();
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(params_.startup_timeout_s);
  std::string missing;
  while (ros::ok())
  {
    missing.clear();
    auto subs = subscribersByTopic();
    for (const std::string& topic : params_.wait_for_subscribers)
      if (subs[ros::names::resolve(topic)].empty())
        missing += " " + topic;
    // at least one subscriber per follower, and every node the master lists as a subscriber connected
    // (the recorder subscribes too: counting to one per follower let a vehicle nodelet still connecting
    // miss the frame at t = 0, and the lock-step world then waited for its command in vain)
    const std::size_t state_needed = std::max(state_subs, subs[ros::names::resolve("/world/state")].size());
    if (state_pub_.getNumSubscribers() < state_needed)
      missing += " /world/state (" + std::to_string(state_pub_.getNumSubscribers()) + " of " +
                 std::to_string(state_needed) + " subscribers connected)";
    if (lockstep_)
      for (const Observer& o : observers_)
        if (o.sub.getNumPublishers() == 0)
          missing += " " + o.topic + " (an observer of the frames)";
    if (lockstep_)
      for (const FollowerLink& f : followers_)
      {
        if (f.cmd_sub.getNumPublishers() == 0)
          missing += " /" + f.name + "/cmd_vel (no controller connected)";
        for (const std::string& t : params_.chain_topics)
          if (subs["/" + f.name + "/" + t].empty())
            missing += " /" + f.name + "/" + t;
      }
    if (missing.empty())
    {
      // ... and every node behind those topics listens to /clock, connected, so it sees t = 0 on
      const auto& clock_nodes = subs["/clock"];
      for (const std::string& topic : params_.wait_for_subscribers)
        for (const std::string& node : subs[ros::names::resolve(topic)])
          if (!clock_nodes.count(node))
            missing += " /clock (by " + node + ")";
      if (clock_pub_.getNumSubscribers() < clock_nodes.size())
        missing += " /clock (connecting)";
    }
    if (missing.empty())
      break;
    if (ros::WallTime::now() > deadline)
    {
      if (lockstep_)
      {
        fail("lock-step: not every node is up after " + std::to_string(params_.startup_timeout_s) +
             " s (wall): waiting for" + missing);
        return false;
      }
      ROS_WARN_STREAM("world: starting the clock although waiting for" << missing << " after "
                                                                       << params_.startup_timeout_s << " s");
      break;
    }
    ros::WallDuration(0.01).sleep();
  }
  ros::WallDuration(0.2).sleep();  // let the last connections settle
  return ros::ok();
}

void WorldRos::driveLeader(double t)
{
  // in-process: the leader's true pose and the reference at the same instant, no transport delay
  BodyTwist cmd;
  if (!reference_->finished())
  {
    // the command is held for one period: take the reference half a period ahead
    const BodyTwist ff = reference_->twistAhead(0.5 / params_.leader_cmd_rate_hz);
    cmd = params_.leader_feedback ? trackReference(reference_->pose(), ff, plants_[0].base().truePose(), params_.driver)
                                  : ff;
  }
  plants_[0].command(t, cmd.v, cmd.omega);
}

void WorldRos::publishState(std::int64_t t_ns, bool frame, std::uint64_t frame_index)
{
  const ros::Time stamp = toTime(t_ns);
  rosgraph_msgs::ClockPtr clock(new rosgraph_msgs::Clock);
  clock->clock = stamp;
  clock_pub_.publish(clock);

  convoy_sim::WorldStatePtr s(new convoy_sim::WorldState);
  s->header.stamp = stamp;
  s->header.frame_id = params_.world_frame;
  s->frame = frame;
  s->frame_index = frame_index;
  s->lockstep = lockstep_;
  nav_msgs::OdometryPtr odom(new nav_msgs::Odometry), truth(new nav_msgs::Odometry);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    s->vehicles.resize(plants_.size());
    for (std::size_t i = 0; i < plants_.size(); ++i)
    {
      const VehiclePlant& p = plants_[i];
      convoy_sim::VehicleState& v = s->vehicles[i];
      v.name = p.name();
      const DiffDrive& b = p.base();
      v.truth.x = b.truePose().x;
      v.truth.y = b.truePose().y;
      v.truth.theta = b.truePose().yaw;
      v.truth_v = b.trueTwist().v;
      v.truth_omega = b.trueTwist().omega;
      v.odom.x = b.odomPose().x;
      v.odom.y = b.odomPose().y;
      v.odom.theta = b.odomPose().yaw;
      v.odom_v = b.odomTwist().v;
      v.odom_omega = b.odomTwist().omega;
      const BodyTwist c = p.executing();
      v.command.linear.x = c.v;
      v.command.angular.z = c.omega;
    }
    const DiffDrive& l = plants_[0].base();
    fillOdometry(*odom, stamp, params_.leader_name + "/odom", params_.leader_name + "/base_link", l.odomPose(),
                 l.odomTwist());
    fillOdometry(*truth, stamp, params_.world_frame, params_.leader_name + "/base_link", l.truePose(), l.trueTwist());
  }
  state_pub_.publish(s);
  // the leader has no vehicle nodelet: its odometry, truth and tf for rviz and tools come from here
  geometry_msgs::TransformStamped t;
  t.header = odom->header;
  t.child_frame_id = odom->child_frame_id;
  t.transform.translation.x = odom->pose.pose.position.x;
  t.transform.translation.y = odom->pose.pose.position.y;
  t.transform.rotation = odom->pose.pose.orientation;
  tf_.sendTransform(t);
  leader_odom_pub_.publish(odom);
  leader_truth_pub_.publish(truth);
}

std::string WorldRos::whoIsLate(const FollowerLink& f, std::int64_t t_ns) const
{
  std::ostringstream os;
  std::string first_silent;
  os << "the frame at " << toSec(t_ns) << " s got no command from /" << f.name << "/controller within "
     << frameTimeoutS() << " s (wall); last frame each stage reported:";
  for (const auto& [stage, node] : chainStages())
  {
    const auto it = f.stage_ns.find(stage);
    os << " " << stage << " ";
    if (it == f.stage_ns.end())
      os << "never";
    else
      os << toSec(it->second) << " s";
    if (first_silent.empty() && (it == f.stage_ns.end() || it->second < t_ns))
      first_silent = "/" + f.name + "/" + node;
  }
  if (!first_silent.empty())
    os << " -> " << first_silent << " did not answer";
  return os.str();
}

double WorldRos::frameTimeoutS() const
{
  // the first frame may meet nodes still setting up (tf listeners, first colour search) on a loaded
  // machine: it gets the start-up timeout; every later frame the lock-step timeout
  return frames_answered_ == 0 ? std::max(params_.lockstep_timeout_s, params_.startup_timeout_s)
                               : params_.lockstep_timeout_s;
}

bool WorldRos::waitForCommands(std::int64_t t_ns)
{
  std::unique_lock<std::mutex> lock(mutex_);
  const double timeout_s = frameTimeoutS();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;)
  {
    // a follower whose camera did not take this frame (an injected fault: vehicle_sim reports stage
    // camera_silent) has no command to send for it, and the observers, which acknowledge a frame once
    // every follower's controller answered it, cannot acknowledge it: the frame is not waited for
    bool all = true, silent = false;
    for (const FollowerLink& f : followers_)
    {
      const auto it = f.stage_ns.find(kCameraSilentStage);
      const bool f_silent = it != f.stage_ns.end() && it->second == t_ns;
      silent = silent || f_silent;
      all = all && (f.last_cmd_ns >= t_ns || f_silent);
    }
    for (const Observer& o : observers_)
      all = all && (o.acked_ns >= t_ns || silent);
    if (all)
    {
      ++frames_answered_;
      return true;
    }
    if (!ros::ok())
      return false;
    if (std::chrono::steady_clock::now() >= deadline)
      break;
    answered_.wait_for(lock, std::chrono::milliseconds(100));
  }
  std::string why;
  for (const FollowerLink& f : followers_)
    if (f.last_cmd_ns < t_ns)
      why += (why.empty() ? "" : "; ") + whoIsLate(f, t_ns);
  for (const Observer& o : observers_)
    if (o.acked_ns < t_ns)
      why += (why.empty() ? "" : "; ") + std::string("the frame at ") + std::to_string(toSec(t_ns)) +
             " s was not acknowledged on " + o.topic + " within " + std::to_string(timeout_s) + " s (wall)";
  lock.unlock();
  fail("lock-step: " + why);
  return false;
}

void WorldRos::writeLatency() const
{
  if (params_.latency_file.empty())
    return;
  std::ofstream out(params_.latency_file);
  out << "{\"lockstep\": " << (lockstep_ ? "true" : "false") << ", \"rate_factor\": " << rate_ << ", \"followers\": {";
  std::lock_guard<std::mutex> lock(mutex_);
  for (std::size_t i = 0; i < followers_.size(); ++i)
  {
    const auto& v = followers_[i].latency_s;
    const auto json = [](const std::optional<double>& x) { return x ? std::to_string(*x) : std::string("null"); };
    out << (i ? ", " : "") << "\"" << followers_[i].name << "\": {\"median_s\": " << json(quantile(v, 0.5))
        << ", \"p10_s\": " << json(quantile(v, 0.1)) << ", \"p90_s\": " << json(quantile(v, 0.9))
        << ", \"n\": " << v.size() << "}";
  }
  out << "}}\n";
}

void WorldRos::fail(const std::string& why)
{
  ROS_FATAL_STREAM("world: " << why);
  if (!params_.error_file.empty())
  {
    std::ofstream out(params_.error_file);
    out << why << "\n";
  }
}

int WorldRos::run()
{
  publishStatic();
  if (!waitForNodes())
    return ros::ok() ? 1 : 0;

  const double frame_period_ns = 1e9 / scenario_.camera.rate_hz;
  const double state_period_ns = 1e9 / params_.state_rate_hz;
  const double cmd_period_ns = 1e9 / params_.leader_cmd_rate_hz;
  const auto ref_step_ns = static_cast<std::int64_t>(std::llround(params_.reference_step_s * 1e9));
  const auto end_ns = static_cast<std::int64_t>(std::llround(scenario_.duration_s * 1e9));
  std::int64_t frame_k = 0, state_k = 0, cmd_k = 0;
  std::int64_t ref_ns = 0;
  bool done = false;

  auto wall_start = std::chrono::steady_clock::now();
  std::int64_t t_anchor_ns = 0;
  std::int64_t t_ns = 0;
  while (ros::ok())
  {
    const std::int64_t frame_ns = std::llround(static_cast<double>(frame_k) * frame_period_ns);
    const std::int64_t state_ns = std::llround(static_cast<double>(state_k) * state_period_ns);
    const std::int64_t cmd_ns = reference_ ? std::llround(static_cast<double>(cmd_k) * cmd_period_ns)
                                           : std::numeric_limits<std::int64_t>::max();
    t_ns = std::min({ frame_ns, state_ns, cmd_ns });

    // pace: never ahead of rate_factor x wall time (lock-step: a cap; free-running: the pace itself)
    if (!std::isinf(rate_))
    {
      const auto due = wall_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                        std::chrono::duration<double>(toSec(t_ns - t_anchor_ns) / rate_));
      const auto now = std::chrono::steady_clock::now();
      if (due > now)
        std::this_thread::sleep_until(due);
      else if (now - due > std::chrono::milliseconds(200))
      {
        if (!lockstep_)
          ROS_WARN_THROTTLE(5.0,
                            "world: %.0f ms behind the rate factor %.2f; not catching up (the machine is too slow)",
                            std::chrono::duration<double, std::milli>(now - due).count(), rate_);
        wall_start = now;
        t_anchor_ns = t_ns;
      }
    }

    // the leader reference in its fixed steps, then every vehicle to t
    if (reference_)
      while (ref_ns + ref_step_ns <= t_ns)
      {
        reference_->step(params_.reference_step_s);
        ref_ns += ref_step_ns;
      }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      now_s_ = toSec(t_ns);
      now_wall_ = std::chrono::steady_clock::now();
      for (VehiclePlant& p : plants_)
        p.advanceTo(now_s_);
      if (t_ns == cmd_ns)
        driveLeader(now_s_);
    }
    if (t_ns == cmd_ns)
      ++cmd_k;

    const bool frame = t_ns == frame_ns;
    if (frame && lockstep_)
    {
      std::lock_guard<std::mutex> lock(mutex_);
      awaited_ns_ = t_ns;
    }
    if (frame || t_ns == state_ns)
      publishState(t_ns, frame, static_cast<std::uint64_t>(frame_k));
    if (t_ns == state_ns)
      ++state_k;
    if (frame)
    {
      ++frame_k;
      if (lockstep_ && !waitForCommands(t_ns))
        return ros::ok() ? 1 : 0;
    }

    if (!done && t_ns >= end_ns)
    {
      done = true;
      std_msgs::BoolPtr msg(new std_msgs::Bool);
      msg->data = true;
      done_pub_.publish(msg);
      std::uint64_t late = 0;
      for (const FollowerLink& f : followers_)
        late += f.late;
      writeLatency();
      ROS_INFO_STREAM("world: scenario '" << scenario_.name << "' done at sim time " << toSec(t_ns) << " s"
                                          << (late ? " (" + std::to_string(late) +
                                                         " commands arrived after their "
                                                         "apply time)"
                                                   : std::string()));
    }
  }
  return 0;
}

}  // namespace convoy_sim
