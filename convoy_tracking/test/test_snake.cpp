// The statistical pressure snake on synthetic images (anti-aliased filled polygons).
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "convoy_tracking/snake.h"
#include "synthetic.h"

using namespace convoy_tracking;
using namespace convoy_tracking_test;

namespace
{
const double kCentroidTolPx = 0.5;
const double kAreaTol = 0.03;  // relative (the corners are rounded by a finite number of points)
const double kAngleTolRad = 0.5 * M_PI / 180.0;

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
  // comes back elsewhere
  const Eigen::Vector2d c2(150, 330);
  auto back = targetImage(640, 480, c2, 90, 60, 0.0, 15.0, 1.0, 2.0, 8);
  r = snake.track(back);
  ASSERT_EQ(r.status, SnakeStatus::Tracking) << reasonName(r.reason);
  EXPECT_TRUE(r.flags & kFlagReacquired);
  EXPECT_NEAR(r.moments.xc, c2.x(), 1.0);
  EXPECT_NEAR(r.moments.yc, c2.y(), 1.0);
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
  snake.setColourModel(makeColourModel(rgbToHsv(kPink[0], kPink[1], kPink[2]), Hsv(), ColourMode::Hsv,
                                       { { 3, 3, 3 } }, SigmaFloor()));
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
