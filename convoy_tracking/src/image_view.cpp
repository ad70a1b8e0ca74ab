#include "convoy_tracking/image_view.h"

#include <sstream>

#include "convoy_tracking/pixel_access.h"

namespace convoy_tracking
{
bool ImageView::parseEncoding(const std::string& e, PixelFormat* f)
{
  if (e == "rgba8")
    *f = PixelFormat::Rgba8;
  else if (e == "bgra8")
    *f = PixelFormat::Bgra8;
  else if (e == "rgb8")
    *f = PixelFormat::Rgb8;
  else if (e == "bgr8")
    *f = PixelFormat::Bgr8;
  else if (e == "mono8" || e == "8UC1")
    *f = PixelFormat::Mono8;
  else if (e == "yuv422")
    *f = PixelFormat::Uyvy;
  else if (e == "yuv422_yuy2")
    *f = PixelFormat::Yuyv;
  else
    return false;
  return true;
}

unsigned ImageView::bytesPerPixel(const std::string& e)
{
  PixelFormat f;
  if (!parseEncoding(e, &f))
    return 0;
  return pixels::bytesPerPixel(f);
}

void ImageView::clear()
{
  data_ = nullptr;
  step_ = 0;
  width_ = height_ = 0;
  encoding_.clear();
  rgba_.destroy();  // no ownership: only the row table is freed
  mono_.destroy();
}

bool ImageView::set(const std::uint8_t* data, std::size_t data_size, unsigned width, unsigned height, std::size_t step,
                    const std::string& encoding)
{
  clear();
  error_.clear();
  std::ostringstream err;
  PixelFormat format = PixelFormat::Rgba8;
  const bool known = parseEncoding(encoding, &format);
  const std::size_t row_bytes = known ? static_cast<std::size_t>(width) * pixels::bytesPerPixel(format) : 0;
  if (width == 0 || height == 0 || data == nullptr || data_size == 0)
    err << "empty image (" << width << "x" << height << ", " << data_size << " bytes)";
  else if (!known)
  {
    err << "unknown encoding '" << encoding << "' (known: rgba8, bgra8, rgb8, bgr8, mono8, yuv422, yuv422_yuy2)";
    if (encoding.compare(0, 6, "bayer_") == 0)
      err << "; debayer it first (image_proc's debayer nodelet)";
  }
  else if (step < row_bytes)
    err << "row step " << step << " is smaller than width * bytes per pixel = " << row_bytes << " (" << encoding << ")";
  else if (data_size < row_bytes || (height > 1 && step > (data_size - row_bytes) / (height - 1)))
    // (not data_size < step * (height - 1) + row_bytes: the product wraps around size_t, found by fuzz_image_view)
    err << "buffer of " << data_size
        << " bytes is shorter than step * (height - 1) + width * bytes per pixel = " << step << " * " << height - 1
        << " + " << row_bytes;
  else if ((format == PixelFormat::Uyvy || format == PixelFormat::Yuyv) && width % 2 != 0)
    err << encoding << " needs an even width (pixel pairs share their chroma); width is " << width;
  if (!err.str().empty())
  {
    error_ = err.str();
    return false;
  }
  return wrap(data, width, height, step, format, encoding);
}

bool ImageView::set(const vpImage<vpRGBa>& image)
{
  return set(reinterpret_cast<const std::uint8_t*>(image.bitmap), static_cast<std::size_t>(image.getSize()) * 4,
             image.getWidth(), image.getHeight(), static_cast<std::size_t>(image.getWidth()) * 4, "rgba8");
}

bool ImageView::set(const vpImage<unsigned char>& image)
{
  return set(image.bitmap, image.getSize(), image.getWidth(), image.getHeight(), image.getWidth(), "mono8");
}

bool ImageView::wrap(const std::uint8_t* data, unsigned width, unsigned height, std::size_t step, PixelFormat format,
                     const std::string& encoding)
{
  data_ = data;
  width_ = width;
  height_ = height;
  step_ = step;
  format_ = format;
  encoding_ = encoding;
  // ViSP's init() takes a non-const pointer; the view is only ever read (no ownership: nothing freed)
  std::uint8_t* p = const_cast<std::uint8_t*>(data);
  if ((format == PixelFormat::Rgba8 || format == PixelFormat::Bgra8) && step == static_cast<std::size_t>(width) * 4)
    rgba_.init(reinterpret_cast<vpRGBa*>(p), height, width, false);  // vpRGBa: 4 unsigned chars R, G, B, A
  else if (format == PixelFormat::Mono8 && step == width)
    mono_.init(p, height, width, false);
  return true;
}

std::string ImageView::describe() const
{
  if (!valid())
    return "no image";
  std::ostringstream o;
  if (rgbaImage())
    o << "vpImage<vpRGBa> on the buffer (" << encoding_ << (format_ == PixelFormat::Bgra8 ? ", R/B swapped" : "")
      << ")";
  else if (monoImage())
    o << "vpImage<unsigned char> on the buffer (" << encoding_ << ")";
  else
    o << encoding_ << " rows in place (step " << step_ << " B)";
  return o.str();
}

void ImageView::rgbAt(unsigned x, unsigned y, double rgb[3]) const
{
  pixels::visit(*this, [&](const auto& px) { px.rgb(static_cast<int>(x), static_cast<int>(y), rgb); });
}

}  // namespace convoy_tracking
