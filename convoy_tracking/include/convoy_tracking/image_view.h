// A vpImage<vpRGBa> view of an image buffer (a ROS sensor_msgs/Image's data, a file, ...). ROS-free.
//
// rgba8 with step == 4 * width: the view wraps the caller's buffer (vpImage(ptr, h, w, false)):
//   no copy, no ownership; the buffer must outlive the view and is never written.
// rgba8 with a padded step (step > 4 * width): one row-by-row copy into the view's own buffer
//   (cost: width * height * 4 bytes of memcpy, ~0.1 ms at 640x480).
// rgb8 / bgr8 / mono8 (and bgra8): one conversion pass into the view's own RGBa buffer (the snake
//   reads RGBa only; ~0.5 ms at 640x480). Honours the step.
// Rejected with a clear message: empty image, unknown encoding, step < width * bytes per pixel,
//   buffer shorter than step * height.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

namespace convoy_tracking
{
class ImageView
{
public:
  ImageView() = default;
  ImageView(const ImageView&) = delete;
  ImageView& operator=(const ImageView&) = delete;

  /// Sets up the view. Returns false and fills error() when the image cannot be used
  /// (the view is then empty). `data` is not written to.
  bool set(const std::uint8_t* data, std::size_t data_size, unsigned width, unsigned height, std::size_t step,
           const std::string& encoding);

  const vpImage<vpRGBa>& image() const { return image_; }
  /// True when the last set() wrapped the caller's buffer without copying.
  bool zeroCopy() const { return zero_copy_; }
  /// Address of the first pixel of the view (equals `data` when zeroCopy()).
  const void* pixelAddress() const { return image_.bitmap; }
  const std::string& error() const { return error_; }
  /// Bytes per pixel of an encoding this view understands, 0 if unknown.
  static unsigned bytesPerPixel(const std::string& encoding);

private:
  vpImage<vpRGBa> image_;
  vpImage<vpRGBa> storage_;  // owned buffer for conversions and padded rows
  bool zero_copy_ = false;
  std::string error_;
};

}  // namespace convoy_tracking
