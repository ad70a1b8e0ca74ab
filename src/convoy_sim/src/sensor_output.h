// The camera sensor (private to convoy_sim_render): turns scene radiance into the published
// rgba8 bytes, value * gain + sigma * n rounded and clamped to 0..255, alpha 255, with n the
// counter-based N(0, 1) noise of counter_noise.h (a function of seed, frame, row and column only).
//
// This is the stage where sensor-side effects (auto-exposure, sensor noise models, compression)
// belong; optical effects (blur, distortion, motion blur) act on the radiance before it.
#pragma once

#include "radiance_layer.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace convoy_sim
{
namespace detail
{
class SensorOutput
{
public:
  explicit SensorOutput(int width);

  /// Sets the frame's gain and noise (noise_std grey levels, keyed by seed and frame_index).
  void begin(double gain, double noise_std, std::uint64_t seed, std::uint64_t frame_index);
  /// Writes pixels [a, e) of row v, radiance planes r, g, b indexed by column, into `out_row`
  /// (the output's row v).
  void exposeSpan(int v, const float* r, const float* g, const float* b, int a, int e, std::uint8_t* out_row);
  /// Writes the frame whose radiance is `front` inside `front_rect` and `back` elsewhere (both
  /// sized for the image) into `data` (row v at data + v * step).
  void expose(const RadianceLayer& back, const RadianceLayer& front, const PixelRect& front_rect, double gain,
              double noise_std, std::uint64_t seed, std::uint64_t frame_index, std::uint8_t* data, std::size_t step);

private:
  float gain_ = 1.f, sigma_ = 0.f;
  std::uint64_t frame_key_ = 0;
  std::vector<float> noise_r_, noise_g_, noise_b_;  ///< sigma * n of the current row
  std::vector<float> scaled_table_;                 ///< sigma * gaussTable() for sigma = table_sigma_
  float table_sigma_ = -1.f;
};

}  // namespace detail
}  // namespace convoy_sim
