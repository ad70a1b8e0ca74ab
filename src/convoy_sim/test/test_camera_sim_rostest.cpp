// rostest of the camera_sim contract. With ~fake_world (default) it publishes its own /clock (sim
// time) and fake ground-truth Odometry for the follower and the leader; without, the simulated world
// (world + bases) runs and ~plate_depth_m says how far ahead of the camera the plate stands. It checks image + camera_info at 30 Hz with the right
// encoding, size, step, frame ids and equal stamps, the plate's true pose, and the static tf.
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

namespace
{
constexpr double kRateHz = 30.0;
constexpr double kLeaderSpeed = 0.1;   // m/s along world x
constexpr double kLeaderX0 = 1.5;      // m at sim time kT0
constexpr double kT0 = 1.0;            // s, first clock value
constexpr double kMountX = 0.1;        // m (test_camera_sim.yaml)

class CameraSimTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    ros::NodeHandle pnh("~");
    pnh.param("ns", ns_, std::string("follower0"));
    pnh.param("fake_world", fake_world_, true);
    pnh.param("plate_depth_m", plate_depth_m_, 1.4);
    nh_ = ros::NodeHandle(ns_);
    clock_pub_ = root_.advertise<rosgraph_msgs::Clock>("/clock", 10);
    follower_pub_ = nh_.advertise<nav_msgs::Odometry>("base_pose_ground_truth", 10);
    leader_pub_ = root_.advertise<nav_msgs::Odometry>("/leader/base_pose_ground_truth", 10);
    other_pub_ = root_.advertise<nav_msgs::Odometry>("/other/base_pose_ground_truth", 10);
    image_sub_ = nh_.subscribe("camera/image_raw", 100, &CameraSimTest::onImage, this);
    info_sub_ = nh_.subscribe("camera/camera_info", 100, &CameraSimTest::onInfo, this);
    truth_sub_ = nh_.subscribe("camera/target_truth", 100, &CameraSimTest::onTruth, this);
    spinner_.start();
    if (fake_world_)
      clock_thread_ = std::thread([this] { runClock(); });
  }
  void TearDown() override
  {
    stop_ = true;
    if (clock_thread_.joinable())
      clock_thread_.join();
    spinner_.stop();
  }

  // Wall-clock loop: advances sim time in 1 ms steps at real time, publishes both vehicles at 50 Hz.
  void runClock()
  {
    static long k = 0;  // sim time keeps going across the tests of this process
    while (!stop_ && ros::ok())
    {
      const double t = kT0 + 0.001 * k;
      rosgraph_msgs::Clock c;
      c.clock = ros::Time(t);
      clock_pub_.publish(c);
      if (k % 20 == 0)
      {
        nav_msgs::Odometry f, l;
        f.header.stamp = l.header.stamp = ros::Time(t);
        f.header.frame_id = l.header.frame_id = "world";
        f.child_frame_id = ns_ + "/base_link";
        l.child_frame_id = "leader/base_link";
        f.pose.pose.orientation.w = 1.0;
        l.pose.pose.orientation.w = 1.0;
        l.pose.pose.position.x = kLeaderX0 + kLeaderSpeed * (t - kT0);
        l.twist.twist.linear.x = kLeaderSpeed;
        follower_pub_.publish(f);
        leader_pub_.publish(l);
        // another vehicle in view, off to the left, beyond the leader (drawn, not tracked)
        nav_msgs::Odometry o = l;
        o.child_frame_id = "other/base_link";
        o.pose.pose.position.x = 4.0;
        o.pose.pose.position.y = 0.6;
        o.twist.twist.linear.x = 0.0;
        other_pub_.publish(o);
      }
      ++k;
      std::this_thread::sleep_for(std::chrono::microseconds(1000));
    }
  }

  void onImage(const sensor_msgs::Image::ConstPtr& m)
  {
    std::lock_guard<std::mutex> l(mutex_);
    images_.push_back(m);
  }
  void onInfo(const sensor_msgs::CameraInfo::ConstPtr& m)
  {
    std::lock_guard<std::mutex> l(mutex_);
    infos_[m->header.stamp.toNSec()] = m;
  }
  void onTruth(const geometry_msgs::PoseStamped::ConstPtr& m)
  {
    std::lock_guard<std::mutex> l(mutex_);
    truths_.push_back(m);
  }
  // Waits (wall time) until `n` images have arrived.
  bool waitImages(std::size_t n, double timeout_s)
  {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout_s);
    while (ros::WallTime::now() < end && ros::ok())
    {
      {
        std::lock_guard<std::mutex> l(mutex_);
        if (images_.size() >= n)
          return true;
      }
      ros::WallDuration(0.01).sleep();
    }
    return false;
  }

  std::string ns_;
  bool fake_world_ = true;
  double plate_depth_m_ = 1.4;
  ros::NodeHandle root_, nh_;
  ros::Publisher clock_pub_, follower_pub_, leader_pub_, other_pub_;
  ros::Subscriber image_sub_, info_sub_, truth_sub_;
  ros::AsyncSpinner spinner_{ 2 };
  std::thread clock_thread_;
  std::atomic<bool> stop_{ false };
  std::mutex mutex_;
  std::vector<sensor_msgs::Image::ConstPtr> images_;
  std::map<std::uint64_t, sensor_msgs::CameraInfo::ConstPtr> infos_;
  std::vector<geometry_msgs::PoseStamped::ConstPtr> truths_;
};

TEST_F(CameraSimTest, ImageAndInfoAt30HzWithTheContract)
{
  // 3 s of sim time = 90 frames; allow for start-up
  ASSERT_TRUE(waitImages(100, 30.0)) << "camera/image_raw did not deliver 100 images in 30 s";
  std::vector<sensor_msgs::Image::ConstPtr> images;
  std::map<std::uint64_t, sensor_msgs::CameraInfo::ConstPtr> infos;
  std::vector<geometry_msgs::PoseStamped::ConstPtr> truths;
  ros::WallDuration(0.2).sleep();  // let the matching infos arrive
  {
    std::lock_guard<std::mutex> l(mutex_);
    images = images_;
    infos = infos_;
    truths = truths_;
  }
  const std::string optical = ns_ + "/camera_optical_frame";
  // rate on sim time: stamps on the 1/30 s grid, few frames skipped
  const double span = (images.back()->header.stamp - images.front()->header.stamp).toSec();
  const double expected = span * kRateHz + 1.0;
  // tolerances leave room for a loaded machine (a late frame is stamped off the grid, a very late one skipped)
  EXPECT_GE(images.size(), 0.85 * expected) << "images over " << span << " s of sim time";
  EXPECT_LE(images.size(), expected + 0.5);
  EXPECT_NEAR(images.size() / (span + 1.0 / kRateHz), kRateHz, 0.15 * kRateHz);
  int on_grid = 0;
  for (std::size_t i = 1; i < images.size(); ++i)
  {
    const double dt = (images[i]->header.stamp - images[i - 1]->header.stamp).toSec();
    EXPECT_GT(dt, 0.0) << "stamps must increase";
    on_grid += std::fabs(dt - 1.0 / kRateHz) < 1e-3;
  }
  EXPECT_GE(on_grid, 0.8 * (images.size() - 1)) << "successive stamps 1/30 s apart";

  std::size_t matched = 0;
  for (const auto& im : images)
  {
    EXPECT_EQ(im->encoding, "rgba8");
    EXPECT_EQ(im->width, 640u);
    EXPECT_EQ(im->height, 480u);
    EXPECT_EQ(im->step, 2560u);
    EXPECT_EQ(im->is_bigendian, 0);
    EXPECT_EQ(im->data.size(), 2560u * 480u);
    EXPECT_EQ(im->header.frame_id, optical);
    const auto it = infos.find(im->header.stamp.toNSec());
    if (it == infos.end())
      continue;
    ++matched;
    const auto& ci = *it->second;
    EXPECT_EQ(ci.header.frame_id, optical);
    EXPECT_EQ(ci.width, 640u);
    EXPECT_EQ(ci.height, 480u);
    EXPECT_DOUBLE_EQ(ci.K[0], 835.235);
    EXPECT_DOUBLE_EQ(ci.K[4], 835.235);
    EXPECT_DOUBLE_EQ(ci.K[2], 320.0);
    EXPECT_DOUBLE_EQ(ci.K[5], 240.0);
    EXPECT_DOUBLE_EQ(ci.P[0], 835.235);
  }
  EXPECT_GE(matched, images.size() - 1) << "every image has a camera_info with the same stamp";

  // the plate: its true pose follows the moving leader, extrapolated to the exact image stamp
  ASSERT_GE(truths.size(), 50u);
  for (const auto& tr : truths)
  {
    EXPECT_EQ(tr->header.frame_id, optical);
    const double t = tr->header.stamp.toSec();
    if (fake_world_)
    {
      EXPECT_NEAR(tr->pose.position.z, kLeaderX0 + kLeaderSpeed * (t - kT0) - kMountX, 1e-6) << "at t = " << t;
      EXPECT_NEAR(tr->pose.position.x, 0.0, 1e-9);
      EXPECT_NEAR(tr->pose.position.y, 0.0, 1e-9);
    }
    else
    {
      EXPECT_NEAR(tr->pose.position.z, plate_depth_m_, 0.02) << "at t = " << t;
      EXPECT_NEAR(tr->pose.position.x, 0.0, 0.02);
      EXPECT_NEAR(tr->pose.position.y, 0.0, 1e-6) << "the plate is at the camera's height";
    }
  }
  // the image centre shows the target colour (noise std 2)
  const auto& im = *images.back();
  const std::uint8_t* c = &im.data[240 * im.step + 320 * 4];
  EXPECT_NEAR(c[0], 230, 12);
  EXPECT_NEAR(c[1], 40, 12);
  EXPECT_NEAR(c[2], 140, 12);
  EXPECT_EQ(c[3], 255);
}

TEST_F(CameraSimTest, StaticTfFromTheMount)
{
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  std::string err;
  ASSERT_TRUE(buffer.canTransform(ns_ + "/base_link", ns_ + "/camera_optical_frame", ros::Time(0), ros::Duration(20.0), &err))
      << err;
  const auto t = buffer.lookupTransform(ns_ + "/base_link", ns_ + "/camera_optical_frame", ros::Time(0));
  EXPECT_NEAR(t.transform.translation.x, 0.1, 1e-12);
  EXPECT_NEAR(t.transform.translation.z, 0.3, 1e-12);
  // optical z (forward) maps to base x: q = (-0.5, 0.5, -0.5, 0.5) up to sign
  const auto& q = t.transform.rotation;
  EXPECT_NEAR(std::fabs(q.x), 0.5, 1e-9);
  EXPECT_NEAR(q.x * q.w, -0.25, 1e-9);
  EXPECT_NEAR(q.y * q.w, 0.25, 1e-9);
  EXPECT_NEAR(q.z * q.w, -0.25, 1e-9);
  const auto link = buffer.lookupTransform(ns_ + "/base_link", ns_ + "/camera_link", ros::Time(0));
  EXPECT_NEAR(link.transform.rotation.w, 1.0, 1e-12);
  if (!fake_world_)
  {
    // with the world running, the optical frame hangs off the world's tree
    EXPECT_TRUE(buffer.canTransform("world", ns_ + "/camera_optical_frame", ros::Time(0), ros::Duration(20.0), &err)) << err;
  }
}
}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_camera_sim");
  return RUN_ALL_TESTS();
}
