#include "convoy_tracking/image_view.h"

#include <cstring>
#include <sstream>

namespace convoy_tracking
{
unsigned ImageView::bytesPerPixel(const std::string& e)
{
  if (e == "rgba8" || e == "bgra8")
    return 4;
  if (e == "rgb8" || e == "bgr8")
    return 3;
  if (e == "mono8" || e == "8UC1")
    return 1;
  return 0;
}

bool ImageView::set(const std::uint8_t* data, std::size_t data_size, unsigned width, unsigned height,
                    std::size_t step, const std::string& encoding)
{
  zero_copy_ = false;
  error_.clear();
  std::ostringstream err;
  const unsigned bpp = bytesPerPixel(encoding);
  if (width == 0 || height == 0 || data == nullptr || data_size == 0)
    err << "empty image (" << width << "x" << height << ", " << data_size << " bytes)";
  else if (bpp == 0)
    err << "unknown encoding '" << encoding << "' (known: rgba8, bgra8, rgb8, bgr8, mono8)";
  else if (step < static_cast<std::size_t>(width) * bpp)
    err << "row step " << step << " is smaller than width * bytes per pixel = " << width * bpp << " (" << encoding
        << ")";
  else if (step > data_size / height || data_size < step * height)  // (step * height wrapped around: fuzz_image_view)
    err << "buffer of " << data_size << " bytes is shorter than step * height = " << step << " * " << height;
  if (!err.str().empty())
  {
    error_ = err.str();
    // an empty view: vpImage::destroy() frees the rows but keeps the old width and height, so a
    // rejected frame after a good one left a "640x480" view without pixels (found by fuzz_image_view).
    // (Not `image_ = vpImage<vpRGBa>()`: ViSP 3.5's swap leaves the ownership flag behind, and the
    // temporary would delete[] the buffer it never owned.)
    image_.destroy();
    image_.init(nullptr, 0, 0, false);
    return false;
  }
  if (encoding == "rgba8" && step == static_cast<std::size_t>(width) * 4)
  {
    // Zero copy: vpRGBa is four unsigned chars R, G, B, A, exactly rgba8's layout. ViSP's
    // interface takes a non-const pointer but the view is only ever read.
    image_.init(reinterpret_cast<vpRGBa*>(const_cast<std::uint8_t*>(data)), height, width, false);
    zero_copy_ = true;
    return true;
  }
  if (storage_.getWidth() != width || storage_.getHeight() != height)
    storage_.resize(height, width);
  for (unsigned y = 0; y < height; ++y)
  {
    const std::uint8_t* src = data + y * step;
    vpRGBa* dst = storage_[y];
    if (encoding == "rgba8")
      std::memcpy(static_cast<void*>(dst), src, width * 4);
    else if (encoding == "bgra8")
      for (unsigned x = 0; x < width; ++x, src += 4)
        dst[x] = vpRGBa(src[2], src[1], src[0], src[3]);
    else if (encoding == "rgb8")
      for (unsigned x = 0; x < width; ++x, src += 3)
        dst[x] = vpRGBa(src[0], src[1], src[2], 255);
    else if (encoding == "bgr8")
      for (unsigned x = 0; x < width; ++x, src += 3)
        dst[x] = vpRGBa(src[2], src[1], src[0], 255);
    else  // mono8
      for (unsigned x = 0; x < width; ++x)
        dst[x] = vpRGBa(src[x], src[x], src[x], 255);
  }
  image_.init(storage_.bitmap, height, width, false);
  return true;
}

}  // namespace convoy_tracking
