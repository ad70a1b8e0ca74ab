// rostest of convoy_planner/PlannerNodelet: a simulated follower (tf + odom) drives forward at
// 0.1 m/s while a leader 1.5 m ahead drives at 0.3 m/s along odom x; breadcrumbs at 5 Hz in the
// follower's base_link, stamped 50 ms in the past. Checks DesiredState, Path, markers and rates,
// then that NaN and unknown-frame crumbs are rejected and that the state goes STALE; then faults:
// tf lost (crumbs dropped and counted, STALE, the desired speed decays to 0, recovery when tf is
// back) and a reconfigure that refuses (-1 m, NaN: the server keeps the last valid value); then path
// memory: valid:false crumbs (target lost) -> LOST_FOLLOWING_PATH / LOST_STOPPED at rest, valid ones -> TRACKING.
#include <convoy_msgs/Breadcrumb.h>
#include <convoy_msgs/DesiredState.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <dynamic_reconfigure/Reconfigure.h>
#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>
#include <visualization_msgs/MarkerArray.h>

#include <atomic>
#include <cmath>
#include <functional>
#include <mutex>
#include <set>
#include <thread>

#include <reconfigure_client.h>  // convoy_common/test: the set_parameters client of the rostests

namespace
{
constexpr double kFollowerSpeed = 0.1;  // m/s
constexpr double kLeaderSpeed = 0.3;    // m/s (6 cm between 5 Hz crumbs: above the 5 cm uniqueness radius)
constexpr double kLeaderStart = 1.5;    // m
const std::string kOdom = "follower0/odom";
const std::string kBase = "follower0/base_link";

class PlannerRosTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    state_sub_ = nh_.subscribe("desired_state", 100, &PlannerRosTest::onState, this);
    path_sub_ = nh_.subscribe("planned_path", 10, &PlannerRosTest::onPath, this);
    markers_sub_ = nh_.subscribe("breadcrumb_markers", 10, &PlannerRosTest::onMarkers, this);
    pose_sub_ = nh_.subscribe("desired_pose", 10, &PlannerRosTest::onPose, this);
    diag_sub_ = nh_.subscribe("/diagnostics", 100, &PlannerRosTest::onDiagnostics, this);
    crumb_pub_ = nh_.advertise<convoy_msgs::Breadcrumb>("breadcrumb", 10);
    odom_pub_ = nh_.advertise<nav_msgs::Odometry>("odom", 10);
    spinner_.start();
    start_ = ros::Time::now();
    world_ = std::thread([this] { worldLoop(); });
  }
  void TearDown() override
  {
    stop_ = true;
    world_.join();
    spinner_.stop();
  }

  double followerX(const ros::Time& t) const { return kFollowerSpeed * (t - start_).toSec(); }
  double leaderX(const ros::Time& t) const { return kLeaderStart + kLeaderSpeed * (t - start_).toSec(); }

  // tf + odom at 50 Hz; crumbs at 5 Hz while crumbs_on_
  void worldLoop()
  {
    tf2_ros::TransformBroadcaster tfb;
    ros::Rate rate(50.0);
    int k = 0;
    while (!stop_ && ros::ok())
    {
      const ros::Time now = ros::Time::now();
      geometry_msgs::TransformStamped tf;
      tf.header.stamp = now;
      tf.header.frame_id = kOdom;
      tf.child_frame_id = kBase;
      tf.transform.translation.x = followerX(now);
      tf.transform.rotation.w = 1.0;
      if (tf_on_)
        tfb.sendTransform(tf);
      nav_msgs::Odometry odom;
      odom.header = tf.header;
      odom.child_frame_id = kBase;
      odom.pose.pose.position.x = tf.transform.translation.x;
      odom.pose.pose.orientation.w = 1.0;
      odom.twist.twist.linear.x = kFollowerSpeed;
      odom_pub_.publish(odom);
      if (crumbs_on_ && k % 10 == 5)
      {
        convoy_msgs::Breadcrumb c;
        c.header.stamp = now - ros::Duration(0.05);
        c.header.frame_id = kBase;
        c.valid = !target_lost_;
        c.position.x = leaderX(c.header.stamp) - followerX(c.header.stamp);
        c.position.y = 0.0;
        crumb_pub_.publish(c);
        ++crumbs_sent_;
      }
      ++k;
      rate.sleep();
    }
  }

  void onState(const convoy_msgs::DesiredStateConstPtr& m)
  {
    std::lock_guard<std::mutex> l(mutex_);
    state_ = *m;
    ++states_;
  }
  void onPath(const nav_msgs::PathConstPtr& m)
  {
    std::lock_guard<std::mutex> l(mutex_);
    path_ = *m;
    ++paths_;
  }
  void onMarkers(const visualization_msgs::MarkerArrayConstPtr& m)
  {
    std::lock_guard<std::mutex> l(mutex_);
    for (const auto& mk : m->markers)
    {
      if (mk.action == visualization_msgs::Marker::ADD)
      {
        ns_points_[mk.ns] = mk.points.size();
        frames_.insert(mk.header.frame_id);
      }
    }
    ++marker_msgs_;
  }
  void onDiagnostics(const diagnostic_msgs::DiagnosticArrayConstPtr& m)
  {
    const std::string suffix = ": planner";
    std::lock_guard<std::mutex> l(mutex_);
    for (const auto& st : m->status)
      if (st.name.size() >= suffix.size() &&
          st.name.compare(st.name.size() - suffix.size(), suffix.size(), suffix) == 0)
        for (const auto& kv : st.values)
          if (kv.key == "dropped (tf)")
            tf_dropped_ = std::stoul(kv.value);
  }
  /// Sets one double of the planner's dynamic_reconfigure server; returns the value it holds after.
  double reconfigure(const std::string& name, double value)
  {
    return convoy_common::testing::reconfigure("planner", name, value);
  }
  void onPose(const geometry_msgs::PoseStampedConstPtr& m)
  {
    std::lock_guard<std::mutex> l(mutex_);
    pose_ = *m;
    ++poses_;
  }

  bool waitFor(const std::function<bool()>& cond, double timeout_s)
  {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout_s);
    while (ros::WallTime::now() < end && ros::ok())
    {
      {
        std::lock_guard<std::mutex> l(mutex_);
        if (cond())
        {
          return true;
        }
      }
      ros::WallDuration(0.02).sleep();
    }
    std::lock_guard<std::mutex> l(mutex_);
    return cond();
  }

  ros::NodeHandle nh_;
  ros::AsyncSpinner spinner_{ 2 };
  ros::Subscriber state_sub_, path_sub_, markers_sub_, pose_sub_, diag_sub_;
  unsigned long tf_dropped_ = 0;  // the planner diagnostic's "dropped (tf)"
  ros::Publisher crumb_pub_, odom_pub_;
  std::thread world_;
  std::atomic<bool> stop_{ false }, crumbs_on_{ true }, tf_on_{ true }, target_lost_{ false };
  std::atomic<int> crumbs_sent_{ 0 };
  ros::Time start_;

  std::mutex mutex_;
  convoy_msgs::DesiredState state_;
  nav_msgs::Path path_;
  geometry_msgs::PoseStamped pose_;
  std::map<std::string, std::size_t> ns_points_;
  std::set<std::string> frames_;
  int states_ = 0, paths_ = 0, marker_msgs_ = 0, poses_ = 0;
};

TEST_F(PlannerRosTest, ContractRatesAndSafeBehaviour)
{
  // --- tracking
  ASSERT_TRUE(waitFor([&] { return state_.status == convoy_msgs::DesiredState::STATUS_TRACKING; }, 20.0))
      << "no TRACKING desired state (last status " << int(state_.status) << ")";
  ASSERT_TRUE(waitFor([&] { return state_.crumbs_accepted >= 25; }, 20.0)) << "accepted " << state_.crumbs_accepted;

  // --- rates over 2 s of wall time
  int s0, p0, m0, q0;
  {
    std::lock_guard<std::mutex> l(mutex_);
    s0 = states_, p0 = paths_, m0 = marker_msgs_, q0 = poses_;
  }
  ros::WallDuration(2.0).sleep();
  {
    std::lock_guard<std::mutex> l(mutex_);
    const double rs = (states_ - s0) / 2.0, rp = (paths_ - p0) / 2.0, rm = (marker_msgs_ - m0) / 2.0,
                 rq = (poses_ - q0) / 2.0;
    EXPECT_GT(rs, 15.0) << "desired_state rate (~30 Hz expected; slack for a loaded machine)";
    EXPECT_LT(rs, 36.0);
    EXPECT_GT(rp, 15.0) << "planned_path rate";
    EXPECT_GT(rm, 15.0) << "breadcrumb_markers rate";
    EXPECT_GT(rq, 15.0) << "desired_pose rate";
  }

  // --- contents
  {
    std::lock_guard<std::mutex> l(mutex_);
    const ros::Time now = ros::Time::now();
    EXPECT_EQ(state_.header.frame_id, kOdom);
    EXPECT_NEAR(state_.y, 0.0, 0.01) << "on the leader's line";
    EXPECT_NEAR(state_.path_angle, 0.0, 0.02);
    EXPECT_NEAR(state_.x, leaderX(now) - 1.0, 0.15) << "about one follow distance behind the leader";
    EXPECT_NEAR(state_.speed, kLeaderSpeed, 0.08) << "filtered speed near the leader's";
    EXPECT_GT(state_.crumbs_in_buffer, 4u);
    EXPECT_GE(state_.tau, 0.0);
    EXPECT_LE(state_.tau, 1.1);

    EXPECT_EQ(path_.header.frame_id, kOdom);
    ASSERT_EQ(path_.poses.size(), 50u);
    for (std::size_t i = 1; i < path_.poses.size(); ++i)
    {
      EXPECT_NEAR(path_.poses[i].pose.position.y, 0.0, 0.01);
      EXPECT_GT(path_.poses[i].pose.position.x, path_.poses[i - 1].pose.position.x) << "path runs with the leader";
    }
    EXPECT_NEAR(path_.poses.back().pose.position.x, leaderX(now), 0.2) << "newest end near the leader";

    EXPECT_EQ(pose_.header.frame_id, kOdom);
    EXPECT_NEAR(pose_.pose.position.x, state_.x, 0.05);

    EXPECT_GT(ns_points_["accepted"], 4u);
    EXPECT_EQ(frames_, std::set<std::string>{ kOdom });
    EXPECT_TRUE(ns_points_.count("artificial")) << "artificial crumbs shown apart";
    EXPECT_GT(ns_points_["forgotten"], 0u) << "forgotten crumbs shown apart";
    EXPECT_TRUE(ns_points_.count("desired"));
  }

  // --- bad crumbs: NaN and an unknown frame are rejected, nothing else changes
  crumbs_on_ = false;
  ros::WallDuration(0.3).sleep();
  unsigned accepted0;
  {
    std::lock_guard<std::mutex> l(mutex_);
    accepted0 = state_.crumbs_accepted;
  }
  convoy_msgs::Breadcrumb bad;
  bad.header.stamp = ros::Time::now();
  bad.header.frame_id = kBase;
  bad.valid = true;
  bad.position.x = std::nan("");
  crumb_pub_.publish(bad);
  bad.header.frame_id = "nowhere";
  bad.position.x = 2.0;
  bad.header.stamp = ros::Time::now();
  crumb_pub_.publish(bad);
  ros::WallDuration(1.0).sleep();  // past tf_wait_s: the unknown-frame crumb is dropped
  {
    std::lock_guard<std::mutex> l(mutex_);
    EXPECT_EQ(state_.crumbs_accepted, accepted0) << "NaN / unknown-frame crumbs must not be accepted";
    EXPECT_EQ(state_.status, convoy_msgs::DesiredState::STATUS_TRACKING);
  }

  // --- no more crumbs: STALE after stale_timeout_s (3 s), speed decaying to 0
  ASSERT_TRUE(waitFor([&] { return state_.status == convoy_msgs::DesiredState::STATUS_STALE; }, 6.0))
      << "status " << int(state_.status);
  ASSERT_TRUE(waitFor([&] { return state_.speed < 0.02; }, 8.0)) << "speed " << state_.speed;

  // --- crumbs again: tracking again
  crumbs_on_ = true;
  ASSERT_TRUE(
      waitFor([&] { return state_.status == convoy_msgs::DesiredState::STATUS_TRACKING && state_.speed > 0.05; }, 10.0))
      << "no recovery after the crumbs came back: status " << int(state_.status) << ", speed " << state_.speed;

  // --- tf lost (issue 14): crumbs cannot be placed in odom: dropped after tf_wait_s and counted in the
  // diagnostics, STALE after stale_timeout_s, the desired speed decays to 0 (the follower stops on it)
  unsigned long dropped0 = 0, accepted_tf0 = 0;
  {
    std::lock_guard<std::mutex> l(mutex_);
    dropped0 = tf_dropped_;
    accepted_tf0 = state_.crumbs_accepted;
  }
  tf_on_ = false;
  ASSERT_TRUE(waitFor([&] { return state_.status == convoy_msgs::DesiredState::STATUS_STALE; }, 8.0))
      << "tf lost: status " << int(state_.status);
  ASSERT_TRUE(waitFor([&] { return state_.speed < 0.02; }, 8.0)) << "tf lost: speed " << state_.speed;
  EXPECT_TRUE(waitFor([&] { return tf_dropped_ > dropped0; }, 3.0)) << "tf drops not counted in the diagnostics";
  {
    std::lock_guard<std::mutex> l(mutex_);
    EXPECT_LE(state_.crumbs_accepted, accepted_tf0 + 2) << "crumbs accepted without tf (at most the ones in flight)";
  }
  tf_on_ = true;
  EXPECT_TRUE(waitFor([&] { return state_.status == convoy_msgs::DesiredState::STATUS_TRACKING; }, 10.0))
      << "no recovery after tf came back: status " << int(state_.status);

  // --- reconfigure that refuses (issue 14: follow_distance_m -1 was clamped to 0.05 m silently)
  EXPECT_EQ(reconfigure("follow_distance_m", -1.0), 1.0) << "-1 m refused, 1 m kept";
  EXPECT_EQ(reconfigure("follow_distance_m", std::nan("")), 1.0) << "NaN refused";
  EXPECT_EQ(reconfigure("follow_distance_m", 1.2), 1.2) << "a valid value after refused ones is taken";
  EXPECT_EQ(reconfigure("uniqueness_radius_m", -0.01), 0.05) << "a negative distance refused";
  EXPECT_EQ(reconfigure("follow_distance_m", 1.0), 1.0);

  // --- path memory: crumbs again (tracking), then valid:false ones (the interface's "target lost")
  crumbs_on_ = true;
  ASSERT_TRUE(waitFor([&] { return state_.status == convoy_msgs::DesiredState::STATUS_TRACKING; }, 10.0))
      << "status " << int(state_.status);
  ros::WallDuration(2.0).sleep();
  target_lost_ = true;
  ASSERT_TRUE(waitFor(
      [&] {
        return state_.status == convoy_msgs::DesiredState::STATUS_LOST_FOLLOWING_PATH ||
               state_.status == convoy_msgs::DesiredState::STATUS_LOST_STOPPED;
      },
      5.0))
      << "status " << int(state_.status);
  ASSERT_TRUE(waitFor([&] { return state_.status == convoy_msgs::DesiredState::STATUS_LOST_STOPPED; }, 10.0))
      << "the point must come to rest (status " << int(state_.status) << ", speed " << state_.speed << ")";
  double x_stopped;
  {
    std::lock_guard<std::mutex> l(mutex_);
    EXPECT_EQ(state_.speed, 0.0);
    x_stopped = state_.x;
  }
  ros::WallDuration(1.0).sleep();
  {
    std::lock_guard<std::mutex> l(mutex_);
    EXPECT_EQ(state_.status, convoy_msgs::DesiredState::STATUS_LOST_STOPPED) << "stays stopped while lost";
    EXPECT_NEAR(state_.x, x_stopped, 1e-6);
  }
  target_lost_ = false;
  ASSERT_TRUE(waitFor([&] { return state_.status == convoy_msgs::DesiredState::STATUS_TRACKING; }, 10.0))
      << "re-acquired: status " << int(state_.status);
}
}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "planner_ros_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
