// Counter-based random numbers for the renderers (private to convoy_sim_render): the splitmix64
// finaliser as a hash of integer coordinates, and the sensor noise keyed by (seed, frame, row,
// column), so that the noise of a frame depends only on the seed and the frame index.
#pragma once

#include <cstdint>

namespace convoy_sim
{
namespace detail
{
/// splitmix64's finaliser: a bijective 64-bit mix.
inline std::uint64_t mix64(std::uint64_t z)
{
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// 65536 standard-normal quantiles, entry i = Phi^-1((i + 0.5) / 65536): 16 bits of a draw give
/// an N(0, 1) sample (exact in distribution to 16-bit resolution). Built on first use.
const float* gaussTable();

/// Key of one frame's noise.
inline std::uint64_t noiseFrameKey(std::uint64_t seed, std::uint64_t frame_index)
{
  return mix64(seed * 0x9E3779B97F4A7C15ull + 0x1234567ull) ^ mix64(frame_index + 0x5851F42D4C957F2Dull);
}
/// Key of row v of a frame.
inline std::uint64_t noiseRowKey(std::uint64_t frame_key, int v)
{
  return mix64(frame_key ^ (static_cast<std::uint64_t>(v) * 0xD1B54A32D192ED03ull));
}
/// 64 random bits for pixel u of a row: bits 0-15, 16-31, 32-47 index gaussTable() for R, G, B.
inline std::uint64_t noisePixelBits(std::uint64_t row_key, int u)
{
  return mix64(row_key + static_cast<std::uint64_t>(u) * 0x9E3779B97F4A7C15ull);
}

}  // namespace detail
}  // namespace convoy_sim
