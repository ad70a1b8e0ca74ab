// HSV colour model of the target and the colour distance eps of thesis Eq 3.4.
// ROS-free (ViSP image types + std only).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <string>

#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

#include "convoy_tracking/image_view.h"

namespace convoy_tracking
{
/// A colour in HSV: hue in degrees [0, 360), saturation and value in [0, 1].
struct Hsv
{
  double h = 0.0;
  double s = 0.0;
  double v = 0.0;
};

/// RGB (0..255 each) to HSV (the usual hexcone model). Hue of a grey pixel (s = 0) is 0.
Hsv rgbToHsv(double r, double g, double b);

/// Which channels take part in eps (Sec 3.1): "hue only" = low hue gain, infinite S and V gains;
/// "value only" for grey images = infinite H and S gains.
enum class ColourMode
{
  Hsv = 0,
  HueOnly = 1,
  ValueOnly = 2
};

/// Parse "hsv" / "hue" / "value"; returns false on anything else.
bool parseColourMode(const std::string& text, ColourMode* mode);
std::string colourModeName(ColourMode mode);

/// An axis-aligned region of interest in pixels: top-left (x, y), width, height.
struct Roi
{
  int x = 0;
  int y = 0;
  int w = 0;
  int h = 0;
};

/// Target colour statistics (tau_i, sigma_i of Eq 3.4) and the gains k_i.
struct ColourModel
{
  Hsv mean;   ///< tau: circular mean hue (deg), mean S, mean V
  Hsv sigma;  ///< sigma: circular std of hue (deg), std S, std V (each >= its floor)
  std::array<double, 3> gains{ { 3.0, 3.0, 3.0 } };  ///< k_H, k_S, k_V (> 0); mode decides which are infinite
  ColourMode mode = ColourMode::Hsv;
  /// In the hue-using modes a pixel with S below this has an undefined hue and counts as a
  /// hue mismatch of 90 deg (grey, white and black never look like the target).
  double min_saturation = 0.12;
  bool valid = false;

  /// eps of Eq 3.4 for one colour (already locally averaged). Channels with an infinite gain
  /// (by mode) contribute nothing. The hue difference is wrapped to [-180, 180].
  double eps(const Hsv& p) const;
  double eps(double r, double g, double b) const { return eps(rgbToHsv(r, g, b)); }
};

/// Floors on sigma so a uniform (noise-free) patch still gives a usable model.
struct SigmaFloor
{
  double hue_deg = 3.0;
  double sat = 0.03;
  double val = 0.03;
};

/// Learns the model from the pixels of `roi` (must be inside the image and non-empty; returns false
/// and sets *error otherwise). Hue: circular mean atan2(mean sin, mean cos) and circular std
/// sqrt(-2 ln R) over pixels with S >= min_saturation (all pixels if none); S, V: mean / std.
/// The same through a pixel reader of pixel_access.h (what the snake uses; defined below).
template <class Px>
bool learnColourModelFrom(const Px& image, const Roi& roi, ColourMode mode, const std::array<double, 3>& gains,
                          const SigmaFloor& floor, ColourModel* model, std::string* error);
/// The image in any layout ImageView reads (read in place); `image` must be valid.
bool learnColourModel(const ImageView& image, const Roi& roi, ColourMode mode, const std::array<double, 3>& gains,
                      const SigmaFloor& floor, ColourModel* model, std::string* error);
bool learnColourModel(const vpImage<vpRGBa>& image, const Roi& roi, ColourMode mode, const std::array<double, 3>& gains,
                      const SigmaFloor& floor, ColourModel* model, std::string* error);

/// A model from given statistics (e.g. parameters: the scenario's target colour).
ColourModel makeColourModel(const Hsv& mean, const Hsv& sigma, ColourMode mode, const std::array<double, 3>& gains,
                            const SigmaFloor& floor);

template <class Px>
bool learnColourModelFrom(const Px& image, const Roi& roi, ColourMode mode, const std::array<double, 3>& gains,
                          const SigmaFloor& floor, ColourModel* model, std::string* error)
{
  std::ostringstream err;
  if (image.width() == 0 || image.height() == 0)
    err << "empty image";
  else if (roi.w <= 0 || roi.h <= 0)
    err << "ROI [" << roi.x << "," << roi.y << "," << roi.w << "," << roi.h << "] has zero area";
  else if (roi.x < 0 || roi.y < 0 || static_cast<long long>(roi.x) + roi.w > static_cast<long long>(image.width()) ||
           static_cast<long long>(roi.y) + roi.h >
               static_cast<long long>(image.height()))  // (int + int overflowed: fuzz_colour_model)
    err << "ROI [" << roi.x << "," << roi.y << "," << roi.w << "," << roi.h << "] is not inside the " << image.width()
        << "x" << image.height() << " image";
  if (!err.str().empty())
  {
    if (error)
      *error = err.str();
    return false;
  }
  double sx = 0, sy = 0, ss = 0, ss2 = 0, sv = 0, sv2 = 0;
  long n = 0, nh = 0;
  double hx_all = 0, hy_all = 0;
  for (int y = roi.y; y < roi.y + roi.h; ++y)
    for (int x = roi.x; x < roi.x + roi.w; ++x)
    {
      double c[3];
      image.rgb(x, y, c);
      const Hsv p = rgbToHsv(c[0], c[1], c[2]);
      const double a = p.h * M_PI / 180.0;
      hx_all += std::cos(a);
      hy_all += std::sin(a);
      if (p.s >= model->min_saturation)
      {
        sx += std::cos(a);
        sy += std::sin(a);
        ++nh;
      }
      ss += p.s;
      ss2 += p.s * p.s;
      sv += p.v;
      sv2 += p.v * p.v;
      ++n;
    }
  if (nh == 0)
  {
    sx = hx_all;
    sy = hy_all;
    nh = n;
  }
  Hsv mean, sigma;
  mean.h = std::atan2(sy, sx) * 180.0 / M_PI;
  if (mean.h < 0)
    mean.h += 360.0;
  const double r = std::min(1.0, std::hypot(sx, sy) / static_cast<double>(nh));
  sigma.h = r > 1e-12 ? std::sqrt(std::max(0.0, -2.0 * std::log(r))) * 180.0 / M_PI : 180.0;
  mean.s = ss / n;
  mean.v = sv / n;
  sigma.s = std::sqrt(std::max(0.0, ss2 / n - mean.s * mean.s));
  sigma.v = std::sqrt(std::max(0.0, sv2 / n - mean.v * mean.v));
  const double min_sat = model->min_saturation;
  *model = makeColourModel(mean, sigma, mode, gains, floor);
  model->min_saturation = min_sat;
  return model->valid;
}

}  // namespace convoy_tracking
