#include "convoy_tracking/contour_rectifier.h"

#include <exception>
#include <string>

namespace convoy_tracking
{
void ContourRectifier::setCameraInfo(const sensor_msgs::CameraInfo& info, std::string* error)
{
  active_ = false;
  bool distorted = false;
  for (double d : info.D)
    distorted = distorted || d != 0.0;
  if (!distorted)
    return;
  try
  {
    active_ = model_.fromCameraInfo(info);
    if (!active_ && error)
      *error = "image_geometry refused the CameraInfo";
  }
  catch (const std::exception& e)
  {
    if (error)
      *error = e.what();
  }
}

std::vector<Eigen::Vector2d> ContourRectifier::rectify(const std::vector<Eigen::Vector2d>& contour) const
{
  if (!active_)
    return contour;
  std::vector<Eigen::Vector2d> out;
  out.reserve(contour.size());
  for (const Eigen::Vector2d& p : contour)
  {
    const cv::Point2d r = model_.rectifyPoint(cv::Point2d(p.x(), p.y()));
    out.emplace_back(r.x, r.y);
  }
  return out;
}

}  // namespace convoy_tracking
