// Speed, turn-rate and acceleration limits of the base, applied in one place.
// ROS-free.
#pragma once

#include <limits>

namespace convoy_control
{
struct CommandLimits
{
  double max_speed_mps = 0.75;
  double max_reverse_speed_mps = 0.2;
  double max_turn_rate_radps = 1.0;
  double max_accel_mps2 = 0.5;
  double max_angular_accel_radps2 = 2.0;
  bool preserve_curvature = true;  ///< scale v and omega by one factor when a speed/turn limit clips
};

class CommandLimiter
{
public:
  explicit CommandLimiter(const CommandLimits& limits = CommandLimits()) : limits_(limits) {}

  /// Limits (v, omega) in place against the velocity limits and, over dt_s since the last
  /// command, the acceleration limits. Returns true when anything was clipped.
  /// The first command after reset() ramps up from (0, 0): braking on start.
  /// speed_cap_mps lowers the forward speed limit for this command only (the braking governor).
  bool apply(double* v_mps, double* omega_radps, double dt_s,
             double speed_cap_mps = std::numeric_limits<double>::infinity());

  /// Forget the last command: the next one ramps from zero (call whenever the robot was stopped).
  void reset()
  {
    last_v_ = 0.0;
    last_omega_ = 0.0;
  }

  void setLimits(const CommandLimits& limits) { limits_ = limits; }
  const CommandLimits& limits() const { return limits_; }

private:
  CommandLimits limits_;
  double last_v_ = 0.0;
  double last_omega_ = 0.0;
};

}  // namespace convoy_control
