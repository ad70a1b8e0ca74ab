// libFuzzer harness: the interface's message conversions (interface_conversions.h) and the nominal
// intrinsics on arbitrary CameraInfo and SnakeState messages.
// Invariants:
//   - intrinsicsFromMsg never throws; with an error, *k is K's entries; checkIntrinsics then
//     judges any result without throwing;
//   - measurementFromMsg is the message's five numbers;
//   - crumbFlags sets only FLAG_PARTIAL / FLAG_REACQUIRED, each exactly when its rule says;
//   - gateState: NotTracking exactly off STATUS_TRACKING, then TooOld exactly when age > max;
//   - nominalIntrinsics: fx = fy = the focal length, the principal point the centre of the image
//     (of 640 x 480 for an unknown size), inside it.
#include "convoy_tracking/interface_conversions.h"
#include "convoy_fuzz.h"

#include <convoy_msgs/Breadcrumb.h>

using namespace convoy_tracking;
using convoy_fuzz::pickDouble;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  FuzzedDataProvider in(data, size);
  static const char* kModels[] = { "", "plumb_bob", "rational_polynomial", "equidistant", "fisheye" };
  sensor_msgs::CameraInfo m;
  m.width = in.ConsumeIntegralInRange<uint32_t>(0, 4000);
  m.height = in.ConsumeIntegralInRange<uint32_t>(0, 4000);
  m.distortion_model = kModels[in.ConsumeIntegralInRange<int>(0, 4)];
  m.D.resize(in.ConsumeIntegralInRange<int>(0, 8));
  for (double& d : m.D)
    d = pickDouble(in, -1, 1);
  for (double& v : m.K)
    v = pickDouble(in, -1000, 1000);
  for (double& v : m.R)
    v = pickDouble(in, -1, 1);
  for (double& v : m.P)
    v = pickDouble(in, -1000, 1000);
  Intrinsics k;
  const std::string err = intrinsicsFromMsg(m, &k);
  if (!err.empty())
  {
    auto same = [](double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); };
    FUZZ_CHECK(same(k.fx, m.K[0]) && same(k.fy, m.K[4]) && same(k.cx, m.K[2]) && same(k.cy, m.K[5]),
               "an error but not K's entries");
  }
  (void)checkIntrinsics(k, m.width, m.height, InterfaceParams());

  convoy_msgs::SnakeState s;
  s.xc_px = pickDouble(in, 0, 640);
  s.yc_px = pickDouble(in, 0, 480);
  s.l_px = pickDouble(in, 0, 300);
  s.h_px = pickDouble(in, 0, 300);
  s.phi_rad = pickDouble(in, -2, 2);
  s.flags = in.ConsumeIntegral<uint8_t>();
  s.status = in.ConsumeIntegral<uint8_t>();
  s.image_width = in.ConsumeIntegralInRange<uint32_t>(0, 4000);
  s.image_height = in.ConsumeIntegralInRange<uint32_t>(0, 4000);
  const SnakeMeasurement sm = measurementFromMsg(s);
  auto same = [](double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); };
  FUZZ_CHECK(same(sm.xc, s.xc_px) && same(sm.yc, s.yc_px) && same(sm.l, s.l_px) && same(sm.h, s.h_px) &&
                 same(sm.phi, s.phi_rad),
             "measurement differs from the message");

  const bool was_lost = in.ConsumeBool();
  const uint8_t f = crumbFlags(s, was_lost);
  using S = convoy_msgs::SnakeState;
  using B = convoy_msgs::Breadcrumb;
  FUZZ_CHECK((f & ~(B::FLAG_PARTIAL | B::FLAG_REACQUIRED)) == 0, "flags 0x%x", unsigned(f));
  FUZZ_CHECK(bool(f & B::FLAG_PARTIAL) == bool(s.flags & (S::FLAG_PARTIAL | S::FLAG_TOUCHES_BORDER)), "partial");
  FUZZ_CHECK(bool(f & B::FLAG_REACQUIRED) == (was_lost || (s.flags & S::FLAG_REACQUIRED)), "reacquired");

  const double age = pickDouble(in, -1, 2), max_age = pickDouble(in, 0, 1);
  const StateGate g = gateState(s, age, max_age);
  const StateGate ge = s.status != S::STATUS_TRACKING ? StateGate::NotTracking
                       : age > max_age                ? StateGate::TooOld
                                                      : StateGate::Ok;
  FUZZ_CHECK(g == ge, "gate %d, expected %d", int(g), int(ge));

  const double focal = pickDouble(in, 1, 5000);
  const Intrinsics n = nominalIntrinsics(focal, s.image_width, s.image_height);
  const double w = s.image_width > 0 ? s.image_width : kNominalImageWidthPx;
  const double h = s.image_height > 0 ? s.image_height : kNominalImageHeightPx;
  FUZZ_CHECK(same(n.fx, focal) && same(n.fy, focal), "focal length");
  FUZZ_CHECK(n.cx == (w - 1.0) / 2.0 && n.cy == (h - 1.0) / 2.0 && n.cx >= 0.0 && n.cx < w && n.cy >= 0.0 && n.cy < h,
             "principal point (%g, %g) in %g x %g", n.cx, n.cy, w, h);
  return 0;
}
