// rostest (bad_input.test): NaN CameraInfo, an unknown encoding, bgr8 through the node executables,
// a padded rgba8 step, no CameraInfo, ~camera_info_url over a placeholder topic, a missing
// camera_info_url; plus the lazy overlay image; a tracker reconfigure that refuses, and nodelets with
// bad start-up parameters whose load fails (issue 14).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <convoy_msgs/Breadcrumb.h>
#include <convoy_msgs/SnakeState.h>
#include <dynamic_reconfigure/Reconfigure.h>
#include <nodelet/NodeletList.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>

#include <reconfigure_client.h>  // convoy_common/test: the set_parameters client of the rostests

namespace
{
const std::vector<std::string> kFollowers{ "follower1", "follower2", "follower3", "follower4",
                                           "follower6", "follower7", "follower8" };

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
    for (const std::string& ns : kFollowers)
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
        // (follower6 has no CameraInfo: its crumbs turn valid after camera_info_wait_s; follower7 valid at once)
        bool all = f_["follower3"].overlays > 0 && f_["follower6"].valid_crumbs >= 2 &&
                   f_["follower7"].valid_crumbs >= 2;
        for (const std::string& ns : kFollowers)
          all = all && f_[ns].crumbs >= crumbs && f_[ns].states >= 3;
        if (all)
          return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }

  // the spinner's threads write into f_: stop them and drop the subscriptions first
  void TearDown() override
  {
    spinner_.stop();
    subs_.clear();
  }
  std::mutex mutex_;  // protects f_ (written by the spinner threads); declared first, destroyed last
  std::map<std::string, Follower> f_;
  std::vector<convoy_msgs::Breadcrumb> phase_crumbs_;
  ros::NodeHandle nh_;
  ros::AsyncSpinner spinner_{ 2 };
  std::vector<ros::Subscriber> subs_;
};
}  // namespace

TEST_F(BadInput, EveryFollowerGivesADefinedResult)
{
  const bool ready = waitForCrumbs(3, 60.0);  // generous: a loaded machine starts 20 nodelets slowly
  std::lock_guard<std::mutex> lock(mutex_);
  std::string counts;
  for (const std::string& ns : kFollowers)
    counts += " " + ns + ": " + std::to_string(f_[ns].states) + " states, " + std::to_string(f_[ns].crumbs) +
              " crumbs (" + std::to_string(f_[ns].valid_crumbs) + " valid);";
  ASSERT_TRUE(ready) << "not every follower published states, breadcrumbs (and an overlay):" << counts
                     << " follower3 overlays " << f_["follower3"].overlays;
  // NaN CameraInfo: refused (not replaced by a guess): no valid breadcrumb while the plate is tracked
  EXPECT_EQ(f_["follower1"].state.status, convoy_msgs::SnakeState::STATUS_TRACKING);
  EXPECT_EQ(f_["follower1"].valid_crumbs, 0);
  EXPECT_FALSE(f_["follower1"].crumb.valid);
  // no CameraInfo at all: the calibrated focal length (835.235) and the image centre -> 1.0 m
  EXPECT_TRUE(f_["follower6"].crumb.valid);
  EXPECT_NEAR(f_["follower6"].crumb.depth_m, 1.0, 0.02);
  EXPECT_NEAR(f_["follower6"].crumb.position.y, 0.0, 0.01);
  EXPECT_NEAR(f_["follower6"].crumb.position.x, 1.1, 0.02) << "no tf: depth + the camera_x parameter";
  // ~camera_info_url wins over a placeholder on the topic
  EXPECT_EQ(f_["follower7"].state.status, convoy_msgs::SnakeState::STATUS_TRACKING);
  EXPECT_TRUE(f_["follower7"].crumb.valid);
  EXPECT_NEAR(f_["follower7"].crumb.depth_m, 1.0, 0.02);
  EXPECT_NEAR(f_["follower7"].crumb.position.y, 0.0, 0.01);
  // a camera_info_url that cannot be read: refused
  EXPECT_EQ(f_["follower8"].state.status, convoy_msgs::SnakeState::STATUS_TRACKING);
  EXPECT_EQ(f_["follower8"].valid_crumbs, 0);
  // unknown encoding: lost with the bad-image reason, invalid (NaN) breadcrumbs, the nodelet alive
  EXPECT_EQ(f_["follower2"].state.status, convoy_msgs::SnakeState::STATUS_LOST);
  EXPECT_EQ(f_["follower2"].state.reason, convoy_msgs::SnakeState::REASON_BAD_IMAGE);
  EXPECT_EQ(f_["follower2"].valid_crumbs, 0);
  EXPECT_FALSE(f_["follower2"].crumb.valid);
  EXPECT_TRUE(std::isnan(f_["follower2"].crumb.position.x));
  // bgr8 through the node executables (read in place), and the overlay while subscribed
  EXPECT_EQ(f_["follower3"].state.status, convoy_msgs::SnakeState::STATUS_TRACKING);
  EXPECT_TRUE(f_["follower3"].crumb.valid);
  EXPECT_NEAR(f_["follower3"].crumb.depth_m, 1.0, 0.02);
  EXPECT_GT(f_["follower3"].overlays, 0);
  // padded rows: read in place through the step, tracked
  EXPECT_EQ(f_["follower4"].state.status, convoy_msgs::SnakeState::STATUS_TRACKING);
  EXPECT_NEAR(f_["follower4"].crumb.depth_m, 1.0, 0.02);
}

TEST_F(BadInput, InterfaceSurvivesNaNAndTimeGoingBackwards)
{
  ros::Publisher pub = nh_.advertise<convoy_msgs::SnakeState>("/follower5/snake_state", 10);
  ros::Subscriber sub = nh_.subscribe<convoy_msgs::Breadcrumb>("/follower5/breadcrumb", 20,
                                                               [this](const convoy_msgs::BreadcrumbConstPtr& b) {
                                                                 std::lock_guard<std::mutex> lock(mutex_);
                                                                 phase_crumbs_.push_back(*b);
                                                               });
  auto state = [](double h_px, ros::Time stamp) {
    convoy_msgs::SnakeStatePtr s(new convoy_msgs::SnakeState);
    s->header.stamp = stamp;
    s->header.frame_id = "follower5/camera_optical_frame";
    s->status = convoy_msgs::SnakeState::STATUS_TRACKING;
    s->xc_px = 319.5;
    s->yc_px = 239.5;
    s->h_px = h_px;
    s->l_px = 1.5 * 25.05705;
    s->image_width = 640;
    s->image_height = 480;
    return s;
  };
  // Publishes states at 20 Hz until `done` holds for the breadcrumbs of this phase (those stamped with
  // one of its states: a late crumb of an earlier phase is not counted here), or 30 s of wall time
  // pass (a loaded machine delays the manager's callbacks; no fixed window decides the result).
  using Crumbs = std::vector<convoy_msgs::Breadcrumb>;
  auto phase = [&](double h_px, double stamp_offset_s, const std::function<bool(const Crumbs&)>& done, Crumbs* out) {
    std::set<ros::Time> stamps;
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (std::chrono::steady_clock::now() < end)
    {
      const ros::Time stamp = ros::Time::now() - ros::Duration(stamp_offset_s);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        stamps.insert(stamp);
        out->clear();
        for (const convoy_msgs::Breadcrumb& b : phase_crumbs_)
          if (stamps.count(b.header.stamp))
            out->push_back(b);
        if (done(*out))
          return true;
      }
      pub.publish(state(h_px, stamp));
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
  };
  auto allInvalid = [](const Crumbs& c) {
    return std::none_of(c.begin(), c.end(), [](const convoy_msgs::Breadcrumb& b) { return b.valid; });
  };
  const double h_at_1m = 0.5 * 50.067;  // h = L f / 2 at 1.0 m
  Crumbs good, nan, back, again;
  ASSERT_TRUE(phase(
      h_at_1m, 0.0, [](const Crumbs& c) { return c.size() >= 5 && c.back().valid; }, &good))
      << "no valid breadcrumb from good states (" << good.size() << " crumbs)";
  EXPECT_NEAR(good.back().depth_m, 1.0, 1e-3);
  ASSERT_TRUE(phase(
      std::nan(""), 0.0, [](const Crumbs& c) { return c.size() >= 3; }, &nan))
      << "the interface keeps publishing";
  EXPECT_TRUE(allInvalid(nan)) << "a NaN snake state gives an invalid breadcrumb";
  // stamps 10 s in the past: time went backwards
  ASSERT_TRUE(phase(
      h_at_1m, 10.0, [](const Crumbs& c) { return c.size() >= 3; }, &back));
  EXPECT_TRUE(allInvalid(back)) << "a state older than max_state_age_s is not used";
  ASSERT_TRUE(phase(
      h_at_1m, 0.0, [](const Crumbs& c) { return c.size() >= 3 && c.back().valid && c[c.size() - 2].valid; }, &again))
      << "recovers";
  const auto first_valid = std::find_if(again.begin(), again.end(),
                                        [](const convoy_msgs::Breadcrumb& b) { return b.valid; });
  ASSERT_NE(first_valid, again.end());
  EXPECT_TRUE(first_valid->flags & convoy_msgs::Breadcrumb::FLAG_REACQUIRED)
      << "the first crumb after a loss is flagged";
  EXPECT_FALSE(again.back().flags & convoy_msgs::Breadcrumb::FLAG_REACQUIRED) << "later ones are not";
}

using convoy_common::testing::doubleOf;
using convoy_common::testing::intOf;
using convoy_common::testing::setParameter;

TEST_F(BadInput, TrackerReconfigureRefusesAndKeepsTheLastValidConfiguration)
{
  // issue 14: the tracker's server kept a rejected NaN (the interface's likewise)
  const std::string server = "/follower4/snake_tracker";
  EXPECT_EQ(doubleOf(setParameter(server, "gain_hue", std::nan(""), false), "gain_hue"), 3.0) << "NaN refused";
  EXPECT_EQ(doubleOf(setParameter(server, "gain_hue", -1.0, false), "gain_hue"), 3.0) << "-1 refused, not clamped";
  EXPECT_EQ(intOf(setParameter(server, "max_iterations", 0, true), "max_iterations"), 40) << "0 iterations refused";
  EXPECT_EQ(doubleOf(setParameter(server, "gain_hue", 4.0, false), "gain_hue"), 4.0) << "a valid change is taken";
  EXPECT_EQ(doubleOf(setParameter(server, "gain_hue", 3.0, false), "gain_hue"), 3.0);
  const std::string interface = "/follower4/interface";
  EXPECT_EQ(doubleOf(setParameter(interface, "breadcrumb_rate_hz", -1.0, false), "breadcrumb_rate_hz"), 5.0)
      << "-1 Hz refused, not clamped";
  EXPECT_EQ(doubleOf(setParameter(interface, "switch_angle_deg", 100.0, false), "switch_angle_deg"), 45.0)
      << "100 deg refused";
  ASSERT_TRUE(waitForCrumbs(3, 30.0));
  std::lock_guard<std::mutex> lock(mutex_);
  EXPECT_EQ(f_["follower4"].state.status, convoy_msgs::SnakeState::STATUS_TRACKING) << "still tracking";
}

TEST_F(BadInput, NodeletsWithBadStartUpParametersFailToLoad)
{
  // the good nodelets of the same manager are loaded (their breadcrumbs arrive); the bad ones are not listed
  ASSERT_TRUE(waitForCrumbs(3, 30.0));
  nodelet::NodeletList list;
  ASSERT_TRUE(ros::service::waitForService("/manager/list", ros::Duration(20.0)));
  ASSERT_TRUE(ros::service::call("/manager/list", list));
  const auto listed = [&](const std::string& n) {
    return std::find(list.response.nodelets.begin(), list.response.nodelets.end(), n) != list.response.nodelets.end();
  };
  EXPECT_TRUE(listed("/follower1/snake_tracker")) << "the manager lists its nodelets";
  EXPECT_FALSE(listed("/follower9/snake_tracker")) << "gain_hue -1: the tracker must not stay loaded";
  EXPECT_FALSE(listed("/follower9/interface")) << "breadcrumb_rate_hz -1: the interface must not stay loaded";
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_bad_input");
  return RUN_ALL_TESTS();
}
