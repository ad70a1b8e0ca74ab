// Pan controller (ROS-free: std only; docs/pan.md): points a camera on a pan joint at the snake's
// centroid, and sweeps towards where the target was last seen when it is lost (the thesis's future
// work, Sec 7: "a pan and tilt unit could be controlled to keep the visual target centered").
//
// Every camera frame: the centroid's bearing from the optical axis (rad, + left, REP-103) and the
// pan the camera had at that image's stamp (rad, + left of body x) give the target's direction in
// the body, pan + bearing. The command (an absolute pan, as p2os sends the VC-C4) goes to that
// direction, at most max_rate_rps fast, and stays where it is while the bearing is within the
// deadband (the camera does not hunt the snake's noise). Lost: after search_delay_s it sweeps at
// search_rate_rps from the last direction onwards, the way the target was last moving across the
// body (or towards its side when it was not), and back between the limits until the target returns.
//
//   convoy_tracking::PanController pan(params);     // params.validate() must be empty
//   PanController::Output o = pan.update({ t, tracking, bearing_rad, pan_rad });
//   send o.command_rad
#pragma once

#include <string>

namespace convoy_tracking
{
struct PanControllerParams
{
  double deadband_rad = 0.035;     ///< rad (2 deg, ~29 px at f = 835 px): a bearing within it leaves the command
  double max_rate_rps = 1.571;     ///< rad/s (90 deg/s, the VC-C4's fastest): the command's slew limit
  double limit_rad = 1.710;        ///< rad (98 deg, the VC-C4's): commands stay within +-limit_rad
  double search_rate_rps = 0.524;  ///< rad/s (30 deg/s): the sweep's speed while the target is lost
  double search_delay_s = 0.5;     ///< s: lost this long before the sweep starts (short losses hold the pan)
  double max_step_s = 0.5;         ///< s: a longer gap between frames counts as this long (a stall moves nothing far)

  /// Empty when valid, else names the parameter, its value and the allowed range.
  std::string validate() const;
};

class PanController
{
public:
  enum class Mode
  {
    Idle,       ///< the target was never seen: the command stays (0 at start)
    Centring,   ///< tracking, the command moves to the target's direction
    Holding,    ///< tracking within the deadband, or lost for less than search_delay_s
    Searching,  ///< lost: sweeping
  };

  struct Input
  {
    double t_s = 0.0;          ///< the image's stamp, s
    bool tracking = false;     ///< the snake holds the target (SnakeState STATUS_TRACKING)
    double bearing_rad = 0.0;  ///< the centroid's bearing from the optical axis, + left (used when tracking)
    double pan_rad = 0.0;      ///< the measured pan at t_s, + left of body x
  };

  struct Output
  {
    double command_rad = 0.0;  ///< absolute pan to command, rad, in [-limit_rad, limit_rad]
    Mode mode = Mode::Idle;
  };

  /// Throws std::invalid_argument with validate()'s message on invalid parameters.
  explicit PanController(const PanControllerParams& params);

  /// One frame. Frames must come in time order (an older t_s is treated as dt = 0). A non-finite
  /// bearing or pan counts as not tracking (the command then never becomes non-finite).
  Output update(const Input& in);
  void reset();
  const PanControllerParams& params() const { return params_; }

private:
  double clampToLimits(double a) const;
  double toward(double from, double to, double max_step) const;

  PanControllerParams params_;
  bool have_t_ = false, seen_ = false;
  double last_t_ = 0.0;
  double command_ = 0.0;
  double last_direction_ = 0.0;  ///< rad in the body: pan + bearing when last seen
  double direction_rate_ = 0.0;  ///< rad/s: how the direction was changing when last seen (low-passed)
  double last_seen_t_ = 0.0;
  double sweep_sign_ = 1.0;  ///< +1: sweeping left
  bool sweeping_ = false;
};

}  // namespace convoy_tracking
