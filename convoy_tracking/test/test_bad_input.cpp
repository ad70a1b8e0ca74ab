// rostest (bad_input.test): NaN CameraInfo, an unknown encoding, bgr8 through the node executables,
// a padded rgba8 step; plus the lazy overlay image.
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <thread>

#include <convoy_msgs/Breadcrumb.h>
#include <convoy_msgs/SnakeState.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>

namespace
{
struct Follower
{
  convoy_msgs::SnakeState state;
  convoy_msgs::Breadcrumb crumb;
  int states = 0, crumbs = 0, valid_crumbs = 0, overlays = 0;
};

class BadInput : public ::testing::Test
{
protected:
  void SetUp() override
  {
    spinner_.start();
    for (const std::string ns : { "follower1", "follower2", "follower3", "follower4" })
    {
      subs_.push_back(nh_.subscribe<convoy_msgs::SnakeState>("/" + ns + "/snake_state", 10,
                                                             [this, ns](const convoy_msgs::SnakeStateConstPtr& s) {
                                                               std::lock_guard<std::mutex> lock(mutex_);
                                                               f_[ns].state = *s;
                                                               ++f_[ns].states;
                                                             }));
      subs_.push_back(nh_.subscribe<convoy_msgs::Breadcrumb>("/" + ns + "/breadcrumb", 10,
                                                             [this, ns](const convoy_msgs::BreadcrumbConstPtr& b) {
                                                               std::lock_guard<std::mutex> lock(mutex_);
                                                               f_[ns].crumb = *b;
                                                               ++f_[ns].crumbs;
                                                               f_[ns].valid_crumbs += b->valid ? 1 : 0;
                                                             }));
    }
    subs_.push_back(nh_.subscribe<sensor_msgs::Image>("/follower3/camera/image_overlay", 2,
                                                      [this](const sensor_msgs::ImageConstPtr&) {
                                                        std::lock_guard<std::mutex> lock(mutex_);
                                                        ++f_["follower3"].overlays;
                                                      }));
  }

  /// Waits with a deadline until every follower has `crumbs` breadcrumbs (and follower3 an overlay).
  bool waitForCrumbs(int crumbs, double timeout_s)
  {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < end)
    {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        bool all = f_["follower3"].overlays > 0;
        for (const std::string ns : { "follower1", "follower2", "follower3", "follower4" })
          all = all && f_[ns].crumbs >= crumbs && f_[ns].states >= 3;
        if (all)
          return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }

  ros::NodeHandle nh_;
  ros::AsyncSpinner spinner_{ 2 };
  std::vector<ros::Subscriber> subs_;
  std::mutex mutex_;  // protects f_ (written by the spinner threads)
  std::map<std::string, Follower> f_;
};
}  // namespace

TEST_F(BadInput, EveryFollowerGivesADefinedResult)
{
  ASSERT_TRUE(waitForCrumbs(3, 40.0)) << "not every follower published states, breadcrumbs (and an overlay)";
  std::lock_guard<std::mutex> lock(mutex_);
  // NaN CameraInfo: rejected, the calibrated focal length (835.235) is used -> still 1.0 m
  EXPECT_EQ(f_["follower1"].state.status, convoy_msgs::SnakeState::STATUS_TRACKING);
  EXPECT_TRUE(f_["follower1"].crumb.valid);
  EXPECT_NEAR(f_["follower1"].crumb.depth_m, 1.0, 0.02);
  EXPECT_NEAR(f_["follower1"].crumb.position.y, 0.0, 0.01);
  // unknown encoding: lost with the bad-image reason, invalid (NaN) breadcrumbs, the nodelet alive
  EXPECT_EQ(f_["follower2"].state.status, convoy_msgs::SnakeState::STATUS_LOST);
  EXPECT_EQ(f_["follower2"].state.reason, convoy_msgs::SnakeState::REASON_BAD_IMAGE);
  EXPECT_EQ(f_["follower2"].valid_crumbs, 0);
  EXPECT_FALSE(f_["follower2"].crumb.valid);
  EXPECT_TRUE(std::isnan(f_["follower2"].crumb.position.x));
  // bgr8 through the node executables (one conversion), and the overlay while subscribed
  EXPECT_EQ(f_["follower3"].state.status, convoy_msgs::SnakeState::STATUS_TRACKING);
  EXPECT_TRUE(f_["follower3"].crumb.valid);
  EXPECT_NEAR(f_["follower3"].crumb.depth_m, 1.0, 0.02);
  EXPECT_GT(f_["follower3"].overlays, 0);
  // padded rows: copied row by row, tracked
  EXPECT_EQ(f_["follower4"].state.status, convoy_msgs::SnakeState::STATUS_TRACKING);
  EXPECT_NEAR(f_["follower4"].crumb.depth_m, 1.0, 0.02);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_bad_input");
  return RUN_ALL_TESTS();
}
