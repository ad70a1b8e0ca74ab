// libFuzzer harness: the controller's message -> core conversions (controller_conversions.h) on
// arbitrary DesiredState and Odometry messages (any doubles, any status byte, zero stamps).
// Invariants:
//   - fromMsg(DesiredState) names a field exactly when one of x, y, path_angle, speed,
//     path_angle_rate is not finite, and the first of them in that order;
//   - otherwise the point is the message's numbers, its stamp the header's (now_s for a zero one),
//     the status the byte's (IDLE above STATUS_LOST_STOPPED), has_path exactly when the byte is not
//     STATUS_IDLE, the leader speed finite (the message's when finite, else 0);
//   - fromMsg(Odometry) succeeds exactly when x, y are finite and the quaternion is usable; the yaw
//     is then in [-pi, pi]; a failure leaves the pose untouched.
#include "convoy_control/controller_conversions.h"
#include "convoy_fuzz.h"

#include <convoy_common/pose2d.h>

using namespace convoy_control;
using convoy_fuzz::pickDouble;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  FuzzedDataProvider in(data, size);
  convoy_msgs::DesiredState m;
  if (!in.ConsumeBool())
    m.header.stamp = ros::Time(in.ConsumeIntegral<uint32_t>(), in.ConsumeIntegralInRange<uint32_t>(0, 999999999));
  m.x = pickDouble(in, -100, 100);
  m.y = pickDouble(in, -100, 100);
  m.path_angle = pickDouble(in, -4, 4);
  m.speed = pickDouble(in, -2, 2);
  m.path_angle_rate = pickDouble(in, -2, 2);
  m.leader_speed = pickDouble(in, -2, 2);
  m.leader_accel = pickDouble(in, -2, 2);
  m.status = in.ConsumeIntegral<uint8_t>();
  const double now_s = in.ConsumeFloatingPointInRange<double>(0, 1e9);

  const DesiredConversion c = fromMsg(m, now_s);
  const char* first = !std::isfinite(m.x)                 ? "x"
                      : !std::isfinite(m.y)               ? "y"
                      : !std::isfinite(m.path_angle)      ? "path_angle"
                      : !std::isfinite(m.speed)           ? "speed"
                      : !std::isfinite(m.path_angle_rate) ? "path_angle_rate"
                                                          : "";
  FUZZ_CHECK(c.non_finite_field == first, "named '%s', first non-finite '%s'", c.non_finite_field.c_str(), first);
  if (c.non_finite_field.empty())
  {
    FUZZ_CHECK(c.point.x == m.x && c.point.y == m.y && c.point.path_angle == m.path_angle && c.point.speed == m.speed &&
                   c.point.path_angle_rate == m.path_angle_rate,
               "point differs from the message");
    FUZZ_CHECK(c.point.stamp_s == (m.header.stamp.isZero() ? now_s : m.header.stamp.toSec()), "stamp %g",
               c.point.stamp_s);
    const uint8_t expect = m.status <= convoy_msgs::DesiredState::STATUS_LOST_STOPPED ? m.status : 0;
    FUZZ_CHECK(static_cast<uint8_t>(c.status) == expect, "status %u for byte %u", unsigned(c.status),
               unsigned(m.status));
    FUZZ_CHECK(c.has_path == (m.status != convoy_msgs::DesiredState::STATUS_IDLE), "has_path for byte %u",
               unsigned(m.status));
    FUZZ_CHECK(std::isfinite(c.leader_speed_mps), "leader speed %g", c.leader_speed_mps);
    FUZZ_CHECK(!std::isfinite(m.leader_speed) || c.leader_speed_mps == m.leader_speed, "leader speed changed");
    FUZZ_CHECK(std::isfinite(c.leader_accel_mps2), "leader accel %g", c.leader_accel_mps2);
    FUZZ_CHECK(!std::isfinite(m.leader_accel) || c.leader_accel_mps2 == m.leader_accel, "leader accel changed");
  }

  nav_msgs::Odometry o;
  o.pose.pose.position.x = pickDouble(in, -100, 100);
  o.pose.pose.position.y = pickDouble(in, -100, 100);
  o.pose.pose.orientation.x = pickDouble(in, -1, 1);
  o.pose.pose.orientation.y = pickDouble(in, -1, 1);
  o.pose.pose.orientation.z = pickDouble(in, -1, 1);
  o.pose.pose.orientation.w = pickDouble(in, -1, 1);
  const auto& q = o.pose.pose.orientation;
  Pose2D pose{ 1.0, 2.0, 3.0 };
  const bool ok = fromMsg(o, &pose);
  const bool usable = std::isfinite(o.pose.pose.position.x) && std::isfinite(o.pose.pose.position.y) &&
                      convoy_common::isUsableQuaternion(q.x, q.y, q.z, q.w);
  FUZZ_CHECK(ok == usable, "accepted %d, usable %d", ok, usable);
  if (ok)
  {
    FUZZ_CHECK(pose.x == o.pose.pose.position.x && pose.y == o.pose.pose.position.y, "position changed");
    FUZZ_CHECK(std::isfinite(pose.yaw) && std::abs(pose.yaw) <= M_PI, "yaw %g", pose.yaw);
  }
  else
    FUZZ_CHECK(pose.x == 1.0 && pose.y == 2.0 && pose.yaw == 3.0, "a refused odometry changed the pose");
  return 0;
}
