#include <convoy_sim/render_types.h>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace convoy_sim
{
namespace
{
void checkFinite(const Eigen::Isometry3d& T, const char* name)
{
  if (!T.matrix().allFinite())
    throw std::invalid_argument(std::string("render: ") + name + " is not finite");
}
}  // namespace

void checkFrameArguments(const PinholeCamera& camera, const FrameInput& in, const std::uint8_t* data, int width,
                         int height, std::size_t step)
{
  if (data == nullptr)
    throw std::invalid_argument("render: image buffer is null");
  if (width != camera.width || height != camera.height)
  {
    std::ostringstream os;
    os << "render: buffer is " << width << "x" << height << " but the camera is " << camera.width << "x"
       << camera.height;
    throw std::invalid_argument(os.str());
  }
  if (step < 4u * static_cast<std::size_t>(width))
  {
    std::ostringstream os;
    os << "render: step " << step << " is smaller than 4 * width = " << 4 * width << " bytes (rgba8)";
    throw std::invalid_argument(os.str());
  }
  checkFinite(in.T_world_camera, "T_world_camera");
  if (in.plate_present)
    checkFinite(in.T_world_plate, "T_world_plate");
  for (const auto& T : in.other_plates_in_world)
    checkFinite(T, "other_plates_in_world");
  if (!std::isfinite(in.gain) || in.gain < 0.0)
    throw std::invalid_argument("render: gain must be finite and >= 0, got " + std::to_string(in.gain));
  if (!std::isfinite(in.noise_std) || in.noise_std < 0.0)
    throw std::invalid_argument("render: noise_std must be finite and >= 0, got " + std::to_string(in.noise_std));
  for (const auto& b : in.vehicle_boxes)
    b.validate();
}

}  // namespace convoy_sim
