// HSV colour model: conversion, circular hue statistics, sigma floor, modes.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "convoy_tracking/colour_model.h"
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

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
