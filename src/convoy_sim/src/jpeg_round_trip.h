// Compression artefacts (private to convoy_sim_render): a frame JPEG-compressed and decompressed in
// place with libjpeg (baseline, 4:2:0 chroma, the integer DCT: the same bytes on every run), as a
// camera or a driver that sends JPEG/MJPG would deliver it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace convoy_sim
{
namespace detail
{
class JpegRoundTrip
{
public:
  /// Replaces the rgba8 frame (row r at data + r * step) with its JPEG at `quality` (1..100),
  /// decoded. Alpha stays 255. Throws std::runtime_error if libjpeg fails.
  void apply(std::uint8_t* data, int width, int height, std::size_t step, int quality);

private:
  std::vector<unsigned char> compressed_;
  // members, not locals: libjpeg reports errors by longjmp
  unsigned char* buffer_ = nullptr;
  unsigned long size_ = 0;
};

}  // namespace detail
}  // namespace convoy_sim
