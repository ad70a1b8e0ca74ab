// Parameters of the simulated Pioneer 3-DX class differential-drive base (ROS-free).
// Defaults: DESIGN.md "Pioneer 3-DX figures" and ARIA's p3dx defaults (TransAccel 300 mm/s^2,
// RotAccel 100 deg/s^2). All lengths m, times s; angles in the names that say deg.
#pragma once

#include <cstdint>
#include <string>

namespace convoy_sim
{
struct DiffDriveParams
{
  double axle_track_m = 0.33;         ///< distance between the drive wheels, m (> 0)
  double wheel_diameter_m = 0.195;    ///< true drive wheel diameter, m (> 0)
  double max_speed_mps = 1.2;         ///< |v| limit, m/s (> 0)
  double max_yaw_rate_dps = 300.0;    ///< |omega| limit, deg/s (> 0)
  double max_accel_mps2 = 0.3;        ///< |dv/dt| limit, m/s^2 (>= 0; 0 = unlimited, a kinematic base)
  double max_yaw_accel_dps2 = 100.0;  ///< |domega/dt| limit, deg/s^2 (>= 0; 0 = unlimited)
  double cmd_timeout_s = 0.2;         ///< watchdog: command -> zero this long after the last one, s (> 0)

  // Encoder errors: odometry integrates the *measured* wheel travel, so it drifts from truth.
  double wheel_radius_error_right =
      0.0;  ///< relative error of the right radius odometry assumes (0.01 = +1 %), (-0.5, 0.5)
  double wheel_radius_error_left = 0.0;  ///< same, left wheel
  double slip_noise = 0.0;               ///< std of the relative wheel-travel noise per 10 ms of travel, [0, 0.5]
  double encoder_ticks_per_m =
      0.0;                 ///< encoder resolution, ticks per m of wheel travel (0 = no quantisation; P3-DX ~128000)
  std::uint32_t seed = 1;  ///< seed of the slip-noise RNG (fixed: runs are repeatable)

  double max_substep_s = 0.001;  ///< internal integration step, s, (0, 0.01]

  double wheelRadius() const { return 0.5 * wheel_diameter_m; }
  double maxYawRate() const;   ///< rad/s
  double maxYawAccel() const;  ///< rad/s^2

  /// Throws std::invalid_argument naming the parameter, its value and the allowed range.
  void validate() const;
  /// One line with every value and its unit, for the start-up log.
  std::string describe() const;
};

}  // namespace convoy_sim
