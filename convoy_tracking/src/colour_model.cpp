#include "convoy_tracking/colour_model.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "convoy_tracking/pixel_access.h"

namespace convoy_tracking
{
Hsv rgbToHsv(double r, double g, double b)
{
  const double mx = std::max(r, std::max(g, b));
  const double mn = std::min(r, std::min(g, b));
  const double d = mx - mn;
  Hsv out;
  out.v = mx / 255.0;
  out.s = mx > 0.0 ? d / mx : 0.0;
  if (d <= 0.0)
  {
    out.h = 0.0;
    return out;
  }
  double h;
  if (mx == r)
    h = (g - b) / d;
  else if (mx == g)
    h = 2.0 + (b - r) / d;
  else
    h = 4.0 + (r - g) / d;
  h *= 60.0;
  if (h < 0.0)
    h += 360.0;
  if (h >= 360.0)
    h -= 360.0;  // -tiny + 360 rounds to 360 (found by fuzz_colour_model): hue stays in [0, 360)
  out.h = h;
  return out;
}

bool parseColourMode(const std::string& text, ColourMode* mode)
{
  if (text == "hsv")
    *mode = ColourMode::Hsv;
  else if (text == "hue")
    *mode = ColourMode::HueOnly;
  else if (text == "value")
    *mode = ColourMode::ValueOnly;
  else
    return false;
  return true;
}

std::string colourModeName(ColourMode mode)
{
  switch (mode)
  {
    case ColourMode::Hsv:
      return "hsv";
    case ColourMode::HueOnly:
      return "hue";
    case ColourMode::ValueOnly:
      return "value";
  }
  return "?";
}

double ColourModel::eps(const Hsv& p) const
{
  double sum = 0.0;
  const bool use_h = mode != ColourMode::ValueOnly;
  const bool use_s = mode == ColourMode::Hsv;
  const bool use_v = mode != ColourMode::HueOnly;
  if (use_h)
  {
    double dh;
    if (p.s < min_saturation)
      dh = 90.0;  // undefined hue: a clear mismatch
    else
    {
      dh = std::fabs(p.h - mean.h);
      if (dh > 180.0)
        dh = 360.0 - dh;
    }
    const double t = dh / (gains[0] * sigma.h);
    sum += t * t;
  }
  if (use_s)
  {
    const double t = (p.s - mean.s) / (gains[1] * sigma.s);
    sum += t * t;
  }
  if (use_v)
  {
    const double t = (p.v - mean.v) / (gains[2] * sigma.v);
    sum += t * t;
  }
  return std::sqrt(sum);
}

ColourModel makeColourModel(const Hsv& mean, const Hsv& sigma, ColourMode mode, const std::array<double, 3>& gains,
                            const SigmaFloor& floor)
{
  ColourModel m;
  m.mean = mean;
  m.sigma.h = std::max(sigma.h, floor.hue_deg);
  m.sigma.s = std::max(sigma.s, floor.sat);
  m.sigma.v = std::max(sigma.v, floor.val);
  m.gains = gains;
  m.mode = mode;
  m.valid = std::isfinite(mean.h) && std::isfinite(mean.s) && std::isfinite(mean.v) && std::isfinite(m.sigma.h) &&
            std::isfinite(m.sigma.s) && std::isfinite(m.sigma.v);
  return m;
}

bool learnColourModel(const ImageView& image, const Roi& roi, ColourMode mode, const std::array<double, 3>& gains,
                      const SigmaFloor& floor, ColourModel* model, std::string* error)
{
  if (!image.valid())
  {
    if (error)
      *error = "empty image";
    return false;
  }
  return pixels::visit(image,
                       [&](const auto& px) { return learnColourModelFrom(px, roi, mode, gains, floor, model, error); });
}

bool learnColourModel(const vpImage<vpRGBa>& image, const Roi& roi, ColourMode mode, const std::array<double, 3>& gains,
                      const SigmaFloor& floor, ColourModel* model, std::string* error)
{
  return learnColourModelFrom(pixels::VispRgba<false>{ &image }, roi, mode, gains, floor, model, error);
}

}  // namespace convoy_tracking
