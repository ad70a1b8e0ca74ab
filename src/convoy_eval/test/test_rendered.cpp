// The snake on frames rendered by the sim's camera model (convoy_sim_render), and the thesis's
// statements about the switching depth rule (Sec 3.2.2, Fig 3.8-3.9) through the real snake.
#include <cmath>

#include <gtest/gtest.h>

#include "eval_common.h"

using namespace convoy_tracking;
using namespace convoy_tracking_eval;

namespace
{
const double kDeg = M_PI / 180.0;
}

TEST(Rendered, AccurateOnAYawedRolledPlateOverDistractors)
{
  convoy_sim::PlateShot shot;
  shot.camera = camera(640, 480);
  shot.background = convoy_sim::PlateShot::Background::Distractors;
  shot.noise_std = 2.0;
  shot.seed = 21;
  SnakeParams p;
  Snake snake(p);
  snake.setColourModel(targetColourModel(p));
  ImageView view;
  for (int f = 0; f < 6; ++f)
  {
    shot.T_camera_plate = convoy_sim::plateFacingCamera(1.1, 30 * kDeg, 2 * kDeg, 10 * kDeg, 0.08 + 0.005 * f, -0.02);
    shot.frame_index = f;
    convoy_sim::PlateGroundTruth gt;
    const convoy_sim::RgbaImage img = convoy_sim::renderPlateShot(shot, &gt);
    ASSERT_TRUE(view.set(img.data.data(), img.data.size(), img.width, img.height, img.step, "rgba8"));
    ASSERT_TRUE(view.zeroCopy());
    const SnakeResult r = snake.track(view);
    ASSERT_EQ(r.status, SnakeStatus::Tracking) << "frame " << f << ": " << reasonName(r.reason);
    if (f < 2)
      continue;
    const Errors e = compare(r.moments, truthMoments(gt));
    EXPECT_LT(e.centroid_px, 0.5) << "frame " << f;
    EXPECT_LT(e.area_rel, 0.02) << "frame " << f;
    EXPECT_LT(e.phi_deg, 0.5) << "frame " << f;
    EXPECT_LT(e.l_rel, 0.02) << "frame " << f;
    EXPECT_LT(e.h_rel, 0.02) << "frame " << f;
  }
}

TEST(DepthStudy, SwitchingErrorNearZeroForPureYawUpTo80)
{
  DepthStudy study(1.0, 2.0);
  for (double yaw = 0; yaw <= 80; yaw += 20)
  {
    const DepthPoint p = study.run(yaw, 0, 0);
    ASSERT_TRUE(p.tracked) << "yaw " << yaw;
    EXPECT_LT(std::fabs(p.err_switch), 0.02) << "yaw " << yaw << " deg (snake)";
    EXPECT_LT(std::fabs(p.an_err_switch), 0.02) << "yaw " << yaw << " deg (analytic)";
  }
  // the major axis alone is badly off once the plate is yawed (Fig 3.6): the test can fail
  const DepthPoint p60 = study.run(60, 0, 0);
  EXPECT_GT(std::fabs(p60.err_major), 0.2);
}

TEST(DepthStudy, SwitchingUnderTenPercentForPitchAndFifteenForRollUnderTenDegrees)
{
  DepthStudy study(1.0, 2.0);
  for (double a : { 5.0, 9.5 })
    for (double yaw = 0; yaw <= 80; yaw += 20)
    {
      const DepthPoint pp = study.run(yaw, a, 0);
      ASSERT_TRUE(pp.tracked) << "pitch " << a << " yaw " << yaw;
      EXPECT_LT(std::fabs(pp.err_switch), 0.10) << "pitch " << a << " yaw " << yaw;
      const DepthPoint pr = study.run(yaw, 0, a);
      ASSERT_TRUE(pr.tracked) << "roll " << a << " yaw " << yaw;
      EXPECT_LT(std::fabs(pr.err_switch), 0.15) << "roll " << a << " yaw " << yaw;
    }
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
