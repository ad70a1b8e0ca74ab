// rostest of the vehicle_sim contract (odometry + camera). With ~fake_world (default) it publishes its
// own /clock and /world/state (the follower at rest, the leader driving away, another vehicle in view):
// a camera frame at every 1/30 s and an odometry-only state between frames; without, the simulated
// world runs and ~plate_depth_m says how far ahead of the camera the plate stands. It checks image +
// camera_info on every frame state (and none between) with the right encoding, size, step, frame ids
// and equal stamps, the plate's true pose at the state's instant, odometry on every state, and the static tf.
#include <convoy_sim/WorldState.h>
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
constexpr double kLeaderSpeed = 0.1;  // m/s along world x
constexpr double kLeaderX0 = 1.5;     // m at sim time kT0
constexpr double kT0 = 1.0;           // s, first clock value
constexpr double kMountX = 0.1;       // m (test_camera_sim.yaml)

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
    state_pub_ = root_.advertise<convoy_sim::WorldState>("/world/state", 100);
    odom_sub_ = nh_.subscribe("odom", 1000, &CameraSimTest::onOdom, this);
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

  static convoy_sim::VehicleState vehicle(const std::string& name, double x, double y, double v)
  {
    convoy_sim::VehicleState s;
    s.name = name;
    s.truth.x = x;
    s.truth.y = y;
    s.truth_v = v;
    s.odom.x = x;  // the follower starts at the world origin, so its odometry equals its truth
    s.odom.y = y;
    s.odom_v = v;
    return s;
  }

  // Wall-clock loop at real time: a camera frame state every 1/30 s of sim time, an odometry-only
  // state half-way between frames. The follower stands at the origin, the leader drives along x.
  void runClock()
  {
    static long k = 0;  // sim time keeps going across the tests of this process
    while (!stop_ && ros::ok())
    {
      for (int half = 0; half < 2; ++half)
      {
        const double t = kT0 + (k + 0.5 * half) / kRateHz;
        rosgraph_msgs::Clock c;
        c.clock = ros::Time(t);
        clock_pub_.publish(c);
        convoy_sim::WorldStatePtr st(new convoy_sim::WorldState);
        st->header.stamp = ros::Time(t);
        st->header.frame_id = "world";
        st->frame = half == 0;
        st->frame_index = static_cast<std::uint64_t>(k);
        st->vehicles.push_back(vehicle("leader", kLeaderX0 + kLeaderSpeed * (t - kT0), 0.0, kLeaderSpeed));
        st->vehicles.push_back(vehicle(ns_, 0.0, 0.0, 0.0));
        // another vehicle in view, off to the left, beyond the leader (drawn, not tracked)
        st->vehicles.push_back(vehicle("other", 4.0, 0.6, 0.0));
        state_pub_.publish(st);
        {
          std::lock_guard<std::mutex> l(mutex_);
          ++(half == 0 ? frames_sent_ : odom_only_sent_);
        }
        std::this_thread::sleep_for(std::chrono::microseconds(static_cast<long>(0.5e6 / kRateHz)));
      }
      ++k;
    }
  }

  void onOdom(const nav_msgs::Odometry::ConstPtr& m)
  {
    std::lock_guard<std::mutex> l(mutex_);
    odoms_.push_back(m);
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
  ros::Publisher clock_pub_, state_pub_;
  ros::Subscriber odom_sub_, image_sub_, info_sub_, truth_sub_;
  long frames_sent_ = 0, odom_only_sent_ = 0;
  std::vector<nav_msgs::Odometry::ConstPtr> odoms_;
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
  // one frame per frame state, none between: stamps exactly on the 1/30 s grid
  const double span = (images.back()->header.stamp - images.front()->header.stamp).toSec();
  if (fake_world_)
  {
    EXPECT_NEAR(images.size(), std::llround(span * kRateHz) + 1, 0.5)
        << "an image for every frame state in " << span << " s";
  }
  else
  {
    EXPECT_GE(images.size(), 0.9 * (span * kRateHz + 1.0)) << "images over " << span << " s of sim time";
  }
  for (std::size_t i = 1; i < images.size(); ++i)
  {
    const double dt = (images[i]->header.stamp - images[i - 1]->header.stamp).toSec();
    EXPECT_GT(dt, 0.0) << "stamps must increase";
    const double k = images[i]->header.stamp.toSec() * kRateHz;
    EXPECT_NEAR(k, std::round(k), 1e-5) << "image " << i << " stamped off the frame grid";
    if (fake_world_)
    {
      EXPECT_NEAR(dt, 1.0 / kRateHz, 1e-6) << "a frame state gave no image";
    }
  }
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

  // the plate: its true pose follows the moving leader, at the state's instant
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

TEST_F(CameraSimTest, OdometryOnEveryStateInTheVehiclesFrames)
{
  ASSERT_TRUE(waitImages(30, 30.0));
  ros::WallDuration(0.3).sleep();
  std::vector<nav_msgs::Odometry::ConstPtr> odoms;
  std::size_t images = 0;
  {
    std::lock_guard<std::mutex> l(mutex_);
    odoms = odoms_;
    images = images_.size();
  }
  if (fake_world_)
  {
    EXPECT_GE(odoms.size(), 2 * images - 2) << "odometry for frame states and for the states between them";
  }
  ASSERT_FALSE(odoms.empty());
  for (std::size_t i = 1; i < odoms.size(); ++i)
    EXPECT_GT(odoms[i]->header.stamp, odoms[i - 1]->header.stamp) << "odometry stamps must increase";
  const auto& o = *odoms.back();
  EXPECT_EQ(o.header.frame_id, ns_ + "/odom");
  EXPECT_EQ(o.child_frame_id, ns_ + "/base_link");
  if (fake_world_)
  {
    EXPECT_DOUBLE_EQ(o.pose.pose.position.x, 0.0);
    EXPECT_DOUBLE_EQ(o.pose.pose.orientation.w, 1.0);
  }
}

TEST_F(CameraSimTest, StaticTfFromTheMount)
{
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  std::string err;
  ASSERT_TRUE(
      buffer.canTransform(ns_ + "/base_link", ns_ + "/camera_optical_frame", ros::Time(0), ros::Duration(20.0), &err))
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
    EXPECT_TRUE(buffer.canTransform("world", ns_ + "/camera_optical_frame", ros::Time(0), ros::Duration(20.0), &err))
        << err;
  }
}
}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_camera_sim");
  return RUN_ALL_TESTS();
}
