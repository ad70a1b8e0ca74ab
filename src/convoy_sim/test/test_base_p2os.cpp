// rostest of the p2os topic contract of base_sim (node, wall time): `pose` instead of `odom`,
// motors disabled until cmd_motor_state = 1, then it moves; motor_state reports it.
#include <gtest/gtest.h>

#include <mutex>

#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <std_msgs/Int32.h>

namespace
{
std::mutex g_mutex;
nav_msgs::Odometry g_truth, g_pose;
int g_pose_count = 0, g_motor_state = -1;

template <class P>
bool waitFor(P pred, double timeout_s)
{
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (ros::ok() && ros::WallTime::now() < end)
  {
    {
      std::lock_guard<std::mutex> l(g_mutex);
      if (pred())
        return true;
    }
    ros::WallDuration(0.005).sleep();
  }
  std::lock_guard<std::mutex> l(g_mutex);
  return pred();
}

/// Publishes `tw` at 20 Hz for `seconds` (wall = ROS time here).
void drive(ros::Publisher& pub, double v, double seconds)
{
  geometry_msgs::Twist tw;
  tw.linear.x = v;
  for (double t = 0.0; t < seconds; t += 0.05)
  {
    pub.publish(tw);
    ros::WallDuration(0.05).sleep();
  }
}
}  // namespace

TEST(BaseP2os, PoseTopicAndMotorEnable)
{
  ros::NodeHandle nh("/p2os_robot");
  boost::function<void(const nav_msgs::Odometry::ConstPtr&)> on_truth = [](const nav_msgs::Odometry::ConstPtr& m) {
    std::lock_guard<std::mutex> l(g_mutex);
    g_truth = *m;
  };
  boost::function<void(const nav_msgs::Odometry::ConstPtr&)> on_pose = [](const nav_msgs::Odometry::ConstPtr& m) {
    std::lock_guard<std::mutex> l(g_mutex);
    g_pose = *m;
    ++g_pose_count;
  };
  boost::function<void(const std_msgs::Int32::ConstPtr&)> on_motor = [](const std_msgs::Int32::ConstPtr& m) {
    std::lock_guard<std::mutex> l(g_mutex);
    g_motor_state = m->data;
  };
  auto truth_sub = nh.subscribe<nav_msgs::Odometry>("base_pose_ground_truth", 10, on_truth);
  auto pose_sub = nh.subscribe<nav_msgs::Odometry>("pose", 10, on_pose);
  auto motor_sub = nh.subscribe<std_msgs::Int32>("motor_state", 10, on_motor);
  ros::Publisher cmd = nh.advertise<geometry_msgs::Twist>("cmd_vel", 10);
  ros::Publisher motor = nh.advertise<std_msgs::Int32>("cmd_motor_state", 1, true);
  ASSERT_TRUE(waitFor([] { return g_pose_count > 5; }, 20.0)) << "no odometry on `pose`";
  ASSERT_TRUE(waitFor([&] { return cmd.getNumSubscribers() > 0 && motor.getNumSubscribers() > 0; }, 10.0));
  ASSERT_TRUE(waitFor([] { return g_motor_state == 0; }, 5.0)) << "motor_state must start at 0 (disabled)";

  ros::master::V_TopicInfo topics;
  ros::master::getTopics(topics);
  for (const auto& t : topics)
    EXPECT_NE(t.name, "/p2os_robot/odom") << "the p2os contract publishes `pose`, not `odom`";
  {
    std::lock_guard<std::mutex> l(g_mutex);
    EXPECT_EQ(g_pose.header.frame_id, "p2os_robot/odom");
    EXPECT_EQ(g_pose.child_frame_id, "p2os_robot/base_link");
  }

  drive(cmd, 0.3, 0.5);
  {
    std::lock_guard<std::mutex> l(g_mutex);
    EXPECT_EQ(g_truth.pose.pose.position.x, 0.0) << "moved with the motors disabled";
    EXPECT_EQ(g_pose.pose.pose.position.x, 0.0);
  }

  std_msgs::Int32 on;
  on.data = 1;
  motor.publish(on);
  ASSERT_TRUE(waitFor([] { return g_motor_state == 1; }, 5.0)) << "motor_state did not report enabled";
  drive(cmd, 0.3, 1.0);
  std::lock_guard<std::mutex> l(g_mutex);
  EXPECT_GT(g_truth.pose.pose.position.x, 0.05) << "did not move once enabled";
  EXPECT_GT(g_pose.pose.pose.position.x, 0.05) << "odometry on `pose` did not follow";
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_base_p2os");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
