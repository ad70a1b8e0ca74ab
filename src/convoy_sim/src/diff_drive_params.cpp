#include "convoy_sim/diff_drive_params.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace convoy_sim
{
namespace
{
constexpr double kDegToRad = M_PI / 180.0;

void require(bool ok, const char* name, double value, const char* range)
{
  if (!ok || !std::isfinite(value))
  {
    std::ostringstream s;
    s << name << " = " << value << ": must be " << range;
    throw std::invalid_argument(s.str());
  }
}
}  // namespace

double DiffDriveParams::maxYawRate() const
{
  return max_yaw_rate_dps * kDegToRad;
}
double DiffDriveParams::maxYawAccel() const
{
  return max_yaw_accel_dps2 * kDegToRad;
}

void DiffDriveParams::validate() const
{
  require(axle_track_m > 0.0, "axle_track_m", axle_track_m, "> 0 (m)");
  require(wheel_diameter_m > 0.0, "wheel_diameter_m", wheel_diameter_m, "> 0 (m)");
  require(max_speed_mps > 0.0, "max_speed_mps", max_speed_mps, "> 0 (m/s)");
  require(max_yaw_rate_dps > 0.0, "max_yaw_rate_dps", max_yaw_rate_dps, "> 0 (deg/s)");
  require(max_accel_mps2 >= 0.0, "max_accel_mps2", max_accel_mps2, ">= 0 (m/s^2; 0 = unlimited)");
  require(max_yaw_accel_dps2 >= 0.0, "max_yaw_accel_dps2", max_yaw_accel_dps2, ">= 0 (deg/s^2; 0 = unlimited)");
  require(cmd_timeout_s > 0.0, "cmd_timeout_s", cmd_timeout_s, "> 0 (s)");
  require(std::fabs(wheel_radius_error_right) < 0.5, "wheel_radius_error_right", wheel_radius_error_right,
          "in (-0.5, 0.5) (relative)");
  require(std::fabs(wheel_radius_error_left) < 0.5, "wheel_radius_error_left", wheel_radius_error_left,
          "in (-0.5, 0.5) (relative)");
  require(slip_noise >= 0.0 && slip_noise <= 0.5, "slip_noise", slip_noise, "in [0, 0.5] (relative)");
  require(encoder_ticks_per_m >= 0.0, "encoder_ticks_per_m", encoder_ticks_per_m, ">= 0 (0 = no quantisation)");
  require(max_substep_s > 0.0 && max_substep_s <= 0.01, "max_substep_s", max_substep_s, "in (0, 0.01] (s)");
}

std::string DiffDriveParams::describe() const
{
  std::ostringstream s;
  s << "axle_track " << axle_track_m << " m, wheel_diameter " << wheel_diameter_m << " m, max_speed " << max_speed_mps
    << " m/s, max_yaw_rate " << max_yaw_rate_dps << " deg/s, max_accel " << max_accel_mps2 << " m/s^2, max_yaw_accel "
    << max_yaw_accel_dps2 << " deg/s^2, cmd_timeout " << cmd_timeout_s << " s, wheel_radius_error R/L "
    << wheel_radius_error_right << "/" << wheel_radius_error_left << ", slip_noise " << slip_noise
    << ", encoder_ticks_per_m " << encoder_ticks_per_m << ", seed " << seed;
  return s.str();
}

}  // namespace convoy_sim
