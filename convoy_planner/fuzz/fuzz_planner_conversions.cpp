// libFuzzer harness: the planner's message conversions (planner_conversions.h) and input decisions
// (crumb_intake.h) on arbitrary Odometry and Breadcrumb messages and planner outputs.
// Invariants:
//   - fromMsg(Odometry) is Ok exactly when x, y and tf2's yaw are finite and the frame is empty or
//     ~odom_frame; NonFinite comes before WrongFrame; Ok gives the message's position and a yaw in
//     [-pi, pi]; anything else leaves the outputs untouched;
//   - checkCrumb is Lost exactly for valid = false, then NonFiniteOrZeroStamp, then NoFrame, else Ok;
//   - yawToQuaternionMsg gives a unit rotation about z whose yaw (tf2) is the angle, wrapped;
//   - desiredPose is the follower's pose exactly when the status is Idle, else the output's point.
#include "convoy_planner/crumb_intake.h"
#include "convoy_planner/planner_conversions.h"
#include "convoy_fuzz.h"

#include <convoy_common/angles.h>
#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

using namespace convoy_planner;
using convoy_fuzz::pickDouble;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  FuzzedDataProvider in(data, size);
  static const char* kFrames[] = { "", "odom", "map", "base_link", "/odom" };
  nav_msgs::Odometry o;
  o.header.frame_id = kFrames[in.ConsumeIntegralInRange<int>(0, 4)];
  o.pose.pose.position.x = pickDouble(in, -100, 100);
  o.pose.pose.position.y = pickDouble(in, -100, 100);
  o.pose.pose.orientation.x = pickDouble(in, -1, 1);
  o.pose.pose.orientation.y = pickDouble(in, -1, 1);
  o.pose.pose.orientation.z = pickDouble(in, -1, 1);
  o.pose.pose.orientation.w = pickDouble(in, -1, 1);
  Eigen::Vector2d p(7, 8);
  double yaw = 9.0;
  const OdomCheck oc = fromMsg(o, "odom", &p, &yaw);
  const double tf_yaw = tf2::getYaw(o.pose.pose.orientation);
  const bool finite = std::isfinite(o.pose.pose.position.x) && std::isfinite(o.pose.pose.position.y) &&
                      std::isfinite(tf_yaw);
  const bool frame_ok = o.header.frame_id.empty() || o.header.frame_id == "odom";
  const OdomCheck expect = !finite ? OdomCheck::NonFinite : !frame_ok ? OdomCheck::WrongFrame : OdomCheck::Ok;
  FUZZ_CHECK(oc == expect, "odometry check %d, expected %d", int(oc), int(expect));
  if (oc == OdomCheck::Ok)
  {
    FUZZ_CHECK(p.x() == o.pose.pose.position.x && p.y() == o.pose.pose.position.y, "position changed");
    FUZZ_CHECK(std::abs(yaw) <= M_PI, "yaw %g", yaw);
  }
  else
    FUZZ_CHECK(p == Eigen::Vector2d(7, 8) && yaw == 9.0, "a refused odometry wrote its outputs");

  convoy_msgs::Breadcrumb c;
  c.valid = in.ConsumeBool();
  if (in.ConsumeBool())
    c.header.stamp = ros::Time(in.ConsumeIntegral<uint32_t>(), in.ConsumeIntegralInRange<uint32_t>(0, 999999999));
  c.header.frame_id = kFrames[in.ConsumeIntegralInRange<int>(0, 4)];
  c.position.x = pickDouble(in, -10, 10);
  c.position.y = pickDouble(in, -10, 10);
  const CrumbCheck cc = checkCrumb(c);
  const CrumbCheck ce = !c.valid ? CrumbCheck::Lost
                        : (!std::isfinite(c.position.x) || !std::isfinite(c.position.y) || c.header.stamp.isZero())
                            ? CrumbCheck::NonFiniteOrZeroStamp
                        : c.header.frame_id.empty() ? CrumbCheck::NoFrame
                                                    : CrumbCheck::Ok;
  FUZZ_CHECK(cc == ce, "crumb check %d, expected %d", int(cc), int(ce));

  const double a = pickDouble(in, -10, 10);
  const geometry_msgs::Quaternion q = yawToQuaternionMsg(a);
  if (std::isfinite(a) && std::abs(a) < 1e6)
  {
    FUZZ_CHECK(q.x == 0.0 && q.y == 0.0 && std::abs(q.z * q.z + q.w * q.w - 1.0) < 1e-12, "not a unit z rotation");
    const double back = tf2::getYaw(q);
    FUZZ_CHECK(std::abs(convoy_common::wrapAngle(back - a)) < 1e-9, "yaw %g back as %g", a, back);
  }

  PathPlanner::Output out;
  out.status = static_cast<PathPlanner::Status>(in.ConsumeIntegralInRange<int>(0, 5));
  out.position = Eigen::Vector2d(pickDouble(in, -10, 10), pickDouble(in, -10, 10));
  out.path_angle = pickDouble(in, -4, 4);
  const Eigen::Vector2d f(pickDouble(in, -10, 10), pickDouble(in, -10, 10));
  const double fy = pickDouble(in, -4, 4);
  const DesiredPose d = desiredPose(out, f, fy);
  const bool idle = out.status == PathPlanner::Status::Idle;
  FUZZ_CHECK(holdsStillAtFollower(out.status) == idle, "holds still off Idle");
  const Eigen::Vector2d& want_p = idle ? f : out.position;
  const double want_a = idle ? fy : out.path_angle;
  FUZZ_CHECK((d.position.array() == want_p.array() || (d.position.array().isNaN() && want_p.array().isNaN())).all() &&
                 (d.path_angle == want_a || (std::isnan(d.path_angle) && std::isnan(want_a))),
             "desired pose is not the %s", idle ? "follower's" : "path's");
  return 0;
}
