// libFuzzer harness: the statistical pressure snake (snake.h) on arbitrary frame sequences.
// Frames are raw pixels from the input, or a synthetic scene (a rotated plate on a background,
// with noise) that the input moves between frames, of any size from 0x0 up (odd sizes, 1-pixel
// strips, size changes between frames). The snake starts from an arbitrary ROI (near the plate or
// any ints), from a given colour model (auto-acquire), or not at all; its parameters are anything
// SnakeParams::validate() accepts, changed between frames too.
// Invariants per frame (snake.h): Idle only without a model; Tracking has reason None, valid and
// finite moments with A >= min_area_px2, I1 >= I2 >= 0, l >= h >= 0, Phi in (-pi/2, pi/2], a finite
// contour within the image (the refinement moves a point at most refine_range_px along its normal);
// Lost names a reason; flags are known bits; at most max_iterations + reacquire_iterations
// iterations; the coarse search's box lies inside the image.
#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "convoy_fuzz.h"
#include "convoy_tracking/snake.h"

using namespace convoy_tracking;
using convoy_fuzz::pickInRange;

namespace
{
struct Scene
{
  unsigned w = 0, h = 0;
  int kind = 0;  // 0 raw pixels, 1 plate on a background, 2 uniform
  std::uint8_t bg[3] = { 110, 110, 110 };
  std::uint8_t fg[3] = { 230, 40, 140 };
  double cx = 0, cy = 0, pw = 0, ph = 0, angle = 0;
  int noise = 0;
  std::uint32_t seed = 1;
};

vpImage<vpRGBa> render(const Scene& s, FuzzedDataProvider& in)
{
  vpImage<vpRGBa> img(s.h, s.w);
  std::uint32_t lcg = s.seed;
  const double c = std::cos(s.angle), sn = std::sin(s.angle);
  for (unsigned y = 0; y < s.h; ++y)
    for (unsigned x = 0; x < s.w; ++x)
    {
      std::uint8_t p[3];
      if (s.kind == 0)
      {
        const std::uint32_t v = in.ConsumeIntegral<std::uint32_t>();
        p[0] = v & 0xff;
        p[1] = (v >> 8) & 0xff;
        p[2] = (v >> 16) & 0xff;
      }
      else
      {
        const double dx = x - s.cx, dy = y - s.cy;
        const double u = c * dx + sn * dy, v = -sn * dx + c * dy;
        const bool on = s.kind == 2 || (std::fabs(u) <= 0.5 * s.pw && std::fabs(v) <= 0.5 * s.ph);
        for (int k = 0; k < 3; ++k)
        {
          int val = on ? s.fg[k] : s.bg[k];
          if (s.noise > 0)
          {
            lcg = lcg * 1664525u + 1013904223u;
            val += static_cast<int>(lcg >> 24) % (2 * s.noise + 1) - s.noise;
          }
          p[k] = static_cast<std::uint8_t>(std::clamp(val, 0, 255));
        }
      }
      img[y][x] = vpRGBa(p[0], p[1], p[2], 255);
    }
  return img;
}

/// A small signed value in [-1, 1] that is 0 for a zero (or exhausted) input byte: the input's
/// "nothing" decodes to the typical case (a plate in the middle, the ROI on it, no motion), so even
/// short inputs reach the tracking code and mutations move away from it.
double signedUnit(FuzzedDataProvider& in)
{
  const int v = in.ConsumeIntegral<std::uint8_t>();
  return (v < 128 ? v : v - 256) / 128.0;
}

/// true only when the input says so (a zero or exhausted byte is false)
bool rare(FuzzedDataProvider& in, int one_in)
{
  return in.ConsumeIntegral<std::uint8_t>() % one_in == static_cast<unsigned>(one_in - 1);
}

int smallInt(FuzzedDataProvider& in, int lo, int typical, int hi)
{
  // mostly a value that keeps a run short, sometimes anything in the valid range
  const bool any = in.ConsumeIntegral<std::uint8_t>() % 16 == 15;
  return any ? in.ConsumeIntegralInRange<int>(lo, hi) : in.ConsumeIntegralInRange<int>(lo, typical);
}

SnakeParams pickParams(FuzzedDataProvider& in)
{
  SnakeParams p;
  if (!rare(in, 3))
    return p;  // the defaults (two inputs in three)
  p.mode = static_cast<ColourMode>(in.ConsumeIntegralInRange<int>(0, 2));
  p.gains = { pickInRange(in, 0.1, 1000.0), pickInRange(in, 0.1, 1000.0), pickInRange(in, 0.1, 1000.0) };
  p.sigma_floor.hue_deg = pickInRange(in, 1e-9, 180.0);
  p.sigma_floor.sat = pickInRange(in, 1e-9, 1.0);
  p.sigma_floor.val = pickInRange(in, 1e-9, 1.0);
  p.min_saturation = pickInRange(in, 0.0, 0.999);
  p.spacing_px = pickInRange(in, 1.0, 50.0);
  p.min_points = smallInt(in, 6, 40, 1000);
  p.max_points = std::min(5000, p.min_points + smallInt(in, 0, 400, 5000));
  p.pressure_step_px = pickInRange(in, 1e-9, 5.0);
  p.internal_weight = pickInRange(in, 0.0, 0.5);
  p.max_iterations = smallInt(in, 1, 40, 10000);
  p.reacquire_iterations = smallInt(in, 1, 60, 10000);
  p.converge_px = pickInRange(in, 1e-9, 10.0);
  p.refine_range_px = pickInRange(in, 0.0, 10.0);
  p.max_prediction_px = pickInRange(in, 0.0, 1000.0);
  p.adapt_rate = pickInRange(in, 0.0, 0.999);
  p.min_area_px2 = in.ConsumeBool() ? pickInRange(in, 1.0, 100.0) : pickInRange(in, 1.0, 1e7);
  p.max_colour_mismatch = pickInRange(in, 1e-9, 1.0 - 1e-9);
  p.partial_area_drop = pickInRange(in, 1e-9, 1.0 - 1e-9);
  p.partial_rectangularity = pickInRange(in, 1e-9, 1.0);
  p.search_step_px = in.ConsumeIntegralInRange<int>(1, 64);
  p.min_search_cells = smallInt(in, 1, 8, 100000);
  // Valid parameters can ask for 10^4 iterations of 10^3 points per frame: seconds per frame by design
  // (bounded, not a hang). Iterations x points stay under 2e5 so the timeout flags only real hangs
  // (a contour in a 48 x 48 image has at most ~800 points: perimeter 192 px, spacing >= 0.25 px).
  const int per_point = 200000 / std::max({ p.min_points, std::min(p.max_points, 800), 50 });
  p.max_iterations = std::min(p.max_iterations, per_point);
  p.reacquire_iterations = std::min(p.reacquire_iterations, per_point);
  FUZZ_CHECK(p.validate().empty(), "harness built invalid parameters: %s", p.validate().c_str());
  return p;
}

int anyInt(FuzzedDataProvider& in, int lo, int hi)
{
  if (rare(in, 8))
    return in.ConsumeIntegral<int>();
  return static_cast<int>(std::lround(0.5 * (lo + hi) + 0.5 * (hi - lo) * signedUnit(in)));
}

/// base + d without overflowing an int (a huge d stands for "anything")
int offset(int d, double base)
{
  const long long v = static_cast<long long>(d) + static_cast<long long>(base);
  return static_cast<int>(std::clamp<long long>(v, std::numeric_limits<int>::min(), std::numeric_limits<int>::max()));
}

void checkMoments(const ContourMoments& m, const char* what)
{
  if (!m.valid)
    return;
  const double v[] = { m.m00,  m.m10,  m.m01,  m.m20, m.m11, m.m02, m.xc, m.yc,
                       m.mu20, m.mu11, m.mu02, m.i1,  m.i2,  m.l,   m.h,  m.phi };
  for (double x : v)
    FUZZ_CHECK(std::isfinite(x), "%s: valid moments with a non-finite field", what);
  FUZZ_CHECK(m.m00 > 0.0 && m.i1 >= m.i2 && m.i2 >= 0.0 && m.l >= m.h && m.h >= 0.0, "%s: A %g I1 %g I2 %g l %g h %g",
             what, m.m00, m.i1, m.i2, m.l, m.h);
  FUZZ_CHECK(m.phi > -M_PI / 2 && m.phi <= M_PI / 2, "%s: phi %g", what, m.phi);
}

void checkResult(const SnakeResult& r, const Snake& snake, const SnakeParams& p, const vpImage<vpRGBa>& img,
                 bool same_size)
{
  FUZZ_CHECK((r.flags & ~(kFlagTouchesBorder | kFlagPartial | kFlagReacquired)) == 0, "flags %u", r.flags);
  FUZZ_CHECK(r.iterations >= 0 && r.iterations <= p.max_iterations + p.reacquire_iterations, "iterations %d",
             r.iterations);
  FUZZ_CHECK(std::isfinite(r.time_ms) && r.time_ms >= 0.0, "time %g ms", r.time_ms);
  for (const auto& q : r.contour)
    FUZZ_CHECK(q.allFinite(), "non-finite contour point (%g, %g)", q.x(), q.y());
  for (const auto& q : snake.contour())
    FUZZ_CHECK(q.allFinite(), "non-finite control point (%g, %g)", q.x(), q.y());
  checkMoments(r.moments, statusName(r.status));
  switch (r.status)
  {
    case SnakeStatus::Idle:
      FUZZ_CHECK(!snake.hasModel() && r.reason == LostReason::NoModel, "idle with a model or reason %s",
                 reasonName(r.reason));
      break;
    case SnakeStatus::Lost:
      FUZZ_CHECK(r.reason != LostReason::None && r.reason != LostReason::NoModel, "lost for reason %s",
                 reasonName(r.reason));
      FUZZ_CHECK(!snake.tracking(), "lost but still tracking");
      break;
    case SnakeStatus::Acquiring:
      // a candidate after a loss, not the target yet: no measurement flows, the snake is not tracking
      FUZZ_CHECK(r.reason == LostReason::Unconfirmed, "acquiring for reason %s", reasonName(r.reason));
      FUZZ_CHECK(!snake.tracking() && snake.hasModel(), "acquiring but tracking, or without a model");
      break;
    case SnakeStatus::Tracking:
    {
      FUZZ_CHECK(r.reason == LostReason::None, "tracking with reason %s", reasonName(r.reason));
      FUZZ_CHECK(snake.tracking() && snake.hasModel(), "tracking result but the snake is not tracking");
      FUZZ_CHECK(r.moments.valid && r.moments.m00 >= p.min_area_px2, "tracking with area %g (valid %d), min %g",
                 r.moments.m00, r.moments.valid, p.min_area_px2);
      FUZZ_CHECK(std::isfinite(r.colour_match) && r.colour_match >= 0.0, "colour match %g", r.colour_match);
      FUZZ_CHECK(r.contour.size() >= 3, "tracking with %zu contour points", r.contour.size());
      if (same_size)
      {
        const double m = p.refine_range_px + 1e-9;
        const double xmax = img.getWidth() - 1.0 + m, ymax = img.getHeight() - 1.0 + m;
        for (const auto& q : r.contour)
          FUZZ_CHECK(q.x() >= -m && q.y() >= -m && q.x() <= xmax && q.y() <= ymax,
                     "contour point (%g, %g) outside the %ux%u image", q.x(), q.y(), img.getWidth(), img.getHeight());
      }
      break;
    }
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  FuzzedDataProvider in(data, size);
  SnakeParams params = pickParams(in);
  Snake snake(params);

  Scene s;
  // sizes: 32 x 24 by default, up to 48 x 48, anything down to 0 x 0 (odd sizes, 1-pixel strips)
  s.w = 32 + 16 * signedUnit(in);
  s.h = 24 + 24 * signedUnit(in);
  if (rare(in, 8))
    s.w = in.ConsumeIntegralInRange<unsigned>(0, 3);
  if (rare(in, 8))
    s.h = in.ConsumeIntegralInRange<unsigned>(0, 3);
  const int kind = in.ConsumeIntegralInRange<int>(0, 7);
  s.kind = kind == 7 ? 0 : (kind == 6 ? 2 : 1);  // mostly the plate, sometimes raw pixels or uniform
  for (int k = 0; k < 3; ++k)
  {
    s.bg[k] ^= in.ConsumeIntegral<std::uint8_t>();  // the defaults (grey, pink) unless the input changes them
    s.fg[k] ^= in.ConsumeIntegral<std::uint8_t>();
  }
  s.cx = 0.5 * s.w + (0.5 * s.w + 4.0) * signedUnit(in);
  s.cy = 0.5 * s.h + (0.5 * s.h + 4.0) * signedUnit(in);
  s.pw = 0.5 * s.w * (1.0 + signedUnit(in)) + (rare(in, 4) ? 8.0 * (1.0 + signedUnit(in)) : 0.0);
  s.ph = 0.5 * s.h * (1.0 + signedUnit(in)) + (rare(in, 4) ? 8.0 * (1.0 + signedUnit(in)) : 0.0);
  s.angle = M_PI * signedUnit(in);
  s.noise = rare(in, 4) ? in.ConsumeIntegralInRange<int>(0, 60) : 0;
  s.seed = in.ConsumeIntegral<std::uint32_t>();

  vpImage<vpRGBa> img = render(s, in);
  // start the snake
  const int start = in.ConsumeIntegralInRange<int>(0, 7);  // 0-3: a ROI (the default), 4-6: a colour model, 7: none
  std::string err;
  if (start <= 3)
  {
    Roi roi;  // around the plate, or anything an int holds
    roi.x = offset(anyInt(in, -2, 2), s.cx - 0.5 * s.pw);
    roi.y = offset(anyInt(in, -2, 2), s.cy - 0.5 * s.ph);
    roi.w = offset(anyInt(in, -2, 2), s.pw);
    roi.h = offset(anyInt(in, -2, 2), s.ph);
    const bool ok = snake.initFromRoi(img, roi, &err);
    FUZZ_CHECK(ok == snake.tracking(), "initFromRoi returned %d, tracking %d", ok, snake.tracking());
    FUZZ_CHECK(ok || !err.empty(), "initFromRoi failed without an error");
    if (ok)
      for (const auto& q : snake.contour())
        FUZZ_CHECK(q.x() >= roi.x && q.y() >= roi.y && q.x() <= roi.x + roi.w - 1.0 && q.y() <= roi.y + roi.h - 1.0,
                   "start contour point (%g, %g) outside ROI [%d %d %d %d]", q.x(), q.y(), roi.x, roi.y, roi.w, roi.h);
  }
  else if (start <= 6)
  {
    const Hsv mean = rgbToHsv(s.fg[0], s.fg[1], s.fg[2]);
    const Hsv sigma{ pickInRange(in, 0.0, 30.0), pickInRange(in, 0.0, 0.3), pickInRange(in, 0.0, 0.3) };
    ColourModel m = makeColourModel(mean, sigma, params.mode, params.gains, params.sigma_floor);
    m.min_saturation = params.min_saturation;
    snake.setColourModel(m);
  }

  bool same_size = true;
  const int frames = 1 + (2 + in.ConsumeIntegral<std::uint8_t>()) % 5;  // 3 by default, 1 to 5
  for (int f = 0; f < frames; ++f)
  {
    if (f > 0)
    {
      const int change = in.ConsumeIntegralInRange<int>(0, 15);
      if (change == 15)
      {
        const unsigned w = in.ConsumeIntegralInRange<unsigned>(0, 48), h = in.ConsumeIntegralInRange<unsigned>(0, 48);
        same_size = same_size && w == s.w && h == s.h;
        s.w = w;
        s.h = h;
      }
      else if (change == 14)
      {
        params = pickParams(in);
        snake.setParams(params);
      }
      else if (change == 13)
      {
        s.kind = in.ConsumeIntegralInRange<int>(0, 2);
      }
      s.cx += 6.0 * signedUnit(in);
      s.cy += 6.0 * signedUnit(in);
      s.angle += 0.3 * signedUnit(in);
      s.seed = s.seed * 747796405u + 1u;
      img = render(s, in);
    }
    const SnakeResult r = rare(in, 32) ? snake.reportBadImage() : snake.track(img);
    if (r.reason == LostReason::BadImage)
      FUZZ_CHECK(r.status == SnakeStatus::Lost, "bad image not lost");
    checkResult(r, snake, params, img, same_size);
  }

  // the coarse colour search over an arbitrary area
  Roi area{ anyInt(in, -8, 56), anyInt(in, -8, 56), anyInt(in, -8, 56), anyInt(in, -8, 56) };
  Roi found;
  if (snake.coarseSearch(img, area, &found))
    FUZZ_CHECK(found.x >= 0 && found.y >= 0 && found.w >= 1 && found.h >= 1 &&
                   static_cast<long long>(found.x) + found.w <= img.getWidth() &&
                   static_cast<long long>(found.y) + found.h <= img.getHeight(),
               "coarse search box [%d %d %d %d] outside the %ux%u image", found.x, found.y, found.w, found.h,
               img.getWidth(), img.getHeight());
  return 0;
}
