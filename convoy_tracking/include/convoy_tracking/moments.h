// Moments of a closed polygon by Green's theorem (thesis Eq 3.5-3.9). ROS-free.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace convoy_tracking
{
/// Area moments of the region enclosed by a closed contour (pixels; image axes x right, y down).
struct ContourMoments
{
  double m00 = 0.0;  ///< area A, px^2 (always >= 0, whatever the orientation of the contour)
  double m10 = 0.0;  ///< first moments, px^3
  double m01 = 0.0;
  double m20 = 0.0;  ///< raw second moments, px^4 (about the image origin)
  double m11 = 0.0;
  double m02 = 0.0;
  double xc = 0.0;  ///< centroid (Eq 3.7), px
  double yc = 0.0;
  double mu20 = 0.0;  ///< central second moments (the inertia matrix of Eq 3.8), px^4
  double mu11 = 0.0;
  double mu02 = 0.0;
  double i1 = 0.0;  ///< principal inertias I1 >= I2, px^4
  double i2 = 0.0;
  double l = 0.0;            ///< sqrt(3 I1 / A) (Eq 3.9a), px: half the long side of a rectangle
  double h = 0.0;            ///< sqrt(3 I2 / A) (Eq 3.9b), px: half the short side of a rectangle
  double phi = 0.0;          ///< principal angle of the major axis from +x towards +y, rad, in (-pi/2, pi/2]
  double signed_area = 0.0;  ///< shoelace area of the contour as given (its sign tells the orientation)
  bool valid = false;        ///< false for fewer than 3 points, zero area or non-finite input
};

/// Green's theorem over the polygon p[0], p[1], ..., p[n-1], p[0]. A reversed contour gives the
/// same result (the sign of every moment is taken from the signed area).
ContourMoments computeMoments(const std::vector<Eigen::Vector2d>& contour);

/// Shoelace signed area in the given coordinates (positive when x->y turns counter-clockwise in
/// the maths sense, which in an image with y down looks clockwise on screen).
double signedArea(const std::vector<Eigen::Vector2d>& contour);

}  // namespace convoy_tracking
