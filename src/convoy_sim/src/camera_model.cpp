#include <convoy_sim/camera_model.h>

#include <algorithm>
#include <cmath>

namespace convoy_sim
{
Eigen::Matrix3d cameraLinkToOptical()
{
  Eigen::Matrix3d R;
  // columns: optical x = -link y, optical y = -link z, optical z = link x
  R << 0, 0, 1,  //
      -1, 0, 0,  //
      0, -1, 0;
  return R;
}

Eigen::Isometry3d baseToCameraLink(const CameraMount& m)
{
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(m.x, m.y, m.z);
  return T;
}

Eigen::Isometry3d baseToOptical(const CameraMount& m)
{
  Eigen::Isometry3d T = baseToCameraLink(m);
  T.linear() = cameraLinkToOptical();
  return T;
}

Eigen::Isometry3d cameraInWorld(const PlanarPose& base, const CameraMount& mount)
{
  Eigen::Isometry3d T_wb = Eigen::Isometry3d::Identity();
  T_wb.linear() = Eigen::AngleAxisd(base.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T_wb.translation() = Eigen::Vector3d(base.x, base.y, 0.0);
  return T_wb * baseToOptical(mount);
}

Eigen::Vector3d jitterAngles(const PlateJitter& j, double t, std::uint64_t seed)
{
  const double w1 = 2.0 * M_PI / std::max(j.period_s, 1e-6);
  const double w2 = w1 / 1.618033988749895;
  auto phase = [seed](int k) {
    std::uint64_t z = seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(k) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 31)) * 0x94D049BB133111EBull;
    return 2.0 * M_PI * ((z >> 11) * (1.0 / 9007199254740992.0));
  };
  auto wander = [&](double amp, int k) {
    return amp * (0.6 * std::sin(w1 * t + phase(2 * k)) + 0.4 * std::sin(w2 * t + phase(2 * k + 1)));
  };
  return { wander(j.roll_rad, 0), wander(j.pitch_rad, 1), wander(j.yaw_rad, 2) };
}

Eigen::Isometry3d plateInWorld(const PlanarPose& leader, double height_m, const Eigen::Vector3d& rpy)
{
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(leader.yaw + rpy.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(leader.x, leader.y, height_m);
  return T;
}

PlanarPose extrapolate(const PlanarPose& p, double vx, double vy, double wz, double dt)
{
  const double dth = wz * dt;
  // exact integration of a constant body twist: displacement in the body frame at the start
  double a, b;  // sin(dth)/wz and (1 - cos(dth))/wz, with their small-angle limits
  if (std::fabs(dth) < 1e-9)
  {
    a = dt;
    b = 0.5 * wz * dt * dt;
  }
  else
  {
    a = std::sin(dth) / wz;
    b = (1.0 - std::cos(dth)) / wz;
  }
  const double dx_body = a * vx - b * vy;
  const double dy_body = b * vx + a * vy;
  PlanarPose out;
  out.x = p.x + std::cos(p.yaw) * dx_body - std::sin(p.yaw) * dy_body;
  out.y = p.y + std::sin(p.yaw) * dx_body + std::cos(p.yaw) * dy_body;
  out.yaw = std::atan2(std::sin(p.yaw + dth), std::cos(p.yaw + dth));
  return out;
}

std::vector<BoxObstacle> leaderBody(const PlanarPose& leader, double plate_bottom_z, double plate_centre_z)
{
  BoxObstacle b;
  b.x = leader.x;
  b.y = leader.y;
  b.yaw = leader.yaw;
  b.size_x = 0.45;
  b.size_y = 0.38;
  b.height = std::max(0.02, std::min(0.22, plate_bottom_z - 0.03));
  b.colour = Rgb{ 150.f, 28.f, 24.f };  // Pioneer red
  BoxObstacle mast;
  const double behind = 0.02;  // m forward of the plate plane: hidden behind the plate from behind the leader
  mast.x = leader.x + behind * std::cos(leader.yaw);
  mast.y = leader.y + behind * std::sin(leader.yaw);
  mast.yaw = leader.yaw;
  mast.size_x = 0.015;
  mast.size_y = 0.015;
  mast.z_min = b.height;
  mast.height = std::max(0.01, plate_centre_z - b.height);
  mast.colour = Rgb{ 45.f, 45.f, 48.f };
  return { b, mast };
}

}  // namespace convoy_sim
