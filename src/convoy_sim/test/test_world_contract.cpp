// rostest of the world + bases contract: /clock at the rate factor, odometry at its rate, a consistent
// tf tree (world -> follower0/odom -> follower0/base_link equals ground truth with no encoder error),
// the watchdog, and the leader retracing the scenario's path primitives.
// Parameters (private): ~scenario_file, ~rate_factor, ~odom_rate_hz.
#include <convoy_common/pose2d.h>
#include <gtest/gtest.h>

#include <cmath>
#include <mutex>
#include <vector>

#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <std_msgs/Bool.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "convoy_sim/leader_driver.h"
#include "convoy_sim/scenario.h"

using namespace convoy_sim;

namespace
{
double yawOf(const geometry_msgs::Quaternion& q)
{
  return convoy_common::quaternionToYaw(q.x, q.y, q.z, q.w);
}

struct Sample
{
  double t;
  Pose2D pose;
  double v;
};

class Recorder
{
public:
  explicit Recorder(const std::string& topic) { sub_ = ros::NodeHandle().subscribe(topic, 1000, &Recorder::cb, this); }
  std::vector<Sample> samples()
  {
    std::lock_guard<std::mutex> l(m_);
    return s_;
  }
  std::vector<nav_msgs::Odometry> messages()
  {
    std::lock_guard<std::mutex> l(m_);
    return msgs_;
  }

private:
  void cb(const nav_msgs::Odometry::ConstPtr& m)
  {
    std::lock_guard<std::mutex> l(m_);
    s_.push_back({ m->header.stamp.toSec(),
                   Pose2D{ m->pose.pose.position.x, m->pose.pose.position.y, yawOf(m->pose.pose.orientation) },
                   m->twist.twist.linear.x });
    msgs_.push_back(*m);
  }
  ros::Subscriber sub_;
  std::mutex m_;
  std::vector<Sample> s_;
  std::vector<nav_msgs::Odometry> msgs_;
};

/// Waits (wall time) until pred() holds; false on timeout.
template <class P>
bool waitFor(P pred, double wall_timeout_s)
{
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(wall_timeout_s);
  while (ros::ok() && ros::WallTime::now() < end)
  {
    if (pred())
      return true;
    ros::WallDuration(0.002).sleep();
  }
  return pred();
}

/// Waits until sim time reaches t.
bool waitSim(double t, double wall_timeout_s)
{
  return waitFor([t] { return ros::Time::now().toSec() >= t; }, wall_timeout_s);
}

// created in main() before the clock starts (the world waits for ~ready to have a subscriber)
Recorder* g_leader_truth = nullptr;
bool g_done = false;
std::mutex g_done_mutex;

std::string scenarioFile()
{
  return ros::NodeHandle("~").param<std::string>("scenario_file", "");
}
double rateFactor()
{
  return ros::NodeHandle("~").param("rate_factor", 4.0);
}
}  // namespace

TEST(WorldContract, ClockRunsAtTheRateFactor)
{
  ASSERT_TRUE(waitSim(0.5, 30.0)) << "no /clock";
  const ros::WallTime w0 = ros::WallTime::now();
  const double s0 = ros::Time::now().toSec();
  ros::WallDuration(1.0).sleep();
  const double rate = (ros::Time::now().toSec() - s0) / (ros::WallTime::now() - w0).toSec();
  const double want = rateFactor();
  EXPECT_LT(rate, want * 1.1) << "sim time faster than the rate factor " << want;
  EXPECT_GT(rate, want * 0.5) << "sim time much slower than the rate factor " << want << " (machine overloaded?)";
}

TEST(WorldContract, OdometryRateTfTreeAndWatchdog)
{
  ros::NodeHandle nh;
  Recorder odom("/follower0/odom"), truth("/follower0/base_pose_ground_truth");
  tf2_ros::Buffer buffer(ros::Duration(30.0));
  tf2_ros::TransformListener listener(buffer);
  ros::Publisher cmd = nh.advertise<geometry_msgs::Twist>("/follower0/cmd_vel", 10);
  ASSERT_TRUE(waitFor([&] { return cmd.getNumSubscribers() > 0; }, 30.0)) << "nobody listens on /follower0/cmd_vel";
  ASSERT_TRUE(waitFor([&] { return !odom.samples().empty(); }, 30.0)) << "no /follower0/odom";

  // drive a curve at 20 Hz of sim time for 2 s
  const double v = 0.2, w = 0.3;
  geometry_msgs::Twist tw;
  tw.linear.x = v;
  tw.angular.z = w;
  const double t_start = ros::Time::now().toSec();
  double last_cmd = t_start;
  for (double t = t_start; t < t_start + 2.0; t += 0.05)
  {
    ASSERT_TRUE(waitSim(t, 10.0));
    last_cmd = ros::Time::now().toSec();
    cmd.publish(tw);
  }
  ASSERT_TRUE(waitSim(last_cmd + 1.5, 20.0));

  // odometry rate over what was recorded
  const auto od = odom.messages();
  ASSERT_GT(od.size(), 20u);
  const double span = od.back().header.stamp.toSec() - od.front().header.stamp.toSec();
  const double rate = (od.size() - 1) / span;
  const double want = ros::NodeHandle("~").param("odom_rate_hz", 50.0);
  EXPECT_NEAR(rate, want, 0.1 * want) << "odometry rate (sim time)";
  EXPECT_EQ(od.back().header.frame_id, "follower0/odom");
  EXPECT_EQ(od.back().child_frame_id, "follower0/base_link");

  // tf chain world -> follower0/odom -> follower0/base_link equals the ground truth at the same stamp
  const auto tr = truth.messages();
  ASSERT_GT(tr.size(), 20u);
  EXPECT_EQ(tr.back().header.frame_id, "world");
  EXPECT_EQ(tr.back().child_frame_id, "follower0/base_link");
  int compared = 0;
  double max_err = 0.0;
  for (const auto& m : tr)
  {
    if (m.header.stamp.toSec() < t_start + 0.5)
      continue;
    geometry_msgs::TransformStamped t;
    try
    {
      t = buffer.lookupTransform("world", "follower0/base_link", m.header.stamp);
    }
    catch (const tf2::TransformException& e)
    {
      continue;  // the newest stamps may not be in the buffer yet
    }
    max_err = std::max(max_err, std::hypot(t.transform.translation.x - m.pose.pose.position.x,
                                           t.transform.translation.y - m.pose.pose.position.y));
    max_err = std::max(max_err, std::fabs(wrapAngle(yawOf(t.transform.rotation) - yawOf(m.pose.pose.orientation))));
    ++compared;
  }
  EXPECT_GT(compared, 20) << "tf world -> follower0/base_link not resolvable at the ground-truth stamps";
  EXPECT_LT(max_err, 1e-6) << "tf chain and ground truth disagree (m / rad)";

  // it moved along the commanded curve, and the watchdog stopped it 0.2 s after the last command
  const auto ts = truth.samples();
  double max_v = 0.0, stop_begin = -1.0, stopped = -1.0;
  for (const auto& s : ts)
  {
    if (s.t < t_start)
      continue;
    max_v = std::max(max_v, s.v);
    if (s.t > last_cmd && stop_begin < 0.0 && s.v < v - 1e-9 && max_v >= v - 1e-9)
      stop_begin = s.t;
    if (s.t > last_cmd && stopped < 0.0 && std::fabs(s.v) < 1e-9)
      stopped = s.t;
  }
  EXPECT_NEAR(max_v, v, 1e-9) << "never reached the commanded speed";
  // decelerating starts after the 0.2 s timeout (+ one 50 Hz sample and the delivery latency)
  EXPECT_GT(stop_begin, last_cmd + 0.2 - 1e-3) << "slowed down before the watchdog timeout";
  EXPECT_LT(stop_begin, last_cmd + 0.2 + 0.02 + 0.02) << "did not slow down 0.2 s after the last command";
  // then 0.2 m/s at 0.3 m/s^2 takes 0.67 s to stop
  EXPECT_GT(stopped, 0.0) << "the base never stopped";
  EXPECT_LT(stopped, last_cmd + 0.2 + 0.2 / 0.3 + 0.06);
}

TEST(WorldContract, LeaderRetracesThePrimitives)
{
  const Scenario sc = loadScenario(scenarioFile());
  ASSERT_TRUE(waitFor(
      [&] {
        std::lock_guard<std::mutex> l(g_done_mutex);
        return g_done;
      },
      3.0 * sc.duration_s / rateFactor() + 30.0))
      << "/world/done never came";
  const auto samples = g_leader_truth->samples();
  ASSERT_GT(samples.size(), 50u);
  const auto poly = LeaderReference::samplePath(sc.leader.start, sc.leader.path, 0.002);
  // the same reference the world runs, stepped in the world's 1 ms steps: the leader at sim time t
  // must be where it is at t, whatever the rate factor
  LeaderReference ref(sc.leader.start, sc.leader.path, 0.25);
  long k = 0;
  double max_dev = 0.0, max_lag = 0.0;
  for (const auto& s : samples)
  {
    while ((k + 1) * 0.001 <= s.t + 1e-9)
    {
      ref.step(0.001);
      ++k;
    }
    max_dev = std::max(max_dev, LeaderReference::distanceToPolyline(poly, s.pose.x, s.pose.y));
    max_lag = std::max(max_lag, std::hypot(s.pose.x - ref.pose().x, s.pose.y - ref.pose().y));
  }
  const Pose2D end = ref.segmentEnds().back();
  EXPECT_LT(max_dev, 0.5e-3) << "leader's true path off the primitives (m)";
  // along-track lag is the command latency times the speed: 1 mm at any rate factor here
  EXPECT_LT(max_lag, 1.0e-3) << "leader's true pose vs the reference at equal sim times (m)";
  EXPECT_LT(std::hypot(samples.back().pose.x - end.x, samples.back().pose.y - end.y), 1e-3)
      << "leader did not reach the end";
  RecordProperty("leader_max_path_deviation_mm", std::to_string(max_dev * 1e3));
  RecordProperty("leader_max_lag_mm", std::to_string(max_lag * 1e3));
  printf("[ leader ] rate %.1f: max deviation from the primitives %.3f mm, from the reference at equal times %.3f mm\n",
         rateFactor(), max_dev * 1e3, max_lag * 1e3);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_world_contract");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  ros::NodeHandle nh;
  Recorder leader("/leader/base_pose_ground_truth");
  g_leader_truth = &leader;
  boost::function<void(const std_msgs::Bool::ConstPtr&)> on_done = [](const std_msgs::Bool::ConstPtr& m) {
    std::lock_guard<std::mutex> l(g_done_mutex);
    g_done = g_done || m->data;
  };
  ros::Subscriber done_sub = nh.subscribe<std_msgs::Bool>("/world/done", 1, on_done);
  // the world starts its clock once this has a subscriber (its ~wait_for_subscribers)
  boost::function<void(const geometry_msgs::Twist::ConstPtr&)> ignore = [](const geometry_msgs::Twist::ConstPtr&) {};
  ros::Subscriber ready = nh.subscribe<geometry_msgs::Twist>("/test_world_contract/ready", 1, ignore);
  return RUN_ALL_TESTS();
}
