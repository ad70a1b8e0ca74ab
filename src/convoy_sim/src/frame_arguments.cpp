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
  for (const auto& e : in.exposure)
  {
    checkFinite(e.T_world_camera, "exposure[].T_world_camera");
    if (in.plate_present)
      checkFinite(e.T_world_plate, "exposure[].T_world_plate");
    for (const auto& T : e.other_plates_in_world)
      checkFinite(T, "exposure[].other_plates_in_world");
    for (const auto& b : e.vehicle_boxes)
      b.validate();
  }
  if (in.exposure.size() > kMaxExposureSamples)
    throw std::invalid_argument("render: at most " + std::to_string(kMaxExposureSamples) + " exposure samples, got " +
                                std::to_string(in.exposure.size()));
  const SensorEffects& s = in.sensor;
  auto check = [](bool ok, const char* what, double v) {
    if (!ok)
      throw std::invalid_argument(std::string("render: sensor.") + what + ", got " + std::to_string(v));
  };
  check(std::isfinite(s.analog_gain) && s.analog_gain >= 0.0, "analog_gain must be finite and >= 0", s.analog_gain);
  check(std::isfinite(s.shot_noise) && s.shot_noise >= 0.0, "shot_noise must be finite and >= 0", s.shot_noise);
  for (double w : s.white_balance)
    check(std::isfinite(w) && w > 0.0 && w <= 10.0, "white_balance must be in (0, 10]", w);
  check(std::isfinite(s.defocus_px) && s.defocus_px >= 0.0 && s.defocus_px <= kMaxBlurSigmaPx,
        "defocus_px must be in [0, 8] px", s.defocus_px);
  check(
      std::isfinite(s.analog_bandwidth_px) && s.analog_bandwidth_px >= 0.0 && s.analog_bandwidth_px <= kMaxBlurSigmaPx,
      "analog_bandwidth_px must be in [0, 8] px", s.analog_bandwidth_px);
  check(s.jpeg_quality >= 0 && s.jpeg_quality <= 100, "jpeg_quality must be in [0, 100]", s.jpeg_quality);
}

}  // namespace convoy_sim
