// HSV colour model (circular hue statistics, sigma floor, modes) and the zero-copy image view.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "convoy_tracking/colour_model.h"
#include "convoy_tracking/image_view.h"
#include "synthetic.h"

using namespace convoy_tracking;

TEST(Hsv, KnownColours)
{
  Hsv p = rgbToHsv(255, 0, 0);
  EXPECT_NEAR(p.h, 0, 1e-9);
  EXPECT_NEAR(p.s, 1, 1e-9);
  EXPECT_NEAR(p.v, 1, 1e-9);
  p = rgbToHsv(0, 128, 0);
  EXPECT_NEAR(p.h, 120, 1e-9);
  EXPECT_NEAR(p.v, 128 / 255.0, 1e-9);
  p = rgbToHsv(0, 0, 255);
  EXPECT_NEAR(p.h, 240, 1e-9);
  p = rgbToHsv(255, 0, 128);
  EXPECT_NEAR(p.h, 360 - 128 / 255.0 * 60, 1e-9);
  p = rgbToHsv(90, 90, 90);
  EXPECT_NEAR(p.s, 0, 1e-9);
}

TEST(ColourModel, CircularHueMeanAcrossZero)
{
  // left half hue ~350 deg, right half hue ~10 deg: the circular mean is ~0, not 180
  vpImage<vpRGBa> img(10, 20);
  for (unsigned y = 0; y < 10; ++y)
    for (unsigned x = 0; x < 20; ++x)
      img[y][x] = x < 10 ? vpRGBa(255, 0, 43) : vpRGBa(255, 43, 0);
  ColourModel m;
  std::string err;
  ASSERT_TRUE(learnColourModel(img, Roi{ 0, 0, 20, 10 }, ColourMode::Hsv, { { 3, 3, 3 } }, SigmaFloor(), &m, &err));
  const double d = std::min(m.mean.h, 360.0 - m.mean.h);
  EXPECT_LT(d, 0.5) << "mean hue " << m.mean.h;
  EXPECT_NEAR(m.sigma.h, 10.1, 0.5) << "circular std of +-10 deg";
  EXPECT_LT(m.eps(rgbToHsv(255, 0, 0)), 1.0);
  EXPECT_GT(m.eps(rgbToHsv(0, 255, 0)), 3.0) << "120 deg away at k sigma = 30 deg";
}

TEST(ColourModel, SigmaFloorOnUniformPatchAndModes)
{
  vpImage<vpRGBa> img(8, 8, vpRGBa(230, 40, 140, 255));
  ColourModel m;
  std::string err;
  SigmaFloor floor;
  ASSERT_TRUE(learnColourModel(img, Roi{ 0, 0, 8, 8 }, ColourMode::Hsv, { { 3, 3, 3 } }, floor, &m, &err));
  EXPECT_DOUBLE_EQ(m.sigma.h, floor.hue_deg);
  EXPECT_DOUBLE_EQ(m.sigma.s, floor.sat);
  EXPECT_DOUBLE_EQ(m.sigma.v, floor.val);
  EXPECT_NEAR(m.eps(rgbToHsv(230, 40, 140)), 0.0, 1e-9);
  // darker by 60 %: hsv mode rejects, hue-only accepts
  const Hsv dark = rgbToHsv(0.4 * 230, 0.4 * 40, 0.4 * 140);
  EXPECT_GT(m.eps(dark), 1.0);
  m.mode = ColourMode::HueOnly;
  EXPECT_LT(m.eps(dark), 1.0);
  // grey has no hue: never the target in a hue mode
  EXPECT_GT(m.eps(rgbToHsv(128, 128, 128)), 1.0);
  // value only sees brightness
  m.mode = ColourMode::ValueOnly;
  const Hsv same_value_other_hue = rgbToHsv(40, 230, 140);
  EXPECT_LT(m.eps(same_value_other_hue), 1.0);
}

TEST(Hsv, HueStaysBelow360)
{
  // found by fuzz_colour_model: a hue just below 0 wrapped to exactly 360
  const Hsv c = rgbToHsv(254.96109014726244, 0.0, 3.5250123132934963e-15);
  EXPECT_GE(c.h, 0.0);
  EXPECT_LT(c.h, 360.0);
}

TEST(ImageView, Rgba8IsZeroCopy)
{
  std::vector<std::uint8_t> buf(4 * 6 * 4);
  for (size_t i = 0; i < buf.size(); ++i)
    buf[i] = static_cast<std::uint8_t>(i);
  ImageView v;
  ASSERT_TRUE(v.set(buf.data(), buf.size(), 6, 4, 24, "rgba8")) << v.error();
  EXPECT_TRUE(v.zeroCopy());
  EXPECT_EQ(v.pixelAddress(), static_cast<const void*>(buf.data()));
  EXPECT_EQ(v.image()[1][2].R, buf[(1 * 6 + 2) * 4]);
  EXPECT_EQ(v.image()[3][5].A, buf[(3 * 6 + 5) * 4 + 3]);
}

TEST(ImageView, PaddedStepIsCopiedRowByRow)
{
  const unsigned w = 5, h = 3, step = 5 * 4 + 12;
  std::vector<std::uint8_t> buf(step * h, 0);
  for (unsigned y = 0; y < h; ++y)
    for (unsigned x = 0; x < w; ++x)
      buf[y * step + 4 * x] = static_cast<std::uint8_t>(10 * y + x);
  ImageView v;
  ASSERT_TRUE(v.set(buf.data(), buf.size(), w, h, step, "rgba8")) << v.error();
  EXPECT_FALSE(v.zeroCopy());
  EXPECT_NE(v.pixelAddress(), static_cast<const void*>(buf.data()));
  EXPECT_EQ(v.image()[2][4].R, 24);
}

TEST(ImageView, ConvertsRgbBgrMono)
{
  const std::vector<std::uint8_t> rgb{ 10, 20, 30, 40, 50, 60 };
  ImageView v;
  ASSERT_TRUE(v.set(rgb.data(), rgb.size(), 2, 1, 6, "rgb8"));
  EXPECT_EQ(v.image()[0][1].R, 40);
  EXPECT_EQ(v.image()[0][1].B, 60);
  ASSERT_TRUE(v.set(rgb.data(), rgb.size(), 2, 1, 6, "bgr8"));
  EXPECT_EQ(v.image()[0][1].R, 60);
  EXPECT_EQ(v.image()[0][1].B, 40);
  const std::vector<std::uint8_t> mono{ 7, 9, 0, 0, 11, 13, 0, 0 };  // step 4 for width 2
  ASSERT_TRUE(v.set(mono.data(), mono.size(), 2, 2, 4, "mono8"));
  EXPECT_EQ(v.image()[1][1].G, 13);
  EXPECT_FALSE(v.zeroCopy());
}

TEST(ImageView, RejectsBadImages)
{
  std::vector<std::uint8_t> buf(64, 0);
  ImageView v;
  EXPECT_FALSE(v.set(buf.data(), buf.size(), 0, 0, 0, "rgba8"));
  EXPECT_NE(v.error().find("empty"), std::string::npos) << v.error();
  EXPECT_FALSE(v.set(buf.data(), buf.size(), 2, 2, 8, "yuv422"));
  EXPECT_NE(v.error().find("unknown encoding"), std::string::npos) << v.error();
  EXPECT_FALSE(v.set(buf.data(), buf.size(), 4, 2, 8, "rgba8"));
  EXPECT_NE(v.error().find("step"), std::string::npos) << v.error();
  EXPECT_FALSE(v.set(buf.data(), buf.size(), 4, 8, 16, "rgba8"));
  EXPECT_NE(v.error().find("shorter"), std::string::npos) << v.error();
  EXPECT_EQ(v.image().getWidth(), 0u);
}

TEST(ImageView, RejectsAStepTimesHeightThatWrapsAround)
{
  // found by fuzz_image_view: step * height overflowed size_t, the check passed, and the rows were
  // read 2^62 bytes past the buffer (or a 16 GB view was allocated)
  std::vector<std::uint8_t> buf(64, 0);
  ImageView v;
  EXPECT_FALSE(v.set(buf.data(), buf.size(), 4, 4, std::size_t{ 1 } << 62, "rgba8"));
  EXPECT_NE(v.error().find("shorter"), std::string::npos) << v.error();
  EXPECT_EQ(v.image().getWidth(), 0u);
}

TEST(ImageView, RejectedFrameAfterAGoodOneLeavesAnEmptyView)
{
  // found by fuzz_image_view: the view kept the good frame's size without its pixels
  std::vector<std::uint8_t> buf(4 * 6 * 4, 7);
  ImageView v;
  ASSERT_TRUE(v.set(buf.data(), buf.size(), 6, 4, 24, "rgba8")) << v.error();
  EXPECT_FALSE(v.set(buf.data(), buf.size(), 6, 4, 24, "yuv422"));
  EXPECT_EQ(v.image().getWidth(), 0u);
  EXPECT_EQ(v.image().getHeight(), 0u);
  ASSERT_TRUE(v.set(buf.data(), buf.size(), 3, 2, 12, "rgb8")) << v.error();  // converted
  EXPECT_FALSE(v.set(buf.data(), 4, 3, 2, 12, "rgb8"));
  EXPECT_EQ(v.image().getWidth(), 0u);
  EXPECT_EQ(v.image().getHeight(), 0u);
  ASSERT_TRUE(v.set(buf.data(), buf.size(), 6, 4, 24, "rgba8")) << v.error();  // and usable again
  EXPECT_EQ(v.image()[3][5].R, 7);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
