// Pinhole camera model of the simulated camera (ROS-free: Eigen + std).
//
// Pixel convention (the same as OpenCV and image_geometry): the pixel in column i, row j has its
// CENTRE at image coordinates (u, v) = (i, j) and covers [i - 0.5, i + 0.5] x [j - 0.5, j + 0.5].
// A point (x, y, z) in the camera optical frame (z forward, x right, y down, metres) projects to
//   u = fx * x / z + cx,   v = fy * y / z + cy.
// With the defaults cx = 320, cy = 240 (640x480) the principal point is half a pixel right of and
// below the geometric image centre (319.5, 239.5), as in the CameraInfo the camera_sim publishes.
#pragma once

#include <Eigen/Core>
#include <string>

namespace convoy_sim
{
struct PinholeCamera
{
  int width = 640;       ///< px
  int height = 480;      ///< px
  double fx = 835.235;   ///< px
  double fy = 835.235;   ///< px
  double cx = 320.0;     ///< px, principal point (pixel-centre convention above)
  double cy = 240.0;     ///< px

  /// Throws std::invalid_argument naming the field, its value and the allowed range.
  void validate() const;

  /// Projects a point given in the optical frame (requires z > 0) to (u, v) in px.
  Eigen::Vector2d project(const Eigen::Vector3d& p_optical) const
  {
    return { fx * p_optical.x() / p_optical.z() + cx, fy * p_optical.y() / p_optical.z() + cy };
  }
  /// The ray through (u, v), scaled so that its z component is 1 (so a distance along it is a depth).
  Eigen::Vector3d ray(double u, double v) const { return { (u - cx) / fx, (v - cy) / fy, 1.0 }; }

  /// One-line description for logs: "640x480 fx=835.235 fy=835.235 cx=320 cy=240".
  std::string describe() const;
};

}  // namespace convoy_sim
