// Per-layout pixel readers over an ImageView (ROS-free, header-only): how the snake reads the few
// pixels it needs straight from the received buffer, whatever its encoding.
//
// A reader is a small value type with
//   int width() const; int height() const;
//   void rgb(int x, int y, double out[3]) const;   // R, G, B in 0..255 of pixel (x, y) (inside the image)
// The snake's per-frame code is a template on the reader; visit() picks the reader once per frame
// (one switch per frame, none per pixel). Readers on ViSP types where the layout is one
// (vpImage<vpRGBa>, vpImage<unsigned char>), a row pointer and the step otherwise.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>

#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

#include "convoy_tracking/image_view.h"

namespace convoy_tracking
{
namespace pixels
{
inline unsigned bytesPerPixel(PixelFormat f)
{
  switch (f)
  {
    case PixelFormat::Rgba8:
    case PixelFormat::Bgra8:
      return 4;
    case PixelFormat::Rgb8:
    case PixelFormat::Bgr8:
      return 3;
    case PixelFormat::Mono8:
      return 1;
    case PixelFormat::Uyvy:
    case PixelFormat::Yuyv:
      return 2;
  }
  return 0;
}

/// ITU-R BT.601, video range (Y 16..235, U/V 16..240), as OpenCV's COLOR_YUV2RGB_UYVY / YUYV (and so
/// cv_bridge) decode yuv422: Y below 16 is black, the result clamped to 0..255.
inline void yuvToRgb(double y, double u, double v, double out[3])
{
  const double c = 1.164 * std::max(0.0, y - 16.0), d = u - 128.0, e = v - 128.0;
  out[0] = std::min(255.0, std::max(0.0, c + 1.596 * e));
  out[1] = std::min(255.0, std::max(0.0, c - 0.391 * d - 0.813 * e));
  out[2] = std::min(255.0, std::max(0.0, c + 2.018 * d));
}

/// rgba8 (kSwap = false) or bgra8 (kSwap = true) through the vpImage<vpRGBa> wrapping the buffer.
template <bool kSwap>
struct VispRgba
{
  const vpImage<vpRGBa>* image;
  int width() const { return static_cast<int>(image->getWidth()); }
  int height() const { return static_cast<int>(image->getHeight()); }
  void rgb(int x, int y, double out[3]) const
  {
    const vpRGBa& p = (*image)[y][x];
    out[0] = kSwap ? p.B : p.R;
    out[1] = p.G;
    out[2] = kSwap ? p.R : p.B;
  }
};

/// mono8 through the vpImage<unsigned char> wrapping the buffer.
struct VispMono
{
  const vpImage<unsigned char>* image;
  int width() const { return static_cast<int>(image->getWidth()); }
  int height() const { return static_cast<int>(image->getHeight()); }
  void rgb(int x, int y, double out[3]) const { out[0] = out[1] = out[2] = (*image)[y][x]; }
};

/// Interleaved 8-bit channels at byte offsets kR, kG, kB of a kBpp-byte pixel, any row step
/// (rgb8, bgr8, and rgba8 / bgra8 with padded rows).
template <int kR, int kG, int kB, int kBpp>
struct Interleaved
{
  const std::uint8_t* data;
  std::size_t step;
  int w, h;
  int width() const { return w; }
  int height() const { return h; }
  void rgb(int x, int y, double out[3]) const
  {
    const std::uint8_t* p = data + static_cast<std::size_t>(y) * step + static_cast<std::size_t>(x) * kBpp;
    out[0] = p[kR];
    out[1] = p[kG];
    out[2] = p[kB];
  }
};

/// mono8 with padded rows.
struct Mono
{
  const std::uint8_t* data;
  std::size_t step;
  int w, h;
  int width() const { return w; }
  int height() const { return h; }
  void rgb(int x, int y, double out[3]) const
  {
    out[0] = out[1] = out[2] = data[static_cast<std::size_t>(y) * step + x];
  }
};

/// yuv422: UYVY (kUyvy = true: U Y0 V Y1) or YUYV (false: Y0 U Y1 V); a pixel pair shares U and V.
template <bool kUyvy>
struct Yuv422
{
  const std::uint8_t* data;
  std::size_t step;
  int w, h;
  int width() const { return w; }
  int height() const { return h; }
  void rgb(int x, int y, double out[3]) const
  {
    const std::uint8_t* p = data + static_cast<std::size_t>(y) * step + static_cast<std::size_t>(x & ~1) * 2;
    const int odd = x & 1;
    if (kUyvy)
      yuvToRgb(p[1 + 2 * odd], p[0], p[2], out);
    else
      yuvToRgb(p[2 * odd], p[1], p[3], out);
  }
};

/// Calls f(reader) with the reader of the view's layout (the view must be valid) and returns its result.
template <class F>
auto visit(const ImageView& v, F&& f) -> decltype(f(VispRgba<false>{ nullptr }))
{
  const int w = static_cast<int>(v.width()), h = static_cast<int>(v.height());
  const std::uint8_t* d = v.data();
  const std::size_t s = v.step();
  switch (v.format())
  {
    case PixelFormat::Rgba8:
      if (v.rgbaImage())
        return f(VispRgba<false>{ v.rgbaImage() });
      return f(Interleaved<0, 1, 2, 4>{ d, s, w, h });
    case PixelFormat::Bgra8:
      if (v.rgbaImage())
        return f(VispRgba<true>{ v.rgbaImage() });
      return f(Interleaved<2, 1, 0, 4>{ d, s, w, h });
    case PixelFormat::Rgb8:
      return f(Interleaved<0, 1, 2, 3>{ d, s, w, h });
    case PixelFormat::Bgr8:
      return f(Interleaved<2, 1, 0, 3>{ d, s, w, h });
    case PixelFormat::Mono8:
      if (v.monoImage())
        return f(VispMono{ v.monoImage() });
      return f(Mono{ d, s, w, h });
    case PixelFormat::Uyvy:
      return f(Yuv422<true>{ d, s, w, h });
    case PixelFormat::Yuyv:
      break;
  }
  return f(Yuv422<false>{ d, s, w, h });
}

/// Writes colour rgb (0..255) into pixel (x, y) of a buffer of layout f (the overlay; a few hundred
/// pixels a frame, so one switch per pixel is fine). yuv422: Y of the pixel, U and V of its pair.
inline void putRgb(std::uint8_t* data, std::size_t step, PixelFormat f, int x, int y, const std::uint8_t rgb[3])
{
  std::uint8_t* row = data + static_cast<std::size_t>(y) * step;
  switch (f)
  {
    case PixelFormat::Rgba8:
    case PixelFormat::Rgb8:
    {
      std::uint8_t* p = row + static_cast<std::size_t>(x) * bytesPerPixel(f);
      p[0] = rgb[0];
      p[1] = rgb[1];
      p[2] = rgb[2];
      return;
    }
    case PixelFormat::Bgra8:
    case PixelFormat::Bgr8:
    {
      std::uint8_t* p = row + static_cast<std::size_t>(x) * bytesPerPixel(f);
      p[0] = rgb[2];
      p[1] = rgb[1];
      p[2] = rgb[0];
      return;
    }
    case PixelFormat::Mono8:
      row[x] = static_cast<std::uint8_t>(0.299 * rgb[0] + 0.587 * rgb[1] + 0.114 * rgb[2] + 0.5);
      return;
    case PixelFormat::Uyvy:
    case PixelFormat::Yuyv:
    {
      // BT.601 video range, the inverse of yuvToRgb
      const double r = rgb[0], g = rgb[1], b = rgb[2];
      const auto c8 = [](double v) { return static_cast<std::uint8_t>(std::min(255.0, std::max(0.0, v + 0.5))); };
      const std::uint8_t yy = c8(16.0 + 0.257 * r + 0.504 * g + 0.098 * b);
      const std::uint8_t u = c8(128.0 - 0.148 * r - 0.291 * g + 0.439 * b);
      const std::uint8_t v = c8(128.0 + 0.439 * r - 0.368 * g - 0.071 * b);
      std::uint8_t* p = row + static_cast<std::size_t>(x & ~1) * 2;
      const int odd = x & 1;
      if (f == PixelFormat::Uyvy)
      {
        p[0] = u;
        p[1 + 2 * odd] = yy;
        p[2] = v;
      }
      else
      {
        p[2 * odd] = yy;
        p[1] = u;
        p[3] = v;
      }
      return;
    }
  }
}

}  // namespace pixels
}  // namespace convoy_tracking
