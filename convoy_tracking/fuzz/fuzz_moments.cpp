// libFuzzer harness: contour moments (Green's theorem, Eq 3.5-3.9) of arbitrary point lists.
// Invariants (moments.h): valid only for >= 3 finite points and a non-zero area; a valid result
// is finite everywhere, A > 0, I1 >= I2 >= 0, l >= h >= 0, Phi in (-pi/2, pi/2]; the reversed
// contour has the same area.
#include <algorithm>
#include <vector>

#include "convoy_fuzz.h"
#include "convoy_tracking/moments.h"

using convoy_tracking::computeMoments;
using convoy_tracking::ContourMoments;

namespace
{
bool allFinite(const ContourMoments& m)
{
  const double v[] = { m.m00,  m.m10,  m.m01, m.m20, m.m11, m.m02, m.xc,  m.yc,         m.mu20,
                       m.mu11, m.mu02, m.i1,  m.i2,  m.l,   m.h,   m.phi, m.signed_area };
  return std::all_of(std::begin(v), std::end(v), [](double x) { return std::isfinite(x); });
}

void checkValid(const ContourMoments& m)
{
  if (!m.valid)
    return;
  FUZZ_CHECK(allFinite(m), "valid moments with a non-finite field: A %g xc %g yc %g m20 %g m02 %g m11 %g l %g h %g",
             m.m00, m.xc, m.yc, m.m20, m.m02, m.m11, m.l, m.h);
  FUZZ_CHECK(m.m00 > 0.0, "area %g", m.m00);
  FUZZ_CHECK(m.i1 >= m.i2 && m.i2 >= 0.0, "I1 %g I2 %g", m.i1, m.i2);
  FUZZ_CHECK(m.l >= m.h && m.h >= 0.0, "l %g h %g", m.l, m.h);
  FUZZ_CHECK(m.phi > -M_PI / 2 && m.phi <= M_PI / 2, "phi %g", m.phi);
  FUZZ_CHECK(m.m00 == std::fabs(m.signed_area), "area %g vs signed area %g", m.m00, m.signed_area);
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  FuzzedDataProvider in(data, size);
  const int n = in.ConsumeIntegralInRange<int>(0, 256);
  // a scale for "plausible" coordinates: image-sized, tiny, or astronomically large
  const double scale = in.PickValueInArray({ 1.0, 640.0, 1e-6, 1e6, 1e150, 1e300 });
  const bool grid = in.ConsumeBool();  // integer coordinates: repeated and collinear points
  std::vector<Eigen::Vector2d> c;
  bool finite_input = true;
  for (int i = 0; i < n && in.remaining_bytes() > 0; ++i)
  {
    double x = convoy_fuzz::pickDouble(in, -scale, scale);
    double y = convoy_fuzz::pickDouble(in, -scale, scale);
    if (grid)
    {
      x = std::round(std::clamp(x, -8.0, 8.0));
      y = std::round(std::clamp(y, -8.0, 8.0));
    }
    finite_input = finite_input && std::isfinite(x) && std::isfinite(y);
    c.emplace_back(x, y);
  }
  const ContourMoments m = computeMoments(c);
  checkValid(m);
  if (c.size() < 3 || !finite_input)
    FUZZ_CHECK(!m.valid, "valid moments from %zu points (finite input: %d)", c.size(), finite_input);

  // the reversed contour: same area up to rounding, which is bounded by the sum of the magnitudes
  // of the products in the cross terms (they cancel badly for a far-away point among near ones)
  std::vector<Eigen::Vector2d> r(c.rbegin(), c.rend());
  const ContourMoments mr = computeMoments(r);
  checkValid(mr);
  if (m.valid && mr.valid)
  {
    // each call works about its own first vertex: the larger of the two sums bounds both errors
    double sum_abs = 0.0;
    for (const Eigen::Vector2d& o : { c.front(), c.back() })
    {
      double sum = 0.0;
      for (std::size_t i = 0; i < c.size(); ++i)
      {
        const Eigen::Vector2d p = c[i] - o, q = c[(i + 1) % c.size()] - o;
        sum += std::fabs(p.x() * q.y()) + std::fabs(q.x() * p.y());
      }
      sum_abs = std::max(sum_abs, sum);
    }
    if (std::isfinite(sum_abs))
      FUZZ_CHECK(std::fabs(m.m00 - mr.m00) <= 1e-9 * sum_abs + 1e-300,
                 "area %.17g reversed %.17g (sum of |products| %g)", m.m00, mr.m00, sum_abs);
  }
  return 0;
}
