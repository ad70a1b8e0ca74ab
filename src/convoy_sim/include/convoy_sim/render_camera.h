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
/// Lens distortion, OpenCV's / ROS's plumb_bob model (sensor_msgs/CameraInfo D = [k1, k2, p1, p2, k3]),
/// acting on normalised image coordinates (x, y) = ((u - cx) / fx, (v - cy) / fy):
///   r^2 = x^2 + y^2,  x_d = x (1 + k1 r^2 + k2 r^4 + k3 r^6) + 2 p1 x y + p2 (r^2 + 2 x^2),
///                     y_d = y (1 + k1 r^2 + k2 r^4 + k3 r^6) + p1 (r^2 + 2 y^2) + 2 p2 x y.
/// All zero: none (the ideal pinhole). Unitless.
struct LensDistortion
{
  double k1 = 0.0;
  double k2 = 0.0;
  double p1 = 0.0;
  double p2 = 0.0;
  double k3 = 0.0;
  bool none() const { return k1 == 0.0 && k2 == 0.0 && p1 == 0.0 && p2 == 0.0 && k3 == 0.0; }
  /// The distorted normalised point of the ideal normalised point (x, y).
  Eigen::Vector2d apply(const Eigen::Vector2d& xy) const
  {
    const double x = xy.x(), y = xy.y(), r2 = x * x + y * y;
    const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
    return { x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x),
             y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y };
  }
};

struct PinholeCamera
{
  int width = 640;      ///< px
  int height = 480;     ///< px
  double fx = 835.235;  ///< px
  double fy = 835.235;  ///< px
  double cx = 320.0;    ///< px, principal point (pixel-centre convention above)
  double cy = 240.0;    ///< px
  /// Lens distortion of the rendered image (published in CameraInfo D). The renderer applies it to
  /// the projected outline of the plates (the geometry the tracker measures); docs/sensing.md.
  LensDistortion distortion;

  /// Throws std::invalid_argument naming the field, its value and the allowed range.
  void validate() const;

  /// Projects a point given in the optical frame (requires z > 0) to (u, v) in px.
  Eigen::Vector2d project(const Eigen::Vector3d& p_optical) const
  {
    return { fx * p_optical.x() / p_optical.z() + cx, fy * p_optical.y() / p_optical.z() + cy };
  }
  /// Where the ideal (pinhole) pixel (u, v) lands in the distorted image (itself when distortion.none()).
  Eigen::Vector2d distortPixel(const Eigen::Vector2d& ideal) const
  {
    if (distortion.none())
      return ideal;
    const Eigen::Vector2d d = distortion.apply({ (ideal.x() - cx) / fx, (ideal.y() - cy) / fy });
    return { fx * d.x() + cx, fy * d.y() + cy };
  }
  /// The ray through (u, v), scaled so that its z component is 1 (so a distance along it is a depth).
  Eigen::Vector3d ray(double u, double v) const { return { (u - cx) / fx, (v - cy) / fy, 1.0 }; }

  /// One-line description for logs: "640x480 fx=835.235 fy=835.235 cx=320 cy=240".
  std::string describe() const;
};

}  // namespace convoy_sim
