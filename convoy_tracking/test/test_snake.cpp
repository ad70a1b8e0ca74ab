// The statistical pressure snake on synthetic images (anti-aliased filled polygons).
#include <cmath>
#include <limits>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <sys/mman.h>
#include <unistd.h>

#include "convoy_tracking/snake.h"
#include "synthetic.h"

using namespace convoy_tracking;
using namespace convoy_tracking_test;

namespace
{
const double kCentroidTolPx = 0.5;
const double kAreaTol = 0.03;  // relative (the corners are rounded by a finite number of points)
const double kAngleTolRad = 0.5 * M_PI / 180.0;

/// Centroid difference allowed between yuv422 and rgba8 tracking of the same scene: the pair-shared
/// chroma moves a vertical edge by at most half a pair (1 px) on one side, so the centroid by 0.5 px.
const double kYuvCentroidTolPx = 0.5;
/// Vertically yuv422 has full resolution: only the YUV quantisation (measured: 0.03 px).
const double kYuvCentroidYTolPx = 0.1;

/// A plate moving right and down, rotating, with noise: the frames every layout test tracks.
std::vector<vpImage<vpRGBa>> movingPlate(int n)
{
  std::vector<vpImage<vpRGBa>> frames;
  for (int f = 0; f < n; ++f)
    frames.push_back(targetImage(640, 480, Eigen::Vector2d(300 + 1.3 * f, 220 + 0.6 * f), 100, 67, 0.01 * f, 16.0, 1.0,
                                 2.0, 300 + f));
  return frames;
}

ColourModel pinkModel(const SnakeParams& p)
{
  Hsv sigma;
  sigma.h = 3.0;
  sigma.s = 0.05;
  sigma.v = 0.05;
  ColourModel m = makeColourModel(rgbToHsv(kPink[0], kPink[1], kPink[2]), sigma, p.mode, p.gains, p.sigma_floor);
  m.min_saturation = p.min_saturation;
  return m;
}

Roi roiAround(const Eigen::Vector2d& c, double w, double h, double shrink)
{
  return Roi{ static_cast<int>(c.x() - w / 2 + shrink), static_cast<int>(c.y() - h / 2 + shrink),
              static_cast<int>(w - 2 * shrink), static_cast<int>(h - 2 * shrink) };
}
}  // namespace

TEST(Snake, ConvergesOnRectangle)
{
  const Eigen::Vector2d c(320.3, 241.7);
  const double w = 120, h = 80;
  auto img = targetImage(640, 480, c, w, h, 0.0, 15.0, 1.0, 2.0, 7);
  Snake snake;
  std::string err;
  ASSERT_TRUE(snake.initFromRoi(img, roiAround(c, w, h, 15), &err)) << err;
  SnakeResult r;
  for (int f = 0; f < 10; ++f)
    r = snake.track(img);
  ASSERT_EQ(r.status, SnakeStatus::Tracking) << reasonName(r.reason);
  EXPECT_NEAR(r.moments.xc, c.x(), kCentroidTolPx);
  EXPECT_NEAR(r.moments.yc, c.y(), kCentroidTolPx);
  EXPECT_NEAR(r.moments.m00, w * h, kAreaTol * w * h);
  EXPECT_NEAR(r.moments.l, w / 2, 0.02 * w / 2);
  EXPECT_NEAR(r.moments.h, h / 2, 0.02 * h / 2);
  EXPECT_NEAR(r.moments.phi, 0.0, kAngleTolRad);
  EXPECT_LT(signedArea(r.contour), 0.0) << "contour must be counter-clockwise on screen";
  EXPECT_LE(r.iterations, snake.params().max_iterations);
}

TEST(Snake, FollowsRotatedMovingRectangle)
{
  Snake snake;
  const double w = 90, h = 60;
  Eigen::Vector2d c(300, 220);
  auto img0 = targetImage(640, 480, c, w, h, 0.0, 15.0, 1.0, 2.0, 1);
  std::string err;
  ASSERT_TRUE(snake.initFromRoi(img0, roiAround(c, w, h, 10), &err)) << err;
  for (int i = 0; i < 5; ++i)
    snake.track(img0);
  for (int f = 1; f <= 30; ++f)
  {
    c += Eigen::Vector2d(1.5, -0.7);
    const double a = 0.6 * f * M_PI / 180.0;
    auto img = targetImage(640, 480, c, w, h, a, 15.0, 1.0, 2.0, 100 + f);
    const SnakeResult r = snake.track(img);
    ASSERT_EQ(r.status, SnakeStatus::Tracking) << "frame " << f << ": " << reasonName(r.reason);
    if (f == 30)
    {
      EXPECT_NEAR(r.moments.xc, c.x(), kCentroidTolPx);
      EXPECT_NEAR(r.moments.yc, c.y(), kCentroidTolPx);
      EXPECT_NEAR(r.moments.phi, a, 1.0 * M_PI / 180.0);
      EXPECT_NEAR(r.moments.m00, w * h, kAreaTol * w * h);
    }
  }
}

TEST(Snake, HueOnlyTracksThroughBrightnessDrop)
{
  SnakeParams p;
  p.mode = ColourMode::HueOnly;
  Snake snake(p);
  const Eigen::Vector2d c(320, 240);
  auto img0 = targetImage(640, 480, c, 90, 60, 0.0, 15.0, 1.0, 2.0, 3);
  std::string err;
  ASSERT_TRUE(snake.initFromRoi(img0, roiAround(c, 90, 60, 10), &err)) << err;
  for (int f = 0; f <= 30; ++f)
  {
    const double gain = 1.0 - 0.6 * f / 30.0;
    auto img = targetImage(640, 480, c, 90, 60, 0.0, 15.0, gain, 2.0, 10 + f);
    const SnakeResult r = snake.track(img);
    ASSERT_EQ(r.status, SnakeStatus::Tracking) << "gain " << gain << ": " << reasonName(r.reason);
    EXPECT_NEAR(r.moments.xc, c.x(), 1.0);
  }
  // the full HSV model loses the same target at 40 % brightness: the value channel no longer matches
  Snake hsv;
  ASSERT_TRUE(hsv.initFromRoi(img0, roiAround(c, 90, 60, 10), &err));
  hsv.track(img0);
  auto dark = targetImage(640, 480, c, 90, 60, 0.0, 15.0, 0.4, 2.0, 99);
  EXPECT_EQ(hsv.track(dark).status, SnakeStatus::Lost);
}

TEST(Snake, HsvModelFollowsSlowLightingDriftOnlyWithAdaptation)
{
  const Eigen::Vector2d c(160, 120);
  auto run = [&](double adapt_rate) {
    SnakeParams p;
    p.adapt_rate = adapt_rate;
    Snake snake(p);
    auto img0 = targetImage(320, 240, c, 75, 50, 0.0, 12.0, 1.0, 2.0, 3);
    std::string err;
    EXPECT_TRUE(snake.initFromRoi(img0, roiAround(c, 75, 50, 8), &err)) << err;
    int lost = 0;
    for (int f = 0; f <= 100; ++f)  // brightness 100 % -> 60 % (the corner_obstacle scenario's dip)
    {
      auto img = targetImage(320, 240, c, 75, 50, 0.0, 12.0, 1.0 - 0.4 * f / 100.0, 2.0, 50 + f);
      lost += snake.track(img).status == SnakeStatus::Lost ? 1 : 0;
    }
    return lost;
  };
  EXPECT_EQ(run(0.2), 0) << "with the S/V adaptation the hsv model follows the drift";
  EXPECT_GT(run(0.0), 0) << "without it the value channel stops matching (the test can fail)";
}

TEST(Snake, LostWithinOneFrameWhenRemovedAndReacquired)
{
  Snake snake;
  const Eigen::Vector2d c(320, 240);
  auto img = targetImage(640, 480, c, 90, 60, 0.0, 15.0, 1.0, 2.0, 5);
  std::string err;
  ASSERT_TRUE(snake.initFromRoi(img, roiAround(c, 90, 60, 10), &err)) << err;
  for (int i = 0; i < 5; ++i)
    ASSERT_EQ(snake.track(img).status, SnakeStatus::Tracking);
  auto empty = plainImage(640, 480, kGrey);
  applyGainNoise(empty, 1.0, 2.0, 6);
  SnakeResult r = snake.track(empty);
  EXPECT_EQ(r.status, SnakeStatus::Lost);
  EXPECT_NE(r.reason, LostReason::None);
  EXPECT_NEAR(r.moments.xc, c.x(), 1.0) << "lost results keep the last good moments";
  EXPECT_EQ(snake.track(empty).status, SnakeStatus::Lost);
  // comes back where it was: the last known target, at once
  auto back = targetImage(640, 480, c, 90, 60, 0.0, 15.0, 1.0, 2.0, 8);
  r = snake.track(back);
  ASSERT_EQ(r.status, SnakeStatus::Tracking) << reasonName(r.reason);
  EXPECT_TRUE(r.flags & kFlagReacquired);
  EXPECT_NEAR(r.moments.xc, c.x(), 1.0);
  EXPECT_NEAR(r.moments.yc, c.y(), 1.0);
}

// ---- target identity ------------------------------------------------------------------------
namespace
{
/// Two identical plates: the tracked one at `a`, another at `b` (either may be absent).
vpImage<vpRGBa> twoPlates(const Eigen::Vector2d* a, const Eigen::Vector2d* b, double wa, double wb, unsigned seed)
{
  auto img = plainImage(640, 480, kGrey);
  for (const auto& [c, w] : { std::make_pair(a, wa), std::make_pair(b, wb) })
    if (c)
    {
      fillPolygon(img, rectangle(*c, w + 30, w * 2.0 / 3.0 + 30, 0.0), kGreen);
      fillPolygon(img, rectangle(*c, w, w * 2.0 / 3.0, 0.0), kPink);
    }
  applyGainNoise(img, 1.0, 2.0, seed);
  return img;
}
}  // namespace

TEST(SnakeIdentity, ATrackNeverJumpsToAnotherPlateInOneFrame)
{
  // the vehicle ahead's plate (large, centre) is tracked; the identical plate of the vehicle beyond
  // it stands aside (small). Then the tracked plate is hidden: the snake must not take the other.
  SnakeParams p;
  Snake snake(p);
  const Eigen::Vector2d a(320, 240), b(520, 200);
  auto both = twoPlates(&a, &b, 90, 30, 3);
  std::string err;
  ASSERT_TRUE(snake.initFromRoi(both, roiAround(a, 90, 60, 10), &err)) << err;
  for (int i = 0; i < 5; ++i)
  {
    const SnakeResult r = snake.track(both);
    ASSERT_EQ(r.status, SnakeStatus::Tracking);
    ASSERT_NEAR(r.moments.xc, a.x(), 2.0) << "on the near plate";
  }
  auto other = twoPlates(nullptr, &b, 90, 30, 4);
  SnakeResult r = snake.track(other);
  EXPECT_EQ(r.status, SnakeStatus::Lost) << "the frame the track fails is lost, not the other plate: "
                                         << statusName(r.status);
  // the other plate is a candidate, never the target before confirm_frames frames of it
  int tracking_on_b = 0, acquiring = 0;
  for (int f = 0; f < p.confirm_frames + 3; ++f)
  {
    r = snake.track(other);
    if (r.status == SnakeStatus::Acquiring)
    {
      ++acquiring;
      EXPECT_EQ(tracking_on_b, 0) << "acquiring after tracking";
    }
    if (r.status == SnakeStatus::Tracking)
    {
      EXPECT_NEAR(r.moments.xc, b.x(), 2.0);
      EXPECT_EQ(static_cast<bool>(r.flags & kFlagReacquired), tracking_on_b == 0) << "flagged on the first frame only";
      ++tracking_on_b;
    }
  }
  EXPECT_EQ(acquiring, p.confirm_frames - 1) << "confirmed on its confirm_frames-th frame";
  EXPECT_EQ(tracking_on_b, 3 + 1);
}

TEST(SnakeIdentity, AnAreaJumpIsNotTheSameTarget)
{
  // the contour's plate is replaced in one frame by a much smaller one at the same place (the
  // issue's 4950 -> 156 px^2): not the same target
  Snake snake;
  const Eigen::Vector2d a(320, 240);
  auto big = twoPlates(&a, nullptr, 90, 0, 5);
  std::string err;
  ASSERT_TRUE(snake.initFromRoi(big, roiAround(a, 90, 60, 10), &err)) << err;
  for (int i = 0; i < 4; ++i)
    ASSERT_EQ(snake.track(big).status, SnakeStatus::Tracking);
  auto small = twoPlates(&a, nullptr, 18, 0, 6);
  const SnakeResult r = snake.track(small);
  EXPECT_NE(r.status, SnakeStatus::Tracking) << "area " << r.moments.m00 << " px^2 after ~5400: a jump";
}

TEST(SnakeIdentity, SmallFramesToFrameChangesKeepTracking)
{
  // approach and turn: the area grows 3 % and the centroid moves 8 px a frame: the same target throughout
  Snake snake;
  Eigen::Vector2d c(300, 240);
  double w = 60;
  auto img = twoPlates(&c, nullptr, w, 0, 7);
  std::string err;
  ASSERT_TRUE(snake.initFromRoi(img, roiAround(c, w, w * 2 / 3, 8), &err)) << err;
  for (int f = 0; f < 20; ++f)
  {
    c.x() += 8.0;
    w *= 1.015;
    img = twoPlates(&c, nullptr, w, 0, 100 + f);
    const SnakeResult r = snake.track(img);
    ASSERT_EQ(r.status, SnakeStatus::Tracking) << "frame " << f << ": " << reasonName(r.reason);
  }
}

TEST(SnakeIdentity, ACandidateElsewhereIsConfirmedBeforeItCounts)
{
  SnakeParams p;
  p.confirm_frames = 3;
  Snake snake(p);
  const Eigen::Vector2d a(320, 240), far(120, 380);
  auto img = twoPlates(&a, nullptr, 90, 0, 8);
  std::string err;
  ASSERT_TRUE(snake.initFromRoi(img, roiAround(a, 90, 60, 10), &err)) << err;
  snake.track(img);
  auto empty = twoPlates(nullptr, nullptr, 0, 0, 9);
  EXPECT_EQ(snake.track(empty).status, SnakeStatus::Lost);
  auto there = twoPlates(&far, nullptr, 90, 0, 10);
  EXPECT_EQ(snake.track(there).status, SnakeStatus::Acquiring) << "230 px from where it was lost";
  EXPECT_EQ(snake.track(there).status, SnakeStatus::Acquiring);
  const SnakeResult r = snake.track(there);
  EXPECT_EQ(r.status, SnakeStatus::Tracking);
  EXPECT_NEAR(r.moments.xc, far.x(), 2.0);
}

TEST(SnakeIdentity, TheReacquireRadiusGrowsWithTheFramesLost)
{
  SnakeParams p;
  p.reacquire_radius_px = 20.0;
  p.reacquire_radius_growth_px = 10.0;
  Snake snake(p);
  // 45 px away: beyond the radius of 2 frames lost (40 px), within that of 3 (50 px); exactly 50 px was
  // a coin toss on the converged centroids (it passed while the reacquired contour had not converged)
  const Eigen::Vector2d a(320, 240), moved(365, 240);
  auto img = twoPlates(&a, nullptr, 60, 0, 11);
  std::string err;
  ASSERT_TRUE(snake.initFromRoi(img, roiAround(a, 60, 40, 8), &err)) << err;
  snake.track(img);
  auto empty = twoPlates(nullptr, nullptr, 0, 0, 12);
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(snake.track(empty).status, SnakeStatus::Lost);
  // after 3 frames lost the radius is 20 + 3 x 10 = 50 px: the plate 45 px away is the target again
  const SnakeResult r = snake.track(twoPlates(&moved, nullptr, 60, 0, 13));
  EXPECT_EQ(r.status, SnakeStatus::Tracking) << statusName(r.status) << ", centroid x " << r.moments.xc;
}

TEST(SnakeIdentity, AnEdgeOnPlateThatShakesIsSearchedAsFarAsTheReacquireRadius)
{
  // the plate seen almost edge-on (80 deg yaw: 10 x 34 px) jumps sideways in one frame by more than
  // its width (a shaking camera: 0.9 deg in a frame is 13 px), so the contour loses it; it is still
  // within the reacquire radius, where a candidate is the target again at once. The search on that
  // frame must reach it: it used to cover only half the box around it (5 px) and the frame was lost.
  SnakeParams p;
  Snake snake(p);
  const double w = 10.0, h = 34.0, jump_px = 16.0;
  ASSERT_LT(jump_px + w, p.reacquire_radius_px) << "the test's jump is inside the radius";
  ASSERT_LT(jump_px, p.max_centroid_jump_px);
  auto thin = [&](const Eigen::Vector2d& c, unsigned seed) {
    auto img = plainImage(640, 480, kGrey);
    fillPolygon(img, rectangle(c, w + 30, h + 30, 0.0), kGreen);
    fillPolygon(img, rectangle(c, w, h, 0.0), kPink);
    applyGainNoise(img, 1.0, 2.0, seed);
    return img;
  };
  Eigen::Vector2d c(320, 240);
  auto img = thin(c, 21);
  std::string err;
  ASSERT_TRUE(snake.initFromRoi(img, roiAround(c, w, h, 2), &err)) << err;
  for (int i = 0; i < 5; ++i)
    ASSERT_EQ(snake.track(img).status, SnakeStatus::Tracking) << "the thin plate itself is tracked";
  for (int k = 0; k < 6; ++k)
  {
    c.x() += (k % 2 ? -jump_px : jump_px);  // right, back, right...
    const SnakeResult r = snake.track(thin(c, 22 + k));
    ASSERT_EQ(r.status, SnakeStatus::Tracking)
        << "jump " << k << ": " << statusName(r.status) << ", " << reasonName(r.reason);
    EXPECT_NEAR(r.moments.xc, c.x(), 1.0);
  }
  // the other side of the rule: a plate beyond the radius is not taken on that frame
  c.x() += p.reacquire_radius_px + 20.0;
  EXPECT_NE(snake.track(thin(c, 40)).status, SnakeStatus::Tracking) << "80 px away: not the same target at once";
}

TEST(Snake, LeavingTheFrameIsReportedLost)
{
  Snake snake;
  Eigen::Vector2d c(320, 240);
  auto img = targetImage(640, 480, c, 90, 60, 0.0, 15.0, 1.0, 2.0, 5);
  std::string err;
  ASSERT_TRUE(snake.initFromRoi(img, roiAround(c, 90, 60, 10), &err));
  snake.track(img);
  bool touched = false;
  int lost_frame = -1;
  for (int f = 0; f < 40 && lost_frame < 0; ++f)
  {
    c.x() += 12;
    auto moved = targetImage(640, 480, c, 90, 60, 0.0, 15.0, 1.0, 2.0, 20 + f);
    const SnakeResult r = snake.track(moved);
    if (r.status == SnakeStatus::Tracking && (r.flags & kFlagTouchesBorder))
      touched = true;
    if (r.status == SnakeStatus::Lost)
      lost_frame = f;
    // once the plate is fully out of the image, it must be lost on that very frame
    if (c.x() - 45 > 640)
    {
      ASSERT_EQ(r.status, SnakeStatus::Lost) << "plate out of the image at frame " << f;
    }
  }
  EXPECT_TRUE(touched) << "touching the border is flagged while partly visible";
  ASSERT_GE(lost_frame, 0);
}

TEST(Snake, AutoAcquiresFromAGivenColourModel)
{
  Snake snake;
  Hsv mean = rgbToHsv(kPink[0], kPink[1], kPink[2]);
  Hsv sigma;
  snake.setColourModel(makeColourModel(mean, sigma, ColourMode::Hsv, { { 3, 3, 3 } }, SigmaFloor()));
  const Eigen::Vector2d c(400, 100);
  auto img = targetImage(640, 480, c, 75, 50, 0.2, 12.0, 1.0, 2.0, 11);
  SnakeResult r = snake.track(img);
  ASSERT_EQ(r.status, SnakeStatus::Tracking) << reasonName(r.reason);
  r = snake.track(img);
  EXPECT_NEAR(r.moments.xc, c.x(), kCentroidTolPx);
  EXPECT_NEAR(r.moments.yc, c.y(), kCentroidTolPx);
}

TEST(Snake, PartialOcclusionIsFlagged)
{
  Snake snake;
  const Eigen::Vector2d c(320, 240);
  const double w = 90, h = 60;
  auto img = targetImage(640, 480, c, w, h, 0.0, 15.0, 1.0, 2.0, 5);
  std::string err;
  ASSERT_TRUE(snake.initFromRoi(img, roiAround(c, w, h, 10), &err));
  for (int i = 0; i < 5; ++i)
    snake.track(img);
  // a grey occluder over the right 30 % of the plate
  auto occ = targetImage(640, 480, c, w, h, 0.0, 15.0, 1.0, 0.0, 5);
  fillPolygon(occ, rectangle(Eigen::Vector2d(c.x() + 0.35 * w + 30, c.y()), 0.3 * w + 60, h + 80, 0.0), kGrey);
  applyGainNoise(occ, 1.0, 2.0, 77);
  SnakeResult r;
  for (int i = 0; i < 3; ++i)
    r = snake.track(occ);
  ASSERT_EQ(r.status, SnakeStatus::Tracking) << reasonName(r.reason);
  EXPECT_TRUE(r.flags & kFlagPartial);
  EXPECT_NEAR(r.moments.m00, 0.7 * w * h, 0.05 * w * h);
}

TEST(Snake, BadInput)
{
  Snake snake;
  vpImage<vpRGBa> empty;
  EXPECT_EQ(snake.track(empty).reason, LostReason::NoModel) << "no model yet: idle";
  auto img = targetImage(320, 240, Eigen::Vector2d(160, 120), 60, 40, 0.0, 10.0);
  std::string err;
  EXPECT_FALSE(snake.initFromRoi(img, Roi{ 10, 10, 0, 20 }, &err));
  EXPECT_NE(err.find("zero area"), std::string::npos) << err;
  EXPECT_FALSE(snake.initFromRoi(img, Roi{ 300, 10, 50, 20 }, &err));
  EXPECT_NE(err.find("not inside"), std::string::npos) << err;
  EXPECT_FALSE(snake.initFromRoi(img, Roi{ -5, 10, 20, 20 }, &err));
  EXPECT_FALSE(snake.initFromRoi(empty, Roi{ 0, 0, 5, 5 }, &err));
  ASSERT_TRUE(snake.initFromRoi(img, Roi{ 140, 105, 40, 30 }, &err)) << err;
  const SnakeResult r = snake.track(empty);
  EXPECT_EQ(r.status, SnakeStatus::Lost);
  EXPECT_EQ(r.reason, LostReason::BadImage);
  EXPECT_EQ(snake.track(img).status, SnakeStatus::Tracking) << "recovers on the next good image";
}

TEST(Snake, RoiNearTheIntLimitIsRejected)
{
  // found by fuzz_colour_model: x + w overflowed an int, so the ROI passed as "inside"
  Snake snake;
  auto img = targetImage(320, 240, Eigen::Vector2d(160, 120), 60, 40, 0.0, 10.0);
  std::string err;
  const int big = std::numeric_limits<int>::max();
  EXPECT_FALSE(snake.initFromRoi(img, Roi{ big - 5, 10, 50, 20 }, &err));
  EXPECT_NE(err.find("not inside"), std::string::npos) << err;
  EXPECT_FALSE(snake.initFromRoi(img, Roi{ 10, big - 5, 50, 20 }, &err));
  EXPECT_NE(err.find("not inside"), std::string::npos) << err;
  // found by fuzz_snake: the shrunk inner ROI (x + w / 10) overflowed before the ROI was checked
  EXPECT_FALSE(snake.initFromRoi(img, Roi{ big, big, 40, 40 }, &err));
  EXPECT_NE(err.find("not inside"), std::string::npos) << err;
  EXPECT_FALSE(snake.tracking());
}

TEST(Snake, CoarseSearchBoxStaysInsideTheImage)
{
  // found by fuzz_snake: the last grid column / row is sampled at the image edge, but the box
  // reached a whole step past it (a 7 px image gave a box from x 3 to 9)
  SnakeParams p;
  p.search_step_px = 6;
  p.min_search_cells = 1;
  Snake snake(p);
  snake.setColourModel(
      makeColourModel(rgbToHsv(kPink[0], kPink[1], kPink[2]), Hsv(), ColourMode::Hsv, { { 3, 3, 3 } }, SigmaFloor()));
  for (unsigned size : { 7u, 8u, 13u, 40u })
  {
    const vpImage<vpRGBa> img = plainImage(size, size + 1, kPink);
    Roi found;
    ASSERT_TRUE(snake.coarseSearch(img, Roi(), &found)) << size;
    EXPECT_GE(found.x, 0);
    EXPECT_GE(found.y, 0);
    EXPECT_LE(found.x + found.w, static_cast<int>(img.getWidth())) << size;
    EXPECT_LE(found.y + found.h, static_cast<int>(img.getHeight())) << size;
  }
}

TEST(SnakeEncodings, EveryRgbLayoutAndStepGivesTheSameContourAsTheViSPImage)
{
  const std::vector<vpImage<vpRGBa>> frames = movingPlate(12);
  SnakeParams p;
  Snake reference(p);
  reference.setColourModel(pinkModel(p));
  std::vector<SnakeResult> expected;
  for (const auto& f : frames)
    expected.push_back(reference.track(f));
  ASSERT_EQ(expected.back().status, SnakeStatus::Tracking);
  for (const std::string e : { "rgba8", "bgra8", "rgb8", "bgr8" })
    for (const std::size_t padding : { 0u, 12u })
    {
      Snake snake(p);
      snake.setColourModel(pinkModel(p));
      for (size_t k = 0; k < frames.size(); ++k)
      {
        std::size_t step = 0;
        const std::vector<std::uint8_t> buf = encodeAs(frames[k], e, padding, &step);
        ImageView v;
        ASSERT_TRUE(v.set(buf.data(), buf.size(), 640, 480, step, e)) << v.error();
        const SnakeResult r = snake.track(v);
        // the same pixel values through another reader: the same arithmetic, the same contour
        ASSERT_EQ(r.status, expected[k].status) << e << " padding " << padding << " frame " << k;
        ASSERT_EQ(r.contour.size(), expected[k].contour.size()) << e << " padding " << padding << " frame " << k;
        EXPECT_NEAR(r.moments.xc, expected[k].moments.xc, 1e-9) << e << " padding " << padding << " frame " << k;
        EXPECT_NEAR(r.moments.yc, expected[k].moments.yc, 1e-9) << e << " padding " << padding << " frame " << k;
        EXPECT_NEAR(r.moments.m00, expected[k].moments.m00, 1e-6) << e << " padding " << padding << " frame " << k;
        EXPECT_EQ(r.iterations, expected[k].iterations) << e << " padding " << padding << " frame " << k;
      }
    }
}

TEST(SnakeEncodings, Yuv422TracksTheSamePlate)
{
  const std::vector<vpImage<vpRGBa>> frames = movingPlate(12);
  SnakeParams p;
  for (const std::string e : { "yuv422", "yuv422_yuy2" })
  {
    Snake reference(p), snake(p);
    reference.setColourModel(pinkModel(p));
    snake.setColourModel(pinkModel(p));
    for (size_t k = 0; k < frames.size(); ++k)
    {
      std::size_t step = 0;
      const std::vector<std::uint8_t> buf = encodeAs(frames[k], e, 4, &step);
      ImageView v;
      ASSERT_TRUE(v.set(buf.data(), buf.size(), 640, 480, step, e)) << v.error();
      const SnakeResult want = reference.track(frames[k]), r = snake.track(v);
      ASSERT_EQ(r.status, SnakeStatus::Tracking) << e << " frame " << k << ": " << reasonName(r.reason);
      EXPECT_NEAR(r.moments.xc, want.moments.xc, kYuvCentroidTolPx) << e << " frame " << k;
      EXPECT_NEAR(r.moments.yc, want.moments.yc, kYuvCentroidYTolPx) << e << " frame " << k;
      EXPECT_NEAR(r.moments.h, want.moments.h, 0.02 * want.moments.h) << e << " frame " << k;
      EXPECT_NEAR(r.moments.l, want.moments.l, 0.02 * want.moments.l) << e << " frame " << k;
    }
  }
}

TEST(SnakeEncodings, Mono8InValueModeFromAnRoi)
{
  const std::vector<vpImage<vpRGBa>> frames = movingPlate(12);
  SnakeParams p;
  p.mode = ColourMode::ValueOnly;
  Snake snake(p);
  for (size_t k = 0; k < frames.size(); ++k)
  {
    std::size_t step = 0;
    const std::vector<std::uint8_t> buf = encodeAs(frames[k], "mono8", 0, &step);
    ImageView v;
    ASSERT_TRUE(v.set(buf.data(), buf.size(), 640, 480, step, "mono8")) << v.error();
    ASSERT_NE(v.monoImage(), nullptr) << "mono8 rows without padding are a vpImage<unsigned char>";
    std::string err;
    if (k == 0)
    {
      ASSERT_TRUE(snake.initFromRoi(v, roiAround(Eigen::Vector2d(300, 220), 100, 67, 15), &err)) << err;
    }
    const SnakeResult r = snake.track(v);
    ASSERT_EQ(r.status, SnakeStatus::Tracking) << "frame " << k << ": " << reasonName(r.reason);
    if (k + 1 == frames.size())
    {
      EXPECT_NEAR(r.moments.xc, 300 + 1.3 * k, kCentroidTolPx);
      EXPECT_NEAR(r.moments.yc, 220 + 0.6 * k, kCentroidTolPx);
    }
  }
}

// The snake reads only pixels near its contour: with every row of a bgr8 frame on its own page and
// every page farther than 60 px from the plate made unreadable (PROT_NONE), a tracking frame still
// runs (a read of any other row would kill the test with SIGSEGV). The acquisition frame (the coarse
// search reads a grid over the whole image) runs before the pages are protected.
TEST(SnakeEncodings, ATrackingFrameReadsOnlyRowsNearTheContour)
{
  const long page = sysconf(_SC_PAGESIZE);
  ASSERT_GE(page, 640 * 3) << "needs a page of at least one bgr8 row";
  const std::size_t step = static_cast<std::size_t>(page);
  const std::size_t bytes = step * 480;
  void* mem = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  ASSERT_NE(mem, MAP_FAILED);
  std::uint8_t* buf = static_cast<std::uint8_t*>(mem);
  const Eigen::Vector2d c(320, 240);
  const double w = 100, h = 67;
  const auto frame = targetImage(640, 480, c, w, h, 0.0, 16.0, 1.0, 2.0, 9);
  std::size_t packed_step = 0;
  const std::vector<std::uint8_t> bgr = encodeAs(frame, "bgr8", 0, &packed_step);
  for (int y = 0; y < 480; ++y)
    std::memcpy(buf + y * step, bgr.data() + y * packed_step, packed_step);
  SnakeParams p;
  Snake snake(p);
  snake.setColourModel(pinkModel(p));
  ImageView v;
  ASSERT_TRUE(v.set(buf, bytes, 640, 480, step, "bgr8")) << v.error();
  ASSERT_EQ(snake.track(v).status, SnakeStatus::Tracking) << "acquisition";
  ASSERT_EQ(snake.track(v).status, SnakeStatus::Tracking);
  const int margin = 60, y0 = static_cast<int>(c.y() - h / 2 - 16 - margin),
            y1 = static_cast<int>(c.y() + h / 2 + 16 + margin);
  ASSERT_EQ(mprotect(buf, y0 * step, PROT_NONE), 0);
  ASSERT_EQ(mprotect(buf + (y1 + 1) * step, (479 - y1) * step, PROT_NONE), 0);
  SnakeResult r;
  for (int k = 0; k < 5; ++k)
    r = snake.track(v);
  EXPECT_EQ(r.status, SnakeStatus::Tracking);
  EXPECT_NEAR(r.moments.yc, c.y(), kCentroidTolPx);
  mprotect(buf, bytes, PROT_READ | PROT_WRITE);
  munmap(mem, bytes);
}

TEST(Snake, ParamsValidateNamesTheParameter)
{
  SnakeParams p;
  EXPECT_EQ(p.validate(), "");
  p.spacing_px = 0.0;
  EXPECT_NE(p.validate().find("spacing_px"), std::string::npos);
  p = SnakeParams();
  p.gains[1] = std::nan("");
  EXPECT_NE(p.validate().find("gain_sat"), std::string::npos);
  p = SnakeParams();
  p.max_points = 3;
  EXPECT_NE(p.validate().find("max_points"), std::string::npos);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
