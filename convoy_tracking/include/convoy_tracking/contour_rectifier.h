// Lens distortion out of the snake's measurement (docs/sensing.md): the contour's points are
// undistorted through the camera's CameraInfo with image_geometry (PinholeCameraModel::rectifyPoint),
// not the image, and the moments are taken of the rectified contour. So the interface's pinhole
// maths (bearing from fx and cx, depth from gamma / b) hold for a camera with a plumb_bob D.
//
// Rectified points are in the pixels of the CameraInfo's P (= K for a monocular camera without a
// rectification), which is what image_geometry's fx() / cx() give the interface.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <image_geometry/pinhole_camera_model.h>
#include <sensor_msgs/CameraInfo.h>

#include "convoy_tracking/moments.h"

namespace convoy_tracking
{
class ContourRectifier
{
public:
  /// Takes the camera's model. Without distortion (D empty or all zero) or from an unusable CameraInfo
  /// the rectifier is inactive (the contour is used as it is); *error says why it is unusable.
  void setCameraInfo(const sensor_msgs::CameraInfo& info, std::string* error = nullptr);
  /// The last CameraInfo has a distortion to take out.
  bool active() const { return active_; }
  /// Each point of `contour` (raw image pixels) rectified; the input itself when inactive.
  std::vector<Eigen::Vector2d> rectify(const std::vector<Eigen::Vector2d>& contour) const;
  /// computeMoments() of the rectified contour.
  ContourMoments moments(const std::vector<Eigen::Vector2d>& contour) const { return computeMoments(rectify(contour)); }

private:
  image_geometry::PinholeCameraModel model_;
  bool active_ = false;
};

}  // namespace convoy_tracking
