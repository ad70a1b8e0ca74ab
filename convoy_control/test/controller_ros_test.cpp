// rostest of convoy_control's topic contract (run against the nodelet and the node):
// DesiredState + Odometry in -> cmd_vel and ControllerState at rate; stale desired state, lost
// target, non-finite input and an idle planner -> zero cmd_vel within the timeout; implausible
// input (an absurd desired state, odometry stamped 30 s ago) -> refused, counted in the diagnostics,
// the follower brakes at its deceleration limit, and resumes; a refused reconfigure keeps the last
// valid configuration (issue 14).
#include <convoy_msgs/ControllerState.h>
#include <convoy_msgs/DesiredState.h>
#include <convoy_msgs/SnakeState.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <dynamic_reconfigure/Reconfigure.h>
#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <deque>
#include <functional>
#include <limits>
#include <mutex>
#include <thread>

#include <reconfigure_client.h>  // convoy_common/test: the set_parameters client of the rostests

namespace
{
constexpr double kRateHz = 30.0;         // the controller's ~rate_hz in the .test files
constexpr double kTimeoutS = 0.5;        // its ~timeout_s
constexpr double kCameraTimeoutS = 0.3;  // its ~camera_timeout_s (config/default.yaml)
constexpr double kRateTolerance = 0.25;  // measured cmd_vel rate within 25 % of rate_hz
constexpr double kStopMarginS = 0.25;    // zero command no later than timeout + this
constexpr double kMaxAccelMps2 = 0.3;    // the controller's ~max_accel_mps2 (config/default.yaml): its braking
constexpr double kMaxSpeedMps = 0.75;    // its ~max_speed_mps
constexpr double kBrakeSlackMps = 1e-9;  // a braking command may not grow by more than rounding
constexpr double kBrakeFromMps = 0.3;    // the faults hit a follower moving at least this fast, m/s

class Harness
{
public:
  Harness()
  {
    desired_pub_ = nh_.advertise<convoy_msgs::DesiredState>("desired_state", 5);
    odom_pub_ = nh_.advertise<nav_msgs::Odometry>("odom", 5);
    snake_pub_ = nh_.advertise<convoy_msgs::SnakeState>("snake_state", 5, true);
    cmd_sub_ = nh_.subscribe("cmd_vel", 100, &Harness::cmdCallback, this);
    diag_sub_ = nh_.subscribe("/diagnostics", 100, &Harness::diagCallback, this);
    state_sub_ = nh_.subscribe("controller_state", 100, &Harness::stateCallback, this);
    feeder_ = std::thread([this] { feed(); });
  }
  ~Harness()
  {
    stop_ = true;
    feeder_.join();
  }

  /// Waits (wall clock) until pred holds, at most timeout_s. Returns whether it held.
  bool waitFor(const std::function<bool()>& pred, double timeout_s)
  {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
    while (ros::WallTime::now() < deadline && ros::ok())
    {
      if (pred())
        return true;
      ros::WallDuration(0.005).sleep();
    }
    return pred();
  }

  void connect()
  {
    ASSERT_TRUE(waitFor(
        [this] {
          return desired_pub_.getNumSubscribers() > 0 && odom_pub_.getNumSubscribers() > 0 &&
                 cmd_sub_.getNumPublishers() > 0 && state_sub_.getNumPublishers() > 0;
        },
        20.0))
        << "controller did not connect to desired_state / odom / cmd_vel / controller_state";
  }

  // what the feeder publishes at 30 Hz
  std::atomic<bool> send_desired{ false }, send_odom{ false }, desired_nan{ false };
  std::atomic<bool> desired_absurd{ false };  // issue 14's: x = 1e6 m, speed 50 m/s, path angle 3 rad
  std::atomic<double> odom_age_s{ 0.0 };      // odometry stamped this long before now, s
  std::atomic<uint8_t> planner_status{ convoy_msgs::DesiredState::STATUS_TRACKING };
  std::atomic<double> last_desired_wall{ 0.0 };

  /// From now on the feeder publishes a snake_state of this status every cycle, as a tracker does
  /// (the controller's camera watchdog stops it when they stop: send_snake = false).
  void sendSnake(uint8_t status)
  {
    snake_status = status;
    send_snake = true;
  }
  std::atomic<bool> send_snake{ false };
  std::atomic<uint8_t> snake_status{ convoy_msgs::SnakeState::STATUS_TRACKING };

  geometry_msgs::Twist lastCmd()
  {
    std::lock_guard<std::mutex> l(mutex_);
    return last_cmd_;
  }
  convoy_msgs::ControllerState lastState()
  {
    std::lock_guard<std::mutex> l(mutex_);
    return last_state_;
  }
  /// whether one of the latest commands had this speed (a state and its cycle's cmd_vel arrive on two
  /// topics, in either order)
  bool cmdSeen(double v)
  {
    std::lock_guard<std::mutex> l(mutex_);
    return std::find(recent_v_.begin(), recent_v_.end(), v) != recent_v_.end();
  }
  int cmdCount()
  {
    std::lock_guard<std::mutex> l(mutex_);
    return cmd_count_;
  }
  int stateCount()
  {
    std::lock_guard<std::mutex> l(mutex_);
    return state_count_;
  }
  /// wall time of the first zero command after 'after', or 0
  double firstZeroAfter(double after)
  {
    std::lock_guard<std::mutex> l(mutex_);
    return first_zero_after_ > after ? first_zero_after_ : 0.0;
  }
  void armZeroWatch()
  {
    std::lock_guard<std::mutex> l(mutex_);
    first_zero_after_ = 0.0;
  }
  /// From now on, note whether any cmd_vel grows in |linear.x| or |angular.z| (a braking follower never does).
  void armBrakeWatch()
  {
    std::lock_guard<std::mutex> l(mutex_);
    brake_watch_ = true;
    grew_ = false;
    brake_v_ = std::abs(last_cmd_.linear.x);
    brake_w_ = std::abs(last_cmd_.angular.z);
    brake_v0_ = brake_v_;
  }
  /// |linear.x| of the last command before armBrakeWatch, m/s
  double brakeStartV()
  {
    std::lock_guard<std::mutex> l(mutex_);
    return brake_v0_;
  }
  bool commandGrewWhileBraking()
  {
    std::lock_guard<std::mutex> l(mutex_);
    brake_watch_ = false;
    return grew_;
  }
  /// The controller's diagnostic status (name "...: controller"), the latest one; empty name if none.
  diagnostic_msgs::DiagnosticStatus lastDiagnostic()
  {
    std::lock_guard<std::mutex> l(mutex_);
    return last_diag_;
  }
  static std::string value(const diagnostic_msgs::DiagnosticStatus& s, const std::string& key)
  {
    for (const auto& kv : s.values)
      if (kv.key == key)
        return kv.value;
    return "";
  }

private:
  void feed()
  {
    ros::WallRate rate(kRateHz);
    while (!stop_ && ros::ok())
    {
      const ros::Time now = ros::Time::now();
      if (send_odom)
      {
        nav_msgs::Odometry o;
        o.header.stamp = now - ros::Duration(odom_age_s);
        o.header.frame_id = "follower0/odom";
        o.child_frame_id = "follower0/base_link";
        o.pose.pose.orientation.w = 1.0;
        odom_pub_.publish(o);
      }
      if (send_snake)
      {
        convoy_msgs::SnakeState st;
        st.header.stamp = now;
        st.status = snake_status;
        snake_pub_.publish(st);
      }
      if (send_desired)
      {
        convoy_msgs::DesiredState d;
        d.header.stamp = now;
        d.header.frame_id = "follower0/odom";
        d.status = planner_status;
        d.x = desired_nan ? std::numeric_limits<double>::quiet_NaN() : 1.0;
        d.y = 0.0;
        d.path_angle = 0.0;
        d.speed = 0.1;
        if (desired_absurd)
        {
          d.x = 1e6;
          d.speed = 50.0;
          d.path_angle = 3.0;
        }
        desired_pub_.publish(d);
        last_desired_wall = ros::WallTime::now().toSec();
      }
      rate.sleep();
    }
  }
  void cmdCallback(const geometry_msgs::Twist::ConstPtr& msg)
  {
    std::lock_guard<std::mutex> l(mutex_);
    last_cmd_ = *msg;
    ++cmd_count_;
    recent_v_.push_back(msg->linear.x);
    if (recent_v_.size() > 32)
      recent_v_.pop_front();
    if (msg->linear.x == 0.0 && msg->angular.z == 0.0 && first_zero_after_ == 0.0)
      first_zero_after_ = ros::WallTime::now().toSec();
    if (brake_watch_)
    {
      const double v = std::abs(msg->linear.x), w = std::abs(msg->angular.z);
      grew_ = grew_ || v > brake_v_ + kBrakeSlackMps || w > brake_w_ + kBrakeSlackMps;
      brake_v_ = v;
      brake_w_ = w;
    }
  }
  void diagCallback(const diagnostic_msgs::DiagnosticArray::ConstPtr& msg)
  {
    const std::string suffix = ": controller";
    for (const auto& st : msg->status)
      if (st.name.size() >= suffix.size() &&
          st.name.compare(st.name.size() - suffix.size(), suffix.size(), suffix) == 0)
      {
        std::lock_guard<std::mutex> l(mutex_);
        last_diag_ = st;
      }
  }
  void stateCallback(const convoy_msgs::ControllerState::ConstPtr& msg)
  {
    std::lock_guard<std::mutex> l(mutex_);
    last_state_ = *msg;
    ++state_count_;
  }

  ros::NodeHandle nh_;
  ros::Publisher desired_pub_, odom_pub_, snake_pub_;
  ros::Subscriber cmd_sub_, state_sub_, diag_sub_;
  diagnostic_msgs::DiagnosticStatus last_diag_;
  bool brake_watch_ = false, grew_ = false;
  double brake_v_ = 0.0, brake_w_ = 0.0, brake_v0_ = 0.0;
  std::mutex mutex_;
  geometry_msgs::Twist last_cmd_;
  std::deque<double> recent_v_;
  convoy_msgs::ControllerState last_state_;
  int cmd_count_ = 0, state_count_ = 0;
  double first_zero_after_ = 0.0;
  std::atomic<bool> stop_{ false };
  std::thread feeder_;
};

Harness* h = nullptr;

bool moving()
{
  return h->lastCmd().linear.x > 0.01 && h->lastState().status == convoy_msgs::ControllerState::STATUS_RUNNING;
}
}  // namespace

TEST(ControllerRos, BrakesBeforeAnyInput)
{
  h->connect();
  ASSERT_TRUE(h->waitFor([] { return h->stateCount() > 3; }, 5.0)) << "no controller_state without inputs";
  EXPECT_EQ(h->lastCmd().linear.x, 0.0);
  EXPECT_EQ(h->lastState().status, convoy_msgs::ControllerState::STATUS_STOPPED_STALE);
}

TEST(ControllerRos, DesiredStateAndOdomGiveCmdVelAndStateAtRate)
{
  h->send_odom = true;
  h->send_desired = true;
  ASSERT_TRUE(h->waitFor(moving, 5.0)) << "desired point 1 m ahead: expected forward motion";
  const int c0 = h->cmdCount(), s0 = h->stateCount();
  const double window = 2.0;
  ros::WallDuration(window).sleep();
  const double cmd_rate = (h->cmdCount() - c0) / window, state_rate = (h->stateCount() - s0) / window;
  EXPECT_NEAR(cmd_rate, kRateHz, kRateTolerance * kRateHz) << "cmd_vel rate";
  EXPECT_NEAR(state_rate, kRateHz, kRateTolerance * kRateHz) << "controller_state rate";
  const convoy_msgs::ControllerState s = h->lastState();
  EXPECT_EQ(s.law, "path_frame_smc") << "the default of config/default.yaml";
  EXPECT_EQ(s.header.frame_id, "follower0/odom");
  EXPECT_EQ(s.status, convoy_msgs::ControllerState::STATUS_RUNNING);
  EXPECT_NEAR(s.error[0], -1.0, 0.1) << "x~ = x - x_d with the follower at the origin, desired at x = 1";
  EXPECT_NEAR(s.error[1], 0.0, 1e-6);
  EXPECT_NEAR(s.desired_rate[0], 0.1, 1e-6) << "Eq 5.13: v_d cos(theta_p)";
  EXPECT_GT(s.v, 0.0);
  EXPECT_TRUE(h->waitFor([&s] { return h->cmdSeen(s.v); }, 2.0))
      << "the state's v " << s.v << " is the speed of a command sent";
  EXPECT_GT(s.wheel_rates[0], 0.0);
  EXPECT_GT(s.u_eq[0], 0.0);
  EXPECT_NE(s.sliding_surface[0], 0.0);
}

TEST(ControllerRos, StaleDesiredStateGivesZeroWithinTimeout)
{
  ASSERT_TRUE(h->waitFor(moving, 5.0));
  h->armZeroWatch();
  h->send_desired = false;
  ros::WallDuration(0.05).sleep();
  const double last = h->last_desired_wall;
  ASSERT_TRUE(h->waitFor([] { return h->lastState().status == convoy_msgs::ControllerState::STATUS_STOPPED_STALE; },
                         kTimeoutS + 1.0));
  const double zero_at = h->firstZeroAfter(last);
  ASSERT_GT(zero_at, 0.0) << "no zero cmd_vel after the desired state stopped";
  EXPECT_LT(zero_at - last, kTimeoutS + kStopMarginS) << "zero command later than the timeout";
  EXPECT_GT(zero_at - last, 0.5 * kTimeoutS) << "stopped long before the timeout";
  EXPECT_EQ(h->lastCmd().linear.x, 0.0);
  EXPECT_EQ(h->lastCmd().angular.z, 0.0);
  h->send_desired = true;
  EXPECT_TRUE(h->waitFor(moving, 5.0)) << "resumes with fresh desired states";
}

TEST(ControllerRos, LostTargetGivesZero)
{
  ASSERT_TRUE(h->waitFor(moving, 5.0));
  const double t0 = ros::WallTime::now().toSec();
  h->armZeroWatch();
  h->sendSnake(convoy_msgs::SnakeState::STATUS_LOST);
  ASSERT_TRUE(h->waitFor([] { return h->lastState().status == convoy_msgs::ControllerState::STATUS_STOPPED_LOST; },
                         kTimeoutS + kStopMarginS));
  const double zero_at = h->firstZeroAfter(t0);
  ASSERT_GT(zero_at, 0.0);
  EXPECT_LT(zero_at - t0, kTimeoutS + kStopMarginS);
  EXPECT_EQ(h->lastCmd().linear.x, 0.0);
  h->sendSnake(convoy_msgs::SnakeState::STATUS_TRACKING);
  EXPECT_TRUE(h->waitFor(moving, 5.0)) << "resumes when the tracker has the target again";
}

TEST(ControllerRos, SilentCameraGivesZeroWithinItsTimeout)
{
  // the camera (or the tracker) stops: no snake_state for camera_timeout_s -> zero, STOPPED_CAMERA
  h->sendSnake(convoy_msgs::SnakeState::STATUS_TRACKING);
  ASSERT_TRUE(h->waitFor(moving, 5.0));
  h->armZeroWatch();
  h->send_snake = false;
  const double t0 = ros::WallTime::now().toSec();
  ASSERT_TRUE(h->waitFor([] { return h->lastState().status == convoy_msgs::ControllerState::STATUS_STOPPED_CAMERA; },
                         kCameraTimeoutS + 1.0));
  const double zero_at = h->firstZeroAfter(t0);
  ASSERT_GT(zero_at, 0.0) << "no zero cmd_vel after the camera went silent";
  EXPECT_LT(zero_at - t0, kCameraTimeoutS + kStopMarginS) << "zero command later than camera_timeout_s";
  std::printf("[fault] camera silent: zero cmd_vel %.3f s after the last snake_state\n", zero_at - t0);
  EXPECT_GT(zero_at - t0, 0.5 * kCameraTimeoutS) << "stopped long before the timeout";
  EXPECT_EQ(h->lastCmd().linear.x, 0.0);
  h->sendSnake(convoy_msgs::SnakeState::STATUS_TRACKING);
  EXPECT_TRUE(h->waitFor(moving, 5.0)) << "resumes when the camera is back";
}

TEST(ControllerRos, NonFiniteDesiredStateGivesZero)
{
  ASSERT_TRUE(h->waitFor(moving, 5.0));
  h->desired_nan = true;
  EXPECT_TRUE(h->waitFor(
      [] {
        return h->lastState().status == convoy_msgs::ControllerState::STATUS_STOPPED_INVALID &&
               h->lastCmd().linear.x == 0.0;
      },
      kTimeoutS + kStopMarginS));
  h->desired_nan = false;
  EXPECT_TRUE(h->waitFor(moving, 5.0));
}

TEST(ControllerRos, IdlePlannerGivesZero)
{
  ASSERT_TRUE(h->waitFor(moving, 5.0));
  h->planner_status = convoy_msgs::DesiredState::STATUS_IDLE;
  EXPECT_TRUE(h->waitFor(
      [] {
        return h->lastState().status == convoy_msgs::ControllerState::STATUS_STOPPED_IDLE &&
               h->lastCmd().linear.x == 0.0;
      },
      kTimeoutS + kStopMarginS));
  h->planner_status = convoy_msgs::DesiredState::STATUS_INITIALIZING;
  EXPECT_TRUE(h->waitFor(moving, 5.0)) << "INITIALIZING still drives onto the desired point";
}

TEST(ControllerRos, StaleOdometryGivesZero)
{
  ASSERT_TRUE(h->waitFor(moving, 5.0));
  h->send_odom = false;
  EXPECT_TRUE(h->waitFor(
      [] {
        return h->lastState().status == convoy_msgs::ControllerState::STATUS_STOPPED_STALE &&
               h->lastCmd().linear.x == 0.0;
      },
      kTimeoutS + kStopMarginS + 0.1));
}

/// Waits for the braking of a refused input: status STOPPED_INVALID, then zero within the time the
/// deceleration limit needs from the top speed, never a growing command on the way, and not faster
/// than that limit allows from the speed at the refusal.
void expectBrakesToZero(const char* fault, double t0)
{
  ASSERT_TRUE(h->waitFor([] { return h->lastState().status == convoy_msgs::ControllerState::STATUS_STOPPED_INVALID; },
                         kStopMarginS + 0.5))
      << "the refused input was not refused";
  const double refused_at = ros::WallTime::now().toSec();
  h->armBrakeWatch();  // from the refusal on (before it the follower still accelerates: it is running)
  const double brake_s = kMaxSpeedMps / kMaxAccelMps2;
  ASSERT_TRUE(h->waitFor([] { return h->lastCmd().linear.x == 0.0 && h->lastCmd().angular.z == 0.0; }, brake_s + 1.0))
      << "not stopped within " << brake_s << " s of braking at " << kMaxAccelMps2 << " m/s^2";
  const double zero_at = h->firstZeroAfter(t0);
  ASSERT_GT(zero_at, 0.0);
  EXPECT_LT(zero_at - t0, brake_s + 1.0);
  EXPECT_FALSE(h->commandGrewWhileBraking()) << "a command grew while braking on a refused input";
  EXPECT_GT(zero_at - t0, 0.5 * h->brakeStartV() / kMaxAccelMps2)
      << "stopped from " << h->brakeStartV() << " m/s faster than braking at " << kMaxAccelMps2 << " m/s^2 allows";
  // the fault table of docs/robustness.md quotes these lines (wall clock: reported, not asserted tighter)
  std::printf("[fault] %s: STOPPED_INVALID within %.3f s, zero cmd_vel %.3f s after the fault, braking from %.3f m/s\n",
              fault, refused_at - t0, zero_at - t0, h->brakeStartV());
  EXPECT_EQ(h->lastState().status, convoy_msgs::ControllerState::STATUS_STOPPED_INVALID);
}

bool diagnosticSays(const std::string& counter, const std::string& refusal)
{
  const diagnostic_msgs::DiagnosticStatus d = h->lastDiagnostic();
  const std::string n = Harness::value(d, counter), last = Harness::value(d, "last refusal");
  return d.level == diagnostic_msgs::DiagnosticStatus::WARN && !n.empty() && n != "0" &&
         last.find(refusal) != std::string::npos;
}

TEST(ControllerRos, AbsurdDesiredStateIsRefusedCountedAndTheFollowerBrakes)
{
  // issue 14: x = 1e6 m, speed 50 m/s, path angle 3 rad was used as it came
  h->send_odom = true;  // the test before stops it
  h->send_desired = true;
  ASSERT_TRUE(h->waitFor([] { return moving() && h->lastCmd().linear.x > kBrakeFromMps; }, 10.0))
      << "not up to " << kBrakeFromMps << " m/s";
  const double t0 = ros::WallTime::now().toSec();
  h->armZeroWatch();
  h->desired_absurd = true;
  expectBrakesToZero("absurd desired state", t0);
  EXPECT_TRUE(h->waitFor(
      [] { return diagnosticSays("desired states refused (implausible)", "desired_state: speed = 50"); }, 3.0))
      << "diagnostic: level " << int(h->lastDiagnostic().level) << ", last refusal '"
      << Harness::value(h->lastDiagnostic(), "last refusal") << "'";
  h->desired_absurd = false;
  EXPECT_TRUE(h->waitFor(moving, 5.0)) << "resumes on plausible desired states";
}

TEST(ControllerRos, OldOdometryIsRefusedCountedAndTheFollowerBrakes)
{
  // issue 14: odometry stamped 30 s in the past was used silently
  h->send_odom = true;
  h->send_desired = true;
  ASSERT_TRUE(h->waitFor([] { return moving() && h->lastCmd().linear.x > kBrakeFromMps; }, 10.0))
      << "not up to " << kBrakeFromMps << " m/s";
  const double t0 = ros::WallTime::now().toSec();
  h->armZeroWatch();
  h->odom_age_s = 30.0;
  expectBrakesToZero("odometry 30 s old", t0);
  EXPECT_TRUE(h->waitFor(
      [] { return diagnosticSays("odometry refused (implausible)", "odom: age of header.stamp = 30"); }, 3.0))
      << "diagnostic: last refusal '" << Harness::value(h->lastDiagnostic(), "last refusal") << "'";
  h->odom_age_s = 0.0;
  EXPECT_TRUE(h->waitFor(moving, 5.0)) << "resumes on fresh odometry";
}

/// Sets one double of the controller's dynamic_reconfigure server; returns the value the server holds after it.
double reconfigure(const std::string& name, double value)
{
  return convoy_common::testing::reconfigure("controller", name, value);
}

TEST(ControllerRos, InvalidReconfigureIsRefusedAndTheServerKeepsTheLastValidConfiguration)
{
  // issue 14: k_x nan was kept by the server and every later valid change refused; -5 was clamped to 0
  h->send_odom = true;
  h->send_desired = true;
  ASSERT_TRUE(h->waitFor(moving, 5.0));
  const double k_x = reconfigure("k_x", 0.1);
  EXPECT_EQ(k_x, 0.1);
  EXPECT_EQ(reconfigure("k_x", std::numeric_limits<double>::quiet_NaN()), 0.1) << "NaN refused, 0.1 kept";
  EXPECT_EQ(reconfigure("path_lambda_theta", 1.5), 1.5) << "a valid change after a refused one is taken";
  EXPECT_EQ(reconfigure("path_lambda_theta", -5.0), 1.5) << "-5 refused, not clamped to 0";
  EXPECT_EQ(reconfigure("epsilon", 0.0), 0.2) << "epsilon is divided by: 0 refused";
  EXPECT_EQ(reconfigure("max_heading_offset_rad", 1e9), 0.2) << "beyond the validated range: refused";
  EXPECT_EQ(reconfigure("path_lambda_theta", 1.0), 1.0) << "back to the default";
  EXPECT_TRUE(h->waitFor(moving, 5.0)) << "still driving: a refused change does not stop the follower";
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "controller_ros_test");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  Harness harness;
  h = &harness;
  const int rc = RUN_ALL_TESTS();
  h = nullptr;
  spinner.stop();
  return rc;
}
