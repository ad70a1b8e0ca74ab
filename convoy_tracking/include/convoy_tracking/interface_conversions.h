// Message -> core conversions of the interface (snake state + camera info -> relative position):
// pure functions (message headers and image_geometry, no node handle, no clock), gtested
// (test/test_interface_conversions.cpp) and fuzzed (fuzz/fuzz_interface_conversions.cpp).
#pragma once

#include <convoy_msgs/SnakeState.h>
#include <sensor_msgs/CameraInfo.h>

#include <cstdint>
#include <string>

#include "convoy_tracking/relative_position.h"

namespace convoy_tracking
{
/// CameraInfo -> intrinsics: K's fx, fy, cx, cy, replaced by image_geometry's pinhole model's
/// (the projection matrix P's entries) when the model takes the message. Returns empty, or the
/// model's error when it throws; *k then keeps K's entries. The caller refuses a CameraInfo with an error; checkIntrinsics judges the rest.
std::string intrinsicsFromMsg(const sensor_msgs::CameraInfo& msg, Intrinsics* k);

/// The snake quantities of a SnakeState (pixels, radians).
SnakeMeasurement measurementFromMsg(const convoy_msgs::SnakeState& msg);

/// Breadcrumb flags (convoy_msgs/Breadcrumb FLAG_*) of a valid crumb from snake state `msg`:
/// FLAG_PARTIAL when the snake is partial or touches the border; FLAG_REACQUIRED when the target was
/// lost before this crumb (was_lost) or the tracker says it re-acquired it.
std::uint8_t crumbFlags(const convoy_msgs::SnakeState& msg, bool was_lost);

/// Whether a snake state can give a valid breadcrumb before the maths, checked in this order.
enum class StateGate
{
  Ok,
  NotTracking,  ///< the tracker is LOST or ACQUIRING a candidate: no measurement
  TooOld,       ///< older than max_state_age_s (age_s = now - its stamp, s)
};
/// The maths (intrinsics trusted, computeRelativePosition valid) decide the rest.
StateGate gateState(const convoy_msgs::SnakeState& msg, double age_s, double max_state_age_s);

}  // namespace convoy_tracking
