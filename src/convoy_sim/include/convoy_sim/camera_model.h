// Geometry of the simulated camera on its vehicle (ROS-free: Eigen + std): the mount, the
// optical-frame rotation, the plate on the leader with its hand-held jitter, and the pose
// extrapolation the camera_sim uses to place both vehicles at the exact image stamp.
#pragma once

#include <convoy_sim/renderer.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

namespace convoy_sim
{
/// A planar pose in the world (x, y in m, yaw in rad from world x, CCW).
struct PlanarPose
{
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

/// Camera mount on the body (base_link: x forward, y left, z up). The camera looks along body +x.
struct CameraMount
{
  double x = 0.1;  ///< m
  double y = 0.0;  ///< m
  double z = 0.3;  ///< m: also the height of the plate on the vehicle ahead
};

/// Rotation from camera_link (x forward, y left, z up) to the optical frame (z forward, x right,
/// y down): the columns are the optical axes expressed in camera_link. As a quaternion
/// (x, y, z, w) = (-0.5, 0.5, -0.5, 0.5).
Eigen::Matrix3d cameraLinkToOptical();

/// base_link -> camera_link (pure translation by the mount).
Eigen::Isometry3d baseToCameraLink(const CameraMount& mount);
/// base_link -> optical frame.
Eigen::Isometry3d baseToOptical(const CameraMount& mount);
/// The optical frame in the world for a base at `base`.
Eigen::Isometry3d cameraInWorld(const PlanarPose& base, const CameraMount& mount);

/// Plate wander of a hand-held target: roll, pitch, yaw (rad) at time t, each a sum of two sines of
/// incommensurate periods (period_s and period_s * 1.618) whose peak stays within the amplitude.
/// Phases depend on `seed`; all zeros when the amplitudes are zero.
struct PlateJitter
{
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;
  double period_s = 4.0;
};
Eigen::Vector3d jitterAngles(const PlateJitter& jitter, double t_s, std::uint64_t seed);

/// The plate frame P (render_scene.h) in the world: centred on the leader's origin at `height_m`,
/// x_P along the leader's forward axis (the coloured face looks backwards), then turned by the
/// jitter: R = Rz(leader yaw) * Rz(yaw_j) * Ry(pitch_j) * Rx(roll_j).
Eigen::Isometry3d plateInWorld(const PlanarPose& leader, double height_m, const Eigen::Vector3d& roll_pitch_yaw);

/// Moves a pose by its body-frame twist (vx, vy in m/s along the body axes, wz in rad/s) for dt
/// seconds (negative dt goes back), integrating the constant twist exactly (arcs).
PlanarPose extrapolate(const PlanarPose& pose, double vx, double vy, double wz, double dt);

/// Boxes standing for the vehicle carrying the plate: its body (Pioneer 3-DX class: 0.45 x 0.38 m,
/// red), kept 3 cm below the plate's lower edge so it never hides the plate from a camera at the
/// plate's height, and a thin dark mast from the body up to the plate centre, just behind the plate.
std::vector<BoxObstacle> leaderBody(const PlanarPose& leader, double plate_bottom_z, double plate_centre_z);

}  // namespace convoy_sim
