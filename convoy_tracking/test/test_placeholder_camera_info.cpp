// rostest (placeholder_camera_info.test): image_publisher's placeholder CameraInfo (fx = fy = 1) is
// refused by the interface with an ERROR diagnostic naming it; no valid breadcrumb or leader position,
// the planner IDLE, cmd_vel zero. Then, as the positive control, a camera_info_url for the same
// image_publisher: the chain accepts it, breadcrumbs at 1.5 m, the follower is commanded to move.
#include <chrono>
#include <cmath>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <convoy_msgs/Breadcrumb.h>
#include <convoy_msgs/DesiredState.h>
#include <convoy_msgs/SnakeState.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <dynamic_reconfigure/Reconfigure.h>
#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>

namespace
{
const double kPlateDepthM = 1.5;     // plate_1p5m.png
const double kDepthTolM = 0.05;      // the rendered plate through the snake, at 1.5 m
const double kZeroCommand = 1e-9;    // m/s, rad/s: "the follower does not move"
const double kMovingCommand = 1e-3;  // m/s: the positive control commands more than this

struct Seen
{
  std::mutex mutex;  // everything below (written by the spinner threads)
  int crumbs = 0, valid_crumbs = 0, positions = 0, valid_positions = 0, states = 0, tracking_states = 0;
  int commands = 0, moving_commands = 0, desired = 0, non_idle_desired = 0;
  double max_abs_command = 0.0, last_valid_depth = NAN;
  int diag_level = -1;
  std::string diag_message;
  void reset()
  {
    crumbs = valid_crumbs = positions = valid_positions = states = tracking_states = 0;
    commands = moving_commands = desired = non_idle_desired = 0;
    max_abs_command = 0.0;
    last_valid_depth = NAN;
    diag_level = -1;
    diag_message.clear();
  }
};

class PlaceholderCameraInfo : public ::testing::Test
{
protected:
  void SetUp() override
  {
    subs_.push_back(nh_.subscribe<convoy_msgs::Breadcrumb>("/follower0/breadcrumb", 20,
                                                           [this](const convoy_msgs::BreadcrumbConstPtr& b) {
                                                             std::lock_guard<std::mutex> lock(seen_.mutex);
                                                             ++seen_.crumbs;
                                                             if (b->valid)
                                                             {
                                                               ++seen_.valid_crumbs;
                                                               seen_.last_valid_depth = b->depth_m;
                                                             }
                                                           }));
    subs_.push_back(nh_.subscribe<convoy_msgs::Breadcrumb>("/follower0/leader_position", 50,
                                                           [this](const convoy_msgs::BreadcrumbConstPtr& b) {
                                                             std::lock_guard<std::mutex> lock(seen_.mutex);
                                                             ++seen_.positions;
                                                             seen_.valid_positions += b->valid ? 1 : 0;
                                                           }));
    subs_.push_back(nh_.subscribe<convoy_msgs::SnakeState>(
        "/follower0/snake_state", 50, [this](const convoy_msgs::SnakeStateConstPtr& s) {
          std::lock_guard<std::mutex> lock(seen_.mutex);
          ++seen_.states;
          seen_.tracking_states += s->status == convoy_msgs::SnakeState::STATUS_TRACKING ? 1 : 0;
        }));
    subs_.push_back(
        nh_.subscribe<geometry_msgs::Twist>("/follower0/cmd_vel", 50, [this](const geometry_msgs::TwistConstPtr& t) {
          std::lock_guard<std::mutex> lock(seen_.mutex);
          ++seen_.commands;
          const double m = std::max({ std::fabs(t->linear.x), std::fabs(t->linear.y), std::fabs(t->angular.z) });
          seen_.max_abs_command = std::max(seen_.max_abs_command, m);
          seen_.moving_commands += std::fabs(t->linear.x) > kMovingCommand ? 1 : 0;
        }));
    subs_.push_back(nh_.subscribe<convoy_msgs::DesiredState>(
        "/follower0/desired_state", 50, [this](const convoy_msgs::DesiredStateConstPtr& d) {
          std::lock_guard<std::mutex> lock(seen_.mutex);
          ++seen_.desired;
          seen_.non_idle_desired += d->status != convoy_msgs::DesiredState::STATUS_IDLE ? 1 : 0;
        }));
    subs_.push_back(nh_.subscribe<diagnostic_msgs::DiagnosticArray>(
        "/diagnostics", 50, [this](const diagnostic_msgs::DiagnosticArrayConstPtr& a) {
          for (const auto& st : a->status)
            if (st.hardware_id == "interface")
            {
              std::lock_guard<std::mutex> lock(seen_.mutex);
              seen_.diag_level = st.level;
              seen_.diag_message = st.message;
            }
        }));
    odom_pub_ = nh_.advertise<nav_msgs::Odometry>("/follower0/odom", 10);
    geometry_msgs::TransformStamped t;  // the planner's odom <- base_link (the robot does not move)
    t.header.stamp = ros::Time::now();
    t.header.frame_id = "follower0/odom";
    t.child_frame_id = "follower0/base_link";
    t.transform.rotation.w = 1.0;
    tf_broadcaster_.sendTransform(t);
    spinner_.start();
    // the robot stands still at the odom origin (its base publishes odometry at 20 Hz)
    odom_thread_ = std::thread([this] {
      while (running_)
      {
        nav_msgs::OdometryPtr o(new nav_msgs::Odometry);
        o->header.stamp = ros::Time::now();
        o->header.frame_id = "follower0/odom";
        o->child_frame_id = "follower0/base_link";
        o->pose.pose.orientation.w = 1.0;
        odom_pub_.publish(o);
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
    });
  }

  void TearDown() override
  {
    running_ = false;
    odom_thread_.join();
    spinner_.stop();
    subs_.clear();
  }

  /// Waits (deadline) until pred() holds under the lock.
  template <typename Pred>
  bool waitFor(Pred pred, double timeout_s)
  {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < end)
    {
      {
        std::lock_guard<std::mutex> lock(seen_.mutex);
        if (pred())
          return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }

  Seen seen_;  // declared first: destroyed after the subscriptions that write into it
  ros::NodeHandle nh_;
  ros::Publisher odom_pub_;
  tf2_ros::StaticTransformBroadcaster tf_broadcaster_;
  std::vector<ros::Subscriber> subs_;
  ros::AsyncSpinner spinner_{ 2 };
  bool running_ = true;
  std::thread odom_thread_;
};
}  // namespace

TEST_F(PlaceholderCameraInfo, RefusedWithAnErrorAndZeroCommandThenAcceptedWithACameraInfoUrl)
{
  // --- 1. the placeholder: refused ---
  const bool enough = waitFor(
      [&] {
        return seen_.crumbs >= 6 && seen_.positions >= 20 && seen_.tracking_states >= 20 && seen_.commands >= 20 &&
               seen_.desired >= 10 && seen_.diag_level >= 0;
      },
      45.0);
  {
    std::lock_guard<std::mutex> lock(seen_.mutex);
    ASSERT_TRUE(enough) << "crumbs " << seen_.crumbs << ", positions " << seen_.positions << ", tracking states "
                        << seen_.tracking_states << ", commands " << seen_.commands << ", desired " << seen_.desired
                        << ", diagnostic level " << seen_.diag_level;
    EXPECT_EQ(seen_.tracking_states, seen_.states) << "the plate is in view and tracked: the refusal is the intrinsics";
    EXPECT_EQ(seen_.valid_crumbs, 0) << "no valid breadcrumb from a placeholder CameraInfo";
    EXPECT_EQ(seen_.valid_positions, 0) << "no valid leader position either";
    EXPECT_EQ(seen_.non_idle_desired, 0) << "the planner stays IDLE";
    EXPECT_LE(seen_.max_abs_command, kZeroCommand) << "the follower must not move";
    EXPECT_EQ(seen_.diag_level, diagnostic_msgs::DiagnosticStatus::ERROR) << seen_.diag_message;
    EXPECT_NE(seen_.diag_message.find("placeholder"), std::string::npos) << seen_.diag_message;
    EXPECT_NE(seen_.diag_message.find("camera/camera_info"), std::string::npos) << seen_.diag_message;
    std::printf(
        "placeholder: %d breadcrumbs (%d valid), %d leader positions (%d valid), %d/%d snake states tracking, "
        "%d desired states (%d not IDLE), %d cmd_vel (max |command| %g)\ndiagnostic level %d: \"%s\"\n",
        seen_.crumbs, seen_.valid_crumbs, seen_.positions, seen_.valid_positions, seen_.tracking_states, seen_.states,
        seen_.desired, seen_.non_idle_desired, seen_.commands, seen_.max_abs_command, seen_.diag_level,
        seen_.diag_message.c_str());
  }

  // --- 2. positive control: the same image_publisher with a camera_info_url ---
  std::string url;
  ASSERT_TRUE(ros::param::get("~camera_info_url", url));
  dynamic_reconfigure::Reconfigure srv;
  dynamic_reconfigure::StrParameter p;
  p.name = "camera_info_url";
  p.value = url;
  srv.request.config.strs.push_back(p);
  ASSERT_TRUE(ros::service::waitForService("/follower0/camera/set_parameters", ros::Duration(10.0)));
  ASSERT_TRUE(ros::service::call("/follower0/camera/set_parameters", srv));
  {
    std::lock_guard<std::mutex> lock(seen_.mutex);
    seen_.reset();
  }
  const bool moved = waitFor(
      [&] {
        return seen_.valid_crumbs >= 2 && seen_.moving_commands >= 3 && seen_.non_idle_desired >= 3 &&
               seen_.diag_level == diagnostic_msgs::DiagnosticStatus::OK;
      },
      45.0);
  std::lock_guard<std::mutex> lock(seen_.mutex);
  EXPECT_TRUE(moved) << "valid crumbs " << seen_.valid_crumbs << ", moving commands " << seen_.moving_commands
                     << ", non-idle desired states " << seen_.non_idle_desired << ", diagnostic level "
                     << seen_.diag_level << " \"" << seen_.diag_message << "\"";
  EXPECT_NEAR(seen_.last_valid_depth, kPlateDepthM, kDepthTolM);
  std::printf(
      "camera_info_url: %d breadcrumbs (%d valid, last depth %.3f m), %d cmd_vel (%d moving, max |command| %g), "
      "diagnostic level %d: \"%s\"\n",
      seen_.crumbs, seen_.valid_crumbs, seen_.last_valid_depth, seen_.commands, seen_.moving_commands,
      seen_.max_abs_command, seen_.diag_level, seen_.diag_message.c_str());
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_placeholder_camera_info");
  return RUN_ALL_TESTS();
}
