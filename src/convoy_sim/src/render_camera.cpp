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
}

std::string PinholeCamera::describe() const
{
  std::ostringstream os;
  os << width << "x" << height << " fx=" << fx << " fy=" << fy << " cx=" << cx << " cy=" << cy;
  return os.str();
}

}  // namespace convoy_sim
