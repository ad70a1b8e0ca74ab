#include "convoy_tracking/interface_conversions.h"

#include <convoy_msgs/Breadcrumb.h>
#include <image_geometry/pinhole_camera_model.h>

#include <exception>

namespace convoy_tracking
{
std::string intrinsicsFromMsg(const sensor_msgs::CameraInfo& msg, Intrinsics* k)
{
  std::string err;
  k->fx = msg.K[0];
  k->fy = msg.K[4];
  k->cx = msg.K[2];
  k->cy = msg.K[5];
  try
  {
    image_geometry::PinholeCameraModel model;
    if (model.fromCameraInfo(msg))
    {
      k->fx = model.fx();
      k->fy = model.fy();
      k->cx = model.cx();
      k->cy = model.cy();
    }
  }
  catch (const std::exception& e)
  {
    err = e.what();
  }
  return err;
}

SnakeMeasurement measurementFromMsg(const convoy_msgs::SnakeState& msg)
{
  return SnakeMeasurement{ msg.xc_px, msg.yc_px, msg.l_px, msg.h_px, msg.phi_rad };
}

std::uint8_t crumbFlags(const convoy_msgs::SnakeState& msg, bool was_lost)
{
  std::uint8_t flags = 0;
  if (msg.flags & (convoy_msgs::SnakeState::FLAG_PARTIAL | convoy_msgs::SnakeState::FLAG_TOUCHES_BORDER))
    flags |= convoy_msgs::Breadcrumb::FLAG_PARTIAL;
  if (was_lost || (msg.flags & convoy_msgs::SnakeState::FLAG_REACQUIRED))
    flags |= convoy_msgs::Breadcrumb::FLAG_REACQUIRED;
  return flags;
}

StateGate gateState(const convoy_msgs::SnakeState& msg, double age_s, double max_state_age_s)
{
  if (msg.status != convoy_msgs::SnakeState::STATUS_TRACKING)
    return StateGate::NotTracking;
  if (age_s > max_state_age_s)
    return StateGate::TooOld;
  return StateGate::Ok;
}

}  // namespace convoy_tracking
