#include "convoy_tracking/colour_model.h"

#include <algorithm>
#include <cmath>
#include <sstream>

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

bool learnColourModel(const vpImage<vpRGBa>& image, const Roi& roi, ColourMode mode, const std::array<double, 3>& gains,
                      const SigmaFloor& floor, ColourModel* model, std::string* error)
{
  std::ostringstream err;
  if (image.getWidth() == 0 || image.getHeight() == 0)
    err << "empty image";
  else if (roi.w <= 0 || roi.h <= 0)
    err << "ROI [" << roi.x << "," << roi.y << "," << roi.w << "," << roi.h << "] has zero area";
  else if (roi.x < 0 || roi.y < 0 || static_cast<long long>(roi.x) + roi.w > image.getWidth() ||
           static_cast<long long>(roi.y) + roi.h > image.getHeight())  // (int + int overflowed: fuzz_colour_model)
    err << "ROI [" << roi.x << "," << roi.y << "," << roi.w << "," << roi.h << "] is not inside the "
        << image.getWidth() << "x" << image.getHeight() << " image";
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
      const vpRGBa& c = image[y][x];
      const Hsv p = rgbToHsv(c.R, c.G, c.B);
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
