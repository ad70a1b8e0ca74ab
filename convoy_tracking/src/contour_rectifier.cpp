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
  // image_geometry takes any model name silently (and then does not undistort): only the two OpenCV
  // polynomial models vehicle_sim and real drivers publish
  const bool plumb_bob = info.distortion_model == "plumb_bob" && info.D.size() == 5;
  const bool rational = info.distortion_model == "rational_polynomial" && info.D.size() == 8;
  if (!plumb_bob && !rational)
  {
    if (error)
      *error = "distortion_model '" + info.distortion_model + "' with " + std::to_string(info.D.size()) +
               " coefficients: expected plumb_bob (5) or rational_polynomial (8)";
    return;
  }
  if (!(info.K[0] > 0.0) || !(info.K[4] > 0.0))
  {
    if (error)
      *error = "K has no positive focal length";
    return;
  }
  try
  {
    // fromCameraInfo's return value says whether the model changed (not whether it is valid); it
    // throws on a CameraInfo it cannot use
    model_.fromCameraInfo(info);
    active_ = model_.initialized();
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
