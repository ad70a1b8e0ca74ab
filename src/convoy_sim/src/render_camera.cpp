#include <convoy_sim/render_camera.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace convoy_sim
{
namespace
{
void require(bool ok, const char* field, double value, const char* range)
{
  if (!ok)
  {
    std::ostringstream os;
    os << "camera." << field << ": must be " << range << ", got " << value;
    throw std::invalid_argument(os.str());
  }
}
}  // namespace

void PinholeCamera::validate() const
{
  require(width >= 1 && width <= 8192, "width", width, "in [1, 8192] px");
  require(height >= 1 && height <= 8192, "height", height, "in [1, 8192] px");
  require(std::isfinite(fx) && fx > 0.0, "fx", fx, "finite and > 0 px");
  require(std::isfinite(fy) && fy > 0.0, "fy", fy, "finite and > 0 px");
  require(std::isfinite(cx), "cx", cx, "finite px");
  require(std::isfinite(cy), "cy", cy, "finite px");
  // a lens far outside what a camera has is a typo, and a radial factor that turns over inside the
  // image would fold it: keep every coefficient moderate
  require(std::isfinite(distortion.k1) && std::fabs(distortion.k1) <= 1.0, "distortion.k1", distortion.k1,
          "in [-1, 1]");
  require(std::isfinite(distortion.k2) && std::fabs(distortion.k2) <= 1.0, "distortion.k2", distortion.k2,
          "in [-1, 1]");
  require(std::isfinite(distortion.p1) && std::fabs(distortion.p1) <= 0.1, "distortion.p1", distortion.p1,
          "in [-0.1, 0.1]");
  require(std::isfinite(distortion.p2) && std::fabs(distortion.p2) <= 0.1, "distortion.p2", distortion.p2,
          "in [-0.1, 0.1]");
  require(std::isfinite(distortion.k3) && std::fabs(distortion.k3) <= 1.0, "distortion.k3", distortion.k3,
          "in [-1, 1]");
}

std::string PinholeCamera::describe() const
{
  std::ostringstream os;
  os << width << "x" << height << " fx=" << fx << " fy=" << fy << " cx=" << cx << " cy=" << cy;
  return os.str();
}

}  // namespace convoy_sim
