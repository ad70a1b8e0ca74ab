#include "convoy_control/diff_drive_kinematics.h"

#include <cmath>

namespace convoy_control
{
double saturate(double s, double eps)
{
  if (std::abs(s) <= eps)
    return s / eps;
  return s > 0.0 ? 1.0 : -1.0;
}

Eigen::Vector3d saturate(const Eigen::Vector3d& s, double eps)
{
  return Eigen::Vector3d(saturate(s.x(), eps), saturate(s.y(), eps), saturate(s.z(), eps));
}

DiffDriveKinematics::DiffDriveKinematics(double wheel_radius_m, double axle_track_m)
  : radius_(wheel_radius_m), track_(axle_track_m)
{}

Eigen::Matrix<double, 3, 2> DiffDriveKinematics::inputMatrix(double th) const
{
  const double a = 0.5 * radius_;
  const double b = radius_ / track_;
  Eigen::Matrix<double, 3, 2> B;
  B << a * std::cos(th), a * std::cos(th),  //
      a * std::sin(th), a * std::sin(th),   //
      b, -b;
  return B;
}

Eigen::Matrix<double, 2, 3> DiffDriveKinematics::pseudoInverse(double th) const
{
  return inputMatrix(th).completeOrthogonalDecomposition().pseudoInverse();
}

Eigen::Vector2d DiffDriveKinematics::wheelRatesToTwist(const Eigen::Vector2d& w) const
{
  return Eigen::Vector2d(0.5 * radius_ * (w(0) + w(1)), radius_ / track_ * (w(0) - w(1)));
}

Eigen::Vector2d DiffDriveKinematics::twistToWheelRates(double v, double omega) const
{
  const double sum = 2.0 * v / radius_;          // wr + wl
  const double diff = omega * track_ / radius_;  // wr - wl
  return Eigen::Vector2d(0.5 * (sum + diff), 0.5 * (sum - diff));
}

}  // namespace convoy_control
