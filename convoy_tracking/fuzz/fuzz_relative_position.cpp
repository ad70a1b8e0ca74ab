// libFuzzer harness: the interface's relative position (Eq 3.10, 3.16-3.17) and the calibration
// (Sec 3.2.1) from arbitrary snake measurements, intrinsics and parameters.
// Invariants (relative_position.h): a non-finite measurement or invalid intrinsics give
// valid = false with an error; a valid position (parameters validated, as the wrapper does) is
// finite, in front of the camera (depth > 0, camera z = depth = gamma / b), with the bearing in
// [-pi/2, pi/2] and the body point = mount + optical point rotated into base_link.
// A successful calibration has a finite positive focal length and a finite depth gain.
#include <string>

#include "convoy_fuzz.h"
#include "convoy_tracking/relative_position.h"

using namespace convoy_tracking;
using convoy_fuzz::pickDouble;

namespace
{
SnakeMeasurement measurement(FuzzedDataProvider& in)
{
  SnakeMeasurement s;
  s.xc = pickDouble(in, -100.0, 2000.0);
  s.yc = pickDouble(in, -100.0, 2000.0);
  s.l = pickDouble(in, 0.0, 500.0);
  s.h = pickDouble(in, 0.0, 500.0);
  s.phi = pickDouble(in, -M_PI / 2, M_PI / 2);
  return s;
}

void checkPosition(const RelativePosition& r, const SnakeMeasurement& s, const Intrinsics& k, const InterfaceParams& p)
{
  if (!r.valid)
  {
    FUZZ_CHECK(!r.error.empty(), "invalid relative position without an error");
    return;
  }
  FUZZ_CHECK(r.error.empty(), "valid relative position with error '%s'", r.error.c_str());
  FUZZ_CHECK(std::isfinite(r.depth_m) && r.depth_m > 0.0, "depth %g", r.depth_m);
  FUZZ_CHECK(std::isfinite(r.b_px) && r.b_px > 0.0, "b %g", r.b_px);
  // (an offset of 1e17 px rounds atan to pi/2 itself)
  FUZZ_CHECK(std::isfinite(r.bearing_rad) && std::fabs(r.bearing_rad) <= M_PI / 2, "bearing %g", r.bearing_rad);
  FUZZ_CHECK(r.camera.allFinite() && r.body.allFinite(),
             "camera (%g %g %g) body (%g %g %g) from xc %g yc %g l %g h %g, "
             "f %g %g c %g %g, gamma %g",
             r.camera.x(), r.camera.y(), r.camera.z(), r.body.x(), r.body.y(), r.body.z(), s.xc, s.yc, s.l, s.h, k.fx,
             k.fy, k.cx, k.cy, p.depth_gain);
  FUZZ_CHECK(r.camera.z() == r.depth_m, "camera z %g depth %g", r.camera.z(), r.depth_m);
  FUZZ_CHECK(r.body.x() == p.camera_in_body.x() + r.depth_m, "body x %g", r.body.x());
  const double b = 2.0 * (r.axis == DepthAxis::Minor ? s.h : s.l);
  FUZZ_CHECK(r.b_px == b && r.depth_m == p.depth_gain / b, "depth %g from gamma %g / b %g", r.depth_m, p.depth_gain, b);
  // the bearing's sign: left of the image centre (xc < cx) is positive (REP-103)
  FUZZ_CHECK(!(s.xc < k.cx) || r.bearing_rad >= 0.0, "bearing %g for xc %g < cx %g", r.bearing_rad, s.xc, k.cx);
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  FuzzedDataProvider in(data, size);
  Intrinsics k;
  if (in.ConsumeBool())
  {
    k.fx = pickDouble(in, 1.0, 5000.0);
    k.fy = in.ConsumeBool() ? k.fx : pickDouble(in, 1.0, 5000.0);
    k.cx = pickDouble(in, 0.0, 2000.0);
    k.cy = pickDouble(in, 0.0, 2000.0);
  }
  InterfaceParams p;
  if (in.ConsumeBool())
  {
    p.depth_gain = pickDouble(in, 1e-3, 1e4);
    p.focal_length_px = pickDouble(in, 1.0, 5000.0);
    p.switch_angle_rad = pickDouble(in, 0.0, M_PI / 2);
    p.depth_axis = in.PickValueInArray<std::string>({ "switch", "minor", "major", "" });
    p.camera_in_body = Eigen::Vector3d(pickDouble(in, -2, 2), pickDouble(in, -2, 2), pickDouble(in, -2, 2));
    p.breadcrumb_rate_hz = pickDouble(in, 0.1, 100.0);
  }
  const bool params_ok = p.validate().empty();
  const bool intrinsics_ok = k.validate().empty();

  const int frames = in.ConsumeIntegralInRange<int>(1, 8);
  Calibrator cal(pickDouble(in, 0.1, 10.0), pickDouble(in, -2.0, 2.0), k, p);
  for (int i = 0; i < frames; ++i)
  {
    const SnakeMeasurement s = measurement(in);
    const RelativePosition r = computeRelativePosition(s, k, p);
    if (!intrinsics_ok)
      FUZZ_CHECK(!r.valid, "valid relative position with intrinsics rejected by validate()");
    if (!(std::isfinite(s.xc) && std::isfinite(s.yc) && std::isfinite(s.l) && std::isfinite(s.h) &&
          std::isfinite(s.phi)))
      FUZZ_CHECK(!r.valid, "valid relative position from a non-finite measurement");
    if (params_ok)
      checkPosition(r, s, k, p);
    cal.add(s);
  }
  const Calibrator::Result c = cal.result(pickDouble(in, 0.0, 0.1));
  if (c.success && params_ok && intrinsics_ok)
  {
    FUZZ_CHECK(std::isfinite(c.focal_length_px) && c.focal_length_px > 0.0, "calibrated f %g", c.focal_length_px);
    FUZZ_CHECK(std::isfinite(c.depth_gain), "calibrated gamma %g", c.depth_gain);
  }
  if (!c.success)
    FUZZ_CHECK(!c.message.empty(), "failed calibration without a message");
  return 0;
}
