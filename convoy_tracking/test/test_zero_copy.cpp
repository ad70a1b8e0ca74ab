// rostest: the snake tracker nodelet reads the very buffer the publisher nodelet published (zero copy)
// in every encoding it supports, the copying negative control is told apart in each, and the interface
// turns the states into breadcrumbs.
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <map>
#include <mutex>
#include <thread>

#include <convoy_msgs/Breadcrumb.h>
#include <convoy_msgs/Calibrate.h>
#include <convoy_msgs/SnakeState.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <std_msgs/UInt64MultiArray.h>

namespace
{
const double kCentroidTolPx = 0.5;
/// yuv422 shares a pixel pair's chroma: a vertical edge may move by up to a pixel on one side.
const double kYuvExtraTolPx = 0.5;
const double kHalfSideAt1mPx = 0.5 * 835.235 * 0.06;  // h of the upright plate at 1.0 m
const int kFramesCompared = 5;

/// The published / read addresses and the last state of one enc_<name> namespace.
struct EncodingRecord
{
  std::map<std::uint64_t, std::uint64_t> published, viewed, copied;
  convoy_msgs::SnakeState state;
  int states = 0;
};

struct Recorder
{
  std::mutex mutex;  // protects the maps and messages below (written by the spinner thread)
  std::map<std::uint64_t, std::uint64_t> published, viewed, copied;  // stamp ns -> address
  convoy_msgs::SnakeState last_state;
  convoy_msgs::Breadcrumb last_crumb;
  int states = 0, crumbs = 0, valid_crumbs = 0;
  std::map<std::string, EncodingRecord> encodings;
};

void store(Recorder& r, std::map<std::uint64_t, std::uint64_t>& m, const std_msgs::UInt64MultiArrayConstPtr& a)
{
  std::lock_guard<std::mutex> lock(r.mutex);
  if (a->data.size() == 2)
    m[a->data[0]] = a->data[1];
}

/// Waits (with a deadline) until pred() holds; pred is called under the recorder's mutex.
template <typename Pred>
bool waitFor(Recorder& r, Pred pred, double timeout_s)
{
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end)
  {
    {
      std::lock_guard<std::mutex> lock(r.mutex);
      if (pred())
        return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

int matches(const std::map<std::uint64_t, std::uint64_t>& pub, const std::map<std::uint64_t, std::uint64_t>& seen,
            int* compared)
{
  int same = 0;
  *compared = 0;
  for (const auto& kv : seen)
  {
    auto it = pub.find(kv.first);
    if (it == pub.end())
      continue;
    ++*compared;
    same += it->second == kv.second ? 1 : 0;
  }
  return same;
}
}  // namespace

class ZeroCopy : public ::testing::Test
{
protected:
  void SetUp() override
  {
    spinner_.start();
    subs_.push_back(nh_.subscribe<std_msgs::UInt64MultiArray>(
        "/follower0/test_image_publisher/published_address", 100,
        [this](const std_msgs::UInt64MultiArrayConstPtr& a) { store(rec_, rec_.published, a); }));
    subs_.push_back(nh_.subscribe<std_msgs::UInt64MultiArray>(
        "/follower0/snake_tracker/view_address", 100,
        [this](const std_msgs::UInt64MultiArrayConstPtr& a) { store(rec_, rec_.viewed, a); }));
    subs_.push_back(nh_.subscribe<std_msgs::UInt64MultiArray>(
        "/follower0/snake_tracker_copy/view_address", 100,
        [this](const std_msgs::UInt64MultiArrayConstPtr& a) { store(rec_, rec_.copied, a); }));
    subs_.push_back(nh_.subscribe<convoy_msgs::SnakeState>("/follower0/snake_state", 10,
                                                           [this](const convoy_msgs::SnakeStateConstPtr& s) {
                                                             std::lock_guard<std::mutex> lock(rec_.mutex);
                                                             rec_.last_state = *s;
                                                             ++rec_.states;
                                                           }));
    subs_.push_back(nh_.subscribe<convoy_msgs::Breadcrumb>("/follower0/breadcrumb", 10,
                                                           [this](const convoy_msgs::BreadcrumbConstPtr& b) {
                                                             std::lock_guard<std::mutex> lock(rec_.mutex);
                                                             rec_.last_crumb = *b;
                                                             ++rec_.crumbs;
                                                             rec_.valid_crumbs += b->valid ? 1 : 0;
                                                           }));
    ros::param::get("~encodings", encodings_);
    for (const std::string& name : encodings_)
    {
      const std::string ns = "/enc_" + name;
      EncodingRecord* e = &rec_.encodings[name];  // std::map: stable addresses
      subs_.push_back(nh_.subscribe<std_msgs::UInt64MultiArray>(
          ns + "/pub/published_address", 100,
          [this, e](const std_msgs::UInt64MultiArrayConstPtr& a) { store(rec_, e->published, a); }));
      subs_.push_back(nh_.subscribe<std_msgs::UInt64MultiArray>(
          ns + "/snake_tracker/view_address", 100,
          [this, e](const std_msgs::UInt64MultiArrayConstPtr& a) { store(rec_, e->viewed, a); }));
      subs_.push_back(nh_.subscribe<std_msgs::UInt64MultiArray>(
          ns + "/snake_tracker_copy/view_address", 100,
          [this, e](const std_msgs::UInt64MultiArrayConstPtr& a) { store(rec_, e->copied, a); }));
      subs_.push_back(nh_.subscribe<convoy_msgs::SnakeState>(ns + "/snake_state", 10,
                                                             [this, e](const convoy_msgs::SnakeStateConstPtr& s) {
                                                               std::lock_guard<std::mutex> lock(rec_.mutex);
                                                               e->state = *s;
                                                               ++e->states;
                                                             }));
    }
  }
  // the spinner's threads write into rec_: stop them and drop the subscriptions before rec_ goes
  // (members are destroyed in reverse order, so rec_ is declared first and dies last)
  void TearDown() override
  {
    spinner_.stop();
    subs_.clear();
  }
  Recorder rec_;
  std::vector<std::string> encodings_;
  ros::NodeHandle nh_;
  ros::AsyncSpinner spinner_{ 2 };
  std::vector<ros::Subscriber> subs_;
};

TEST_F(ZeroCopy, TrackerWrapsThePublishedBufferAndTheCopyIsDetected)
{
  int compared = 0;
  ASSERT_TRUE(waitFor(
      rec_, [&] { return matches(rec_.published, rec_.viewed, &compared) >= 0 && compared >= 10; }, 30.0))
      << "no view addresses to compare with the published ones";
  std::lock_guard<std::mutex> lock(rec_.mutex);
  const int same = matches(rec_.published, rec_.viewed, &compared);
  EXPECT_EQ(same, compared) << "the tracker read a different buffer than the one published (a copy)";
  int compared_copy = 0;
  const int same_copy = matches(rec_.published, rec_.copied, &compared_copy);
  EXPECT_GT(compared_copy, 0);
  EXPECT_EQ(same_copy, 0) << "the negative control (force_copy) must read its own buffer";
}

TEST_F(ZeroCopy, EveryEncodingIsReadInPlaceAndTheCopiesAreDetected)
{
  ASSERT_EQ(encodings_.size(), 8u) << "~encodings lists the enc_* namespaces of zero_copy.test";
  auto ready = [&] {
    for (const std::string& n : encodings_)
    {
      const EncodingRecord& e = rec_.encodings[n];
      int compared = 0, compared_copy = 0;
      matches(e.published, e.viewed, &compared);
      matches(e.published, e.copied, &compared_copy);
      if (compared < kFramesCompared || compared_copy < kFramesCompared || e.states < kFramesCompared)
        return false;
    }
    return true;
  };
  const bool all = waitFor(rec_, ready, 45.0);
  std::lock_guard<std::mutex> lock(rec_.mutex);
  for (const std::string& n : encodings_)
  {
    const EncodingRecord& e = rec_.encodings[n];
    int compared = 0, compared_copy = 0;
    const int same = matches(e.published, e.viewed, &compared);
    const int same_copy = matches(e.published, e.copied, &compared_copy);
    EXPECT_GE(compared, kFramesCompared) << n << ": too few view addresses to compare" << (all ? "" : " (timed out)");
    EXPECT_EQ(same, compared) << n << ": the tracker read a different buffer than the one published (a copy)";
    EXPECT_GE(compared_copy, kFramesCompared) << n << ": too few addresses from the negative control";
    EXPECT_EQ(same_copy, 0) << n << ": the negative control (force_copy) must read its own buffer";
    EXPECT_EQ(e.state.status, convoy_msgs::SnakeState::STATUS_TRACKING) << n << ": reason " << int(e.state.reason);
    const double tol = kCentroidTolPx + (n.compare(0, 6, "yuv422") == 0 ? kYuvExtraTolPx : 0.0);
    EXPECT_NEAR(e.state.xc_px, 320.0, tol) << n;
    EXPECT_NEAR(e.state.yc_px, 240.0, kCentroidTolPx) << n;
    EXPECT_NEAR(e.state.h_px, kHalfSideAt1mPx, kCentroidTolPx) << n;
  }
}

TEST_F(ZeroCopy, SnakeStatesAndBreadcrumbsOfAPlateAtOneMetre)
{
  ASSERT_TRUE(waitFor(
      rec_, [&] { return rec_.valid_crumbs >= 2 && rec_.states >= 5; }, 30.0))
      << "no valid breadcrumbs";
  std::lock_guard<std::mutex> lock(rec_.mutex);
  EXPECT_EQ(rec_.last_state.status, convoy_msgs::SnakeState::STATUS_TRACKING);
  EXPECT_NEAR(rec_.last_state.xc_px, 320.0, 0.5);
  EXPECT_NEAR(rec_.last_state.h_px, 0.5 * 835.235 * 0.06, 0.5);
  EXPECT_TRUE(rec_.last_crumb.valid);
  EXPECT_EQ(rec_.last_crumb.header.frame_id, "follower0/base_link");
  EXPECT_NEAR(rec_.last_crumb.depth_m, 1.0, 0.02);
  EXPECT_NEAR(rec_.last_crumb.position.x, 1.1, 0.02) << "depth + camera_x";
  EXPECT_NEAR(rec_.last_crumb.position.y, 0.0, 0.01);
  EXPECT_NEAR(rec_.last_crumb.position_camera.z, 1.0, 0.02);
}

TEST_F(ZeroCopy, CalibrateServiceWritesTheYaml)
{
  ros::ServiceClient c = nh_.serviceClient<convoy_msgs::Calibrate>("/follower0/calibrate");
  ASSERT_TRUE(c.waitForExistence(ros::Duration(20.0)));
  std::string out;
  ros::param::param<std::string>("~calibration_output", out, "/tmp/convoy_tracking_test_calibration.yaml");
  convoy_msgs::Calibrate srv;
  srv.request.depth_m = 1.0;
  srv.request.lateral_m = 0.0;
  srv.request.num_frames = 5;
  srv.request.output_file = out;
  ASSERT_TRUE(c.call(srv));
  EXPECT_TRUE(srv.response.success) << srv.response.message;
  EXPECT_EQ(srv.response.frames_used, 5u);
  EXPECT_NEAR(srv.response.depth_gain, 50.067, 0.02 * 50.067);
  EXPECT_NEAR(srv.response.focal_length_px, 835.235, 1e-6) << "CameraInfo fx kept for a centred target";
  FILE* f = std::fopen(out.c_str(), "r");
  ASSERT_NE(f, nullptr);
  std::fclose(f);
  srv.request.depth_m = -1.0;
  ASSERT_TRUE(c.call(srv));
  EXPECT_FALSE(srv.response.success);
}

TEST_F(ZeroCopy, CalibrateWritesUnderRosHomeNeverIntoThePackage)
{
  ros::ServiceClient c = nh_.serviceClient<convoy_msgs::Calibrate>("/follower0/calibrate");
  ASSERT_TRUE(c.waitForExistence(ros::Duration(20.0)));
  std::string package_file;
  ASSERT_TRUE(ros::param::get("~package_calibration", package_file));
  convoy_msgs::Calibrate srv;
  srv.request.depth_m = 1.0;
  srv.request.lateral_m = 0.0;
  srv.request.num_frames = 3;
  srv.request.output_file = "";  // the default: ~user_calibration_file = ROS_HOME/convoy/<namespace>/calibration.yaml
  ASSERT_TRUE(c.call(srv));
  EXPECT_TRUE(srv.response.success) << srv.response.message;
  // the manager runs with ROS_HOME=/tmp/convoy_zero_copy_<anon> (zero_copy.test)
  const std::string marker = "written to ", home_prefix = "/tmp/convoy_zero_copy_",
                    suffix = "/convoy/follower0/calibration.yaml";
  const size_t at = srv.response.message.find(marker);
  ASSERT_NE(at, std::string::npos) << srv.response.message;
  const std::string written = srv.response.message.substr(at + marker.size());
  EXPECT_EQ(written.compare(0, home_prefix.size(), home_prefix), 0) << written << ": not under the manager's ROS_HOME";
  ASSERT_GT(written.size(), suffix.size());
  EXPECT_EQ(written.compare(written.size() - suffix.size(), suffix.size(), suffix), 0) << written;
  FILE* f = std::fopen(written.c_str(), "r");
  EXPECT_NE(f, nullptr) << written;
  if (f)
    std::fclose(f);
  // the launch file's own calibration (in the package) is never a target
  srv.request.output_file = package_file;
  ASSERT_TRUE(c.call(srv));
  EXPECT_FALSE(srv.response.success);
  EXPECT_NE(srv.response.message.find("refusing to write the calibration into the package"), std::string::npos)
      << srv.response.message;
  // remove this run's ROS_HOME (the calibration and rospack's cache of the package lookup)
  const std::string home = written.substr(0, written.size() - suffix.size());
  if (home.compare(0, home_prefix.size(), home_prefix) == 0 && home.find("..") == std::string::npos)
  {
    EXPECT_EQ(std::system(("rm -rf '" + home + "'").c_str()), 0);
  }
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_zero_copy");
  return RUN_ALL_TESTS();
}
