#include "convoy_tracking/image_encode.h"

#include <algorithm>
#include <cmath>

#include "convoy_tracking/image_view.h"
#include "convoy_tracking/pixel_access.h"

namespace convoy_tracking
{
namespace
{
std::uint8_t clamp8(double v)
{
  return static_cast<std::uint8_t>(std::lround(std::min(255.0, std::max(0.0, v))));
}

void rgbToYuv(const std::uint8_t* p, double* y, double* u, double* v)
{
  *y = 16.0 + 0.257 * p[0] + 0.504 * p[1] + 0.098 * p[2];
  *u = 128.0 - 0.148 * p[0] - 0.291 * p[1] + 0.439 * p[2];
  *v = 128.0 + 0.439 * p[0] - 0.368 * p[1] - 0.071 * p[2];
}
}  // namespace

std::vector<std::uint8_t> encodeRgba8(const std::uint8_t* rgba, unsigned w, unsigned h, std::size_t rgba_step,
                                      const std::string& encoding, std::size_t padding, std::size_t* step,
                                      std::string* error)
{
  PixelFormat f;
  if (!ImageView::parseEncoding(encoding, &f) || ((f == PixelFormat::Uyvy || f == PixelFormat::Yuyv) && w % 2))
  {
    if (error)
      *error = "cannot encode " + std::to_string(w) + " px wide rows as '" + encoding + "'";
    return {};
  }
  *step = static_cast<std::size_t>(w) * pixels::bytesPerPixel(f) + padding;
  std::vector<std::uint8_t> out(*step * h, 0);
  for (unsigned y = 0; y < h; ++y)
  {
    const std::uint8_t* s = rgba + y * rgba_step;
    std::uint8_t* d = out.data() + y * *step;
    for (unsigned x = 0; x < w; ++x, s += 4)
      switch (f)
      {
        case PixelFormat::Rgba8:
          std::copy(s, s + 4, d + 4 * x);
          break;
        case PixelFormat::Bgra8:
          d[4 * x] = s[2];
          d[4 * x + 1] = s[1];
          d[4 * x + 2] = s[0];
          d[4 * x + 3] = s[3];
          break;
        case PixelFormat::Rgb8:
        case PixelFormat::Bgr8:
        {
          const bool bgr = f == PixelFormat::Bgr8;
          d[3 * x] = s[bgr ? 2 : 0];
          d[3 * x + 1] = s[1];
          d[3 * x + 2] = s[bgr ? 0 : 2];
          break;
        }
        case PixelFormat::Mono8:
          d[x] = static_cast<std::uint8_t>((s[0] + s[1] + s[2]) / 3);
          break;
        case PixelFormat::Uyvy:
        case PixelFormat::Yuyv:
        {
          const bool uyvy = f == PixelFormat::Uyvy;
          double yy, u, v;
          rgbToYuv(s, &yy, &u, &v);
          d[2 * x + (uyvy ? 1 : 0)] = clamp8(yy);
          if (x % 2 == 0)
          {
            double y2, u2, v2;
            rgbToYuv(s + 4, &y2, &u2, &v2);  // the pair's second pixel (w is even)
            d[2 * x + (uyvy ? 0 : 1)] = clamp8(0.5 * (u + u2));
            d[2 * x + (uyvy ? 2 : 3)] = clamp8(0.5 * (v + v2));
          }
          break;
        }
      }
  }
  return out;
}

}  // namespace convoy_tracking
