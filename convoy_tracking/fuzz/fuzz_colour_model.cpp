// libFuzzer harness: the colour model (HSV conversion, eps of Eq 3.4, learning from a ROI).
// Invariants (colour_model.h): rgbToHsv of an RGB in 0..255 has h in [0, 360), s and v in [0, 1];
// learnColourModel either fails with an error (empty image, empty or out-of-image ROI) or gives a
// valid model with finite statistics in range and each sigma at least its floor; eps of a valid
// model is >= 0 and never NaN for a real colour; the mode names round-trip.
#include <string>

#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

#include "convoy_fuzz.h"
#include "convoy_tracking/colour_model.h"
#include "convoy_tracking/snake_params.h"

using namespace convoy_tracking;
using convoy_fuzz::pickDouble;
using convoy_fuzz::pickInRange;

namespace
{
void checkHsv(const Hsv& c, double r, double g, double b)
{
  FUZZ_CHECK(c.h >= 0.0 && c.h < 360.0 && c.s >= 0.0 && c.s <= 1.0 && c.v >= 0.0 && c.v <= 1.0,
             "rgb (%.17g %.17g %.17g) -> hsv (%.17g %.17g %.17g)", r, g, b, c.h, c.s, c.v);
}

int pickInt(FuzzedDataProvider& in, int lo, int hi)
{
  // mostly near the image, sometimes anything an int holds (a ROI from a parameter)
  return in.ConsumeIntegralInRange<std::uint8_t>(0, 15) ? in.ConsumeIntegralInRange<int>(lo, hi)
                                                        : in.ConsumeIntegral<int>();
}

ColourMode pickMode(FuzzedDataProvider& in)
{
  return static_cast<ColourMode>(in.ConsumeIntegralInRange<int>(0, 2));
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  FuzzedDataProvider in(data, size);
  SnakeParams sp;  // gains and floors within the validated ranges
  sp.gains = { pickInRange(in, 1e-9, 1000.0), pickInRange(in, 1e-9, 1000.0), pickInRange(in, 1e-9, 1000.0) };
  sp.sigma_floor.hue_deg = pickInRange(in, 1e-9, 180.0);
  sp.sigma_floor.sat = pickInRange(in, 1e-9, 1.0);
  sp.sigma_floor.val = pickInRange(in, 1e-9, 1.0);
  sp.min_saturation = pickInRange(in, 0.0, 0.999);
  FUZZ_CHECK(sp.validate().empty(), "harness built invalid parameters: %s", sp.validate().c_str());

  // mode names
  const std::string name = in.ConsumeRandomLengthString(8);
  ColourMode parsed = ColourMode::Hsv;
  if (parseColourMode(name, &parsed))
    FUZZ_CHECK(colourModeName(parsed) == name, "mode '%s' -> '%s'", name.c_str(), colourModeName(parsed).c_str());

  // single colours: real RGB (in range) and anything
  for (int i = 0; i < 4; ++i)
  {
    const double r = pickInRange(in, 0.0, 255.0), g = pickInRange(in, 0.0, 255.0), b = pickInRange(in, 0.0, 255.0);
    checkHsv(rgbToHsv(r, g, b), r, g, b);
    rgbToHsv(pickDouble(in, 0, 255), pickDouble(in, 0, 255), pickDouble(in, 0, 255));  // no UB, whatever it returns
  }

  // a model from given statistics (a scenario's target colour)
  Hsv mean{ pickDouble(in, 0.0, 360.0), pickDouble(in, 0.0, 1.0), pickDouble(in, 0.0, 1.0) };
  Hsv sigma{ pickDouble(in, 0.0, 30.0), pickDouble(in, 0.0, 0.5), pickDouble(in, 0.0, 0.5) };
  const ColourModel given = makeColourModel(mean, sigma, pickMode(in), sp.gains, sp.sigma_floor);
  if (given.valid)
  {
    FUZZ_CHECK(given.sigma.h >= sp.sigma_floor.hue_deg && given.sigma.s >= sp.sigma_floor.sat &&
                   given.sigma.v >= sp.sigma_floor.val,
               "sigma below its floor");
    const double r = pickInRange(in, 0.0, 255.0), g = pickInRange(in, 0.0, 255.0), b = pickInRange(in, 0.0, 255.0);
    const double e = given.eps(r, g, b);
    FUZZ_CHECK(e >= 0.0, "eps %g of rgb (%g %g %g) for a given model (mean h %g s %g v %g)", e, r, g, b, mean.h, mean.s,
               mean.v);
  }

  // learning from a ROI of an arbitrary small image
  const unsigned w = in.ConsumeIntegralInRange<unsigned>(0, 24), h = in.ConsumeIntegralInRange<unsigned>(0, 24);
  vpImage<vpRGBa> img(h, w);
  for (unsigned y = 0; y < h; ++y)
    for (unsigned x = 0; x < w; ++x)
    {
      const std::uint32_t v = in.ConsumeIntegral<std::uint32_t>();
      img[y][x] = vpRGBa(v & 0xff, (v >> 8) & 0xff, (v >> 16) & 0xff, 255);
    }
  Roi roi;
  roi.x = pickInt(in, -2, 26);
  roi.y = pickInt(in, -2, 26);
  roi.w = pickInt(in, -2, 26);
  roi.h = pickInt(in, -2, 26);
  ColourModel m;
  m.min_saturation = sp.min_saturation;
  std::string err;
  const ColourMode mode = pickMode(in);
  const bool ok = learnColourModel(img, roi, mode, sp.gains, sp.sigma_floor, &m, &err);
  const bool inside = w > 0 && h > 0 && roi.w > 0 && roi.h > 0 && roi.x >= 0 && roi.y >= 0 &&
                      static_cast<long long>(roi.x) + roi.w <= static_cast<long long>(w) &&
                      static_cast<long long>(roi.y) + roi.h <= static_cast<long long>(h);
  FUZZ_CHECK(ok == inside, "learnColourModel returned %d for ROI [%d %d %d %d] of a %ux%u image (error '%s')", ok,
             roi.x, roi.y, roi.w, roi.h, w, h, err.c_str());
  if (!ok)
  {
    FUZZ_CHECK(!err.empty(), "learnColourModel failed without an error");
    return 0;
  }
  FUZZ_CHECK(m.valid && m.mode == mode, "learned model not valid");
  FUZZ_CHECK(
      m.mean.h >= 0.0 && m.mean.h < 360.0 && m.mean.s >= 0.0 && m.mean.s <= 1.0 && m.mean.v >= 0.0 && m.mean.v <= 1.0,
      "learned mean (%g %g %g)", m.mean.h, m.mean.s, m.mean.v);
  FUZZ_CHECK(m.sigma.h >= sp.sigma_floor.hue_deg && std::isfinite(m.sigma.h) && m.sigma.s >= sp.sigma_floor.sat &&
                 m.sigma.v >= sp.sigma_floor.val && std::isfinite(m.sigma.s) && std::isfinite(m.sigma.v),
             "learned sigma (%g %g %g)", m.sigma.h, m.sigma.s, m.sigma.v);
  FUZZ_CHECK(m.min_saturation == sp.min_saturation, "min_saturation not kept");
  // eps over the ROI's own pixels and a few others: never negative, never NaN
  for (unsigned y = 0; y < h; ++y)
    for (unsigned x = 0; x < w; ++x)
    {
      const double e = m.eps(img[y][x].R, img[y][x].G, img[y][x].B);
      FUZZ_CHECK(e >= 0.0, "eps %g at (%u, %u)", e, x, y);
    }
  return 0;
}
