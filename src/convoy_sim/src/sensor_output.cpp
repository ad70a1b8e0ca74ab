#include "sensor_output.h"

#include "counter_noise.h"

#include <algorithm>
#include <cstring>

namespace convoy_sim
{
namespace detail
{
namespace
{
/// round(clamp(x, 0, 255)) for x >= 0 halves up: the reference's clampRound.
inline std::uint32_t quantise(float x)
{
  return static_cast<std::uint32_t>(static_cast<std::int32_t>(std::min(255.f, std::max(0.f, x)) + 0.5f));
}

/// Pixels [a, b) of one row: planes at r, g, b (indexed by column), optional noise rows.
void writeSpan(const float* r, const float* g, const float* b, const float* nr, const float* ng, const float* nb,
               float gain, int a, int e, std::uint8_t* out)
{
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
  // one 32-bit store per pixel: R, G, B, A in memory order
  if (nr)
    for (int u = a; u < e; ++u)
    {
      const std::uint32_t px = quantise(r[u] * gain + nr[u]) | quantise(g[u] * gain + ng[u]) << 8 |
                               quantise(b[u] * gain + nb[u]) << 16 | 0xFF000000u;
      std::memcpy(out + 4 * u, &px, 4);
    }
  else
    for (int u = a; u < e; ++u)
    {
      const std::uint32_t px = quantise(r[u] * gain) | quantise(g[u] * gain) << 8 | quantise(b[u] * gain) << 16 | 0xFF000000u;
      std::memcpy(out + 4 * u, &px, 4);
    }
#else
  for (int u = a; u < e; ++u)
  {
    out[4 * u] = static_cast<std::uint8_t>(quantise(r[u] * gain + (nr ? nr[u] : 0.f)));
    out[4 * u + 1] = static_cast<std::uint8_t>(quantise(g[u] * gain + (ng ? ng[u] : 0.f)));
    out[4 * u + 2] = static_cast<std::uint8_t>(quantise(b[u] * gain + (nb ? nb[u] : 0.f)));
    out[4 * u + 3] = 255;
  }
#endif
}
}  // namespace

SensorOutput::SensorOutput(int width) : noise_r_(width), noise_g_(width), noise_b_(width)
{
  gaussTable();  // build the table now, not in the first frame
}

void SensorOutput::expose(const RadianceLayer& back, const RadianceLayer& front, const PixelRect& fr, double gain_d,
                          double noise_std, std::uint64_t seed, std::uint64_t frame_index, std::uint8_t* data,
                          std::size_t step)
{
  const int W = back.width, H = back.height;
  const float gain = static_cast<float>(gain_d);
  const float sigma = static_cast<float>(noise_std);
  const bool noisy = sigma > 0.f;
  const float* table = gaussTable();
  const std::uint64_t frame_key = noiseFrameKey(seed, frame_index);
  float* nr = noisy ? noise_r_.data() : nullptr;
  float* ng = noisy ? noise_g_.data() : nullptr;
  float* nb = noisy ? noise_b_.data() : nullptr;
  for (int v = 0; v < H; ++v)
  {
    if (noisy)
    {
      const std::uint64_t row_key = noiseRowKey(frame_key, v);
      for (int u = 0; u < W; ++u)
      {
        const std::uint64_t bits = noisePixelBits(row_key, u);
        nr[u] = sigma * table[bits & 0xFFFFu];
        ng[u] = sigma * table[(bits >> 16) & 0xFFFFu];
        nb[u] = sigma * table[(bits >> 32) & 0xFFFFu];
      }
    }
    std::uint8_t* out = data + static_cast<std::size_t>(v) * step;
    const std::size_t row = static_cast<std::size_t>(v) * W;
    auto span = [&](const RadianceLayer& L, int a, int e) {
      writeSpan(L.r.data() + row, L.g.data() + row, L.b.data() + row, nr, ng, nb, gain, a, e, out);
    };
    if (fr.empty() || v < fr.v0 || v > fr.v1)
      span(back, 0, W);
    else
    {
      span(back, 0, fr.u0);
      span(front, fr.u0, fr.u1 + 1);
      span(back, fr.u1 + 1, W);
    }
  }
}

}  // namespace detail
}  // namespace convoy_sim
