// A read-only view of an image buffer (a ROS sensor_msgs/Image's data, a ViSP image, a file, ...)
// in the layout it arrived in. ROS-free. Nothing is ever converted or copied: the snake reads the
// few pixels it needs through a per-layout pixel reader (pixel_access.h) straight from the buffer.
//
// Layouts (sensor_msgs/image_encodings names): rgba8, bgra8, rgb8, bgr8, mono8 (8UC1), yuv422 (UYVY:
// U Y0 V Y1 per pixel pair, what sensor_msgs calls yuv422) and yuv422_yuy2 (YUYV: Y0 U Y1 V).
// Any row step >= width * bytes per pixel is read in place (padded rows cost nothing).
// Where the layout is a ViSP image type, the view also is one, wrapping the buffer without a copy
// (vpImage(ptr, h, w, false)): rgba8 / bgra8 with step = 4 w -> vpImage<vpRGBa> (for bgra8 the reader
// swaps R and B), mono8 with step = w -> vpImage<unsigned char>. rgb8 / bgr8 / yuv422 / padded rows
// have no vpImage pixel type, so they are read through a row pointer and the step.
// Rejected with a message naming the problem: empty image, unknown encoding (bayer: debayer first),
// step < width * bytes per pixel, a buffer shorter than step * (height - 1) + width * bpp, yuv422
// with an odd width.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

namespace convoy_tracking
{
enum class PixelFormat : std::uint8_t
{
  Rgba8,
  Bgra8,
  Rgb8,
  Bgr8,
  Mono8,
  Uyvy,  ///< "yuv422"
  Yuyv   ///< "yuv422_yuy2"
};

class ImageView
{
public:
  ImageView() = default;
  ImageView(const ImageView&) = delete;
  ImageView& operator=(const ImageView&) = delete;

  /// Sets up the view of `data` (not written to, not owned: it must outlive the view's use).
  /// Returns false and fills error() when the image cannot be used (the view is then empty).
  bool set(const std::uint8_t* data, std::size_t data_size, unsigned width, unsigned height, std::size_t step,
           const std::string& encoding);
  /// A view of a ViSP image (rgba8 / mono8 layout; no copy).
  bool set(const vpImage<vpRGBa>& image);
  bool set(const vpImage<unsigned char>& image);

  bool valid() const { return data_ != nullptr; }
  PixelFormat format() const { return format_; }
  const std::string& encoding() const { return encoding_; }
  const std::uint8_t* data() const { return data_; }
  std::size_t step() const { return step_; }
  unsigned width() const { return width_; }
  unsigned height() const { return height_; }
  /// The vpImage<vpRGBa> wrapping the buffer (rgba8 / bgra8 with step = 4 w), else nullptr.
  /// For bgra8 its R and B fields hold blue and red.
  const vpImage<vpRGBa>* rgbaImage() const { return rgba_.bitmap != nullptr ? &rgba_ : nullptr; }
  /// The vpImage<unsigned char> wrapping the buffer (mono8 with step = w), else nullptr.
  const vpImage<unsigned char>* monoImage() const { return mono_.bitmap != nullptr ? &mono_ : nullptr; }
  /// The snake reads the caller's buffer itself (always true for a valid view: there is no copy path).
  bool zeroCopy() const { return valid(); }
  /// Address of the first pixel the snake reads (equals `data`).
  const void* pixelAddress() const { return data_; }
  /// How the pixels are read, for diagnostics: e.g. "vpImage<vpRGBa> on the buffer" or
  /// "bgr8 rows in place (step 1984 B)".
  std::string describe() const;
  const std::string& error() const { return error_; }

  /// R, G, B (0..255) of pixel (x, y), inside the image (a convenience for tests and one-off reads;
  /// the snake uses the per-layout readers of pixel_access.h).
  void rgbAt(unsigned x, unsigned y, double rgb[3]) const;

  /// Bytes per pixel of an encoding this view understands, 0 if unknown.
  static unsigned bytesPerPixel(const std::string& encoding);
  /// The layout of an encoding name; false if unknown.
  static bool parseEncoding(const std::string& encoding, PixelFormat* format);

private:
  void clear();
  bool wrap(const std::uint8_t* data, unsigned width, unsigned height, std::size_t step, PixelFormat format,
            const std::string& encoding);

  const std::uint8_t* data_ = nullptr;
  std::size_t step_ = 0;
  unsigned width_ = 0, height_ = 0;
  PixelFormat format_ = PixelFormat::Rgba8;
  std::string encoding_;
  vpImage<vpRGBa> rgba_;         // wraps data_ (no ownership) when the layout is one
  vpImage<unsigned char> mono_;  // same for mono8
  std::string error_;
};

}  // namespace convoy_tracking
