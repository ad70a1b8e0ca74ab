// The camera sensor (private to convoy_sim_render): turns scene radiance into the published
// rgba8 bytes, value * gain + sigma * n rounded and clamped to 0..255, alpha 255, with n the
// counter-based N(0, 1) noise of counter_noise.h (a function of seed, frame, row and column only).
//
// This is the stage where sensor-side effects (auto-exposure, sensor noise models, compression)
// belong; optical effects (blur, distortion, motion blur) act on the radiance before it.
//
// With SensorEffects (beginEffects), per pixel and channel c: S = value * gain * white_balance[c],
// then S + n sqrt((analog_gain noise_std)^2 + analog_gain shot_noise max(S, 0)) with the same n,
// then the analog low-pass along the row (whole rows only), then the same rounding and clamping.
// It also meters the mean S of each channel over every 4th pixel of every 4th row.
#pragma once

#include "image_filters.h"
#include "radiance_layer.h"

#include <convoy_sim/render_types.h>

#include <array>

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

  /// Sets the frame's gain and noise (noise_std grey levels, keyed by seed and frame_index): the
  /// ideal sensor of the first renderer.
  void begin(double gain, double noise_std, std::uint64_t seed, std::uint64_t frame_index);
  /// The same with the imperfect sensor of `effects` (see above).
  void beginEffects(const SensorEffects& effects, double gain, double noise_std, std::uint64_t seed,
                    std::uint64_t frame_index);
  /// Mean S per channel of what was exposed since begin / beginEffects (0 without effects).
  std::array<double, 3> meteredMean() const;
  /// Writes pixels [a, e) of row v, radiance planes r, g, b indexed by column, into `out_row`
  /// (the output's row v). With an analog low-pass, only whole rows (a = 0, e = width).
  void exposeSpan(int v, const float* r, const float* g, const float* b, int a, int e, std::uint8_t* out_row);
  /// Writes the frame whose radiance is `front` inside `front_rect` and `back` elsewhere (both
  /// sized for the image) into `data` (row v at data + v * step).
  void expose(const RadianceLayer& back, const RadianceLayer& front, const PixelRect& front_rect, double gain,
              double noise_std, std::uint64_t seed, std::uint64_t frame_index, std::uint8_t* data, std::size_t step);
  /// The same with the gain, noise and effects of the last begin / beginEffects.
  void exposeLayers(const RadianceLayer& back, const RadianceLayer& front, const PixelRect& front_rect,
                    std::uint8_t* data, std::size_t step);

private:
  void exposeSpanEffects(int v, const float* r, const float* g, const float* b, int a, int e, std::uint8_t* out);

  bool effects_ = false;
  float channel_gain_[3] = { 1.f, 1.f, 1.f };
  float read_var_ = 0.f, shot_k_ = 0.f;
  CachedKernel analog_cache_;
  const Kernel* analog_ = nullptr;
  double meter_sum_[3] = { 0.0, 0.0, 0.0 };
  long meter_count_ = 0;
  std::vector<float> sig_r_, sig_g_, sig_b_, tmp_;  ///< one row of S (+ noise) per channel, filter scratch
  float gain_ = 1.f, sigma_ = 0.f;
  std::uint64_t frame_key_ = 0;
  std::vector<float> noise_r_, noise_g_, noise_b_;  ///< sigma * n of the current row
  std::vector<float> scaled_table_;                 ///< sigma * gaussTable() for sigma = table_sigma_
  float table_sigma_ = -1.f;
};

}  // namespace detail
}  // namespace convoy_sim
