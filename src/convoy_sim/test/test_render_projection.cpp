// Rendered plate area, centroid and corners against the analytic pinhole prediction
// (the tracker's accuracy tests rely on these bounds: centroid < 0.5 px, area < 1 %).
#include <convoy_sim/renderer.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace convoy_sim;

namespace
{
constexpr double kCentroidTolPx = 0.5;  // required by the issue
constexpr double kAreaTolRel = 0.01;    // required by the issue
constexpr double kCornerTolPx = 1e-9;   // ground truth vs hand projection

struct Measured
{
  double area = 0.0;
  Eigen::Vector2d centroid{ 0, 0 };
};

// Coverage of the target colour per pixel, recovered from the colour of a pixel that blends the
// target colour T with a known other colour O: alpha = (p - O).(T - O) / |T - O|^2.
Measured measureCoverage(const RgbaImage& img, const Rgb& target, const Rgb& other, int u0 = 0, int v0 = 0,
                         int u1 = 1 << 30, int v1 = 1 << 30)
{
  const Eigen::Vector3d T(target.r, target.g, target.b), O(other.r, other.g, other.b);
  const Eigen::Vector3d d = T - O;
  Measured m;
  double su = 0.0, sv = 0.0;
  for (int v = std::max(0, v0); v < std::min(img.height, v1 + 1); ++v)
    for (int u = std::max(0, u0); u < std::min(img.width, u1 + 1); ++u)
    {
      const std::uint8_t* p = img.pixel(u, v);
      const Eigen::Vector3d c(p[0], p[1], p[2]);
      double a = (c - O).dot(d) / d.squaredNorm();
      if (a < 0.01)  // rounding noise of background pixels
        continue;
      a = std::min(a, 1.0);
      m.area += a;
      su += a * u;
      sv += a * v;
    }
  if (m.area > 0)
    m.centroid = Eigen::Vector2d(su / m.area, sv / m.area);
  return m;
}

// Hand projection of the inner plate of a plate facing the camera at depth D, offset (X, Y), turned
// by yaw psi about its vertical axis: width axis in the optical frame (-cos psi, 0, -sin psi),
// height axis (0, -1, 0). Order TL, TR, BR, BL.
std::vector<Eigen::Vector2d> handCorners(const PinholeCamera& cam, double D, double X, double Y, double psi, double w,
                                         double h)
{
  const Eigen::Vector3d c(X, Y, D), ew(-std::cos(psi), 0.0, -std::sin(psi)), eh(0.0, -1.0, 0.0);
  const double sw[4] = { +1, -1, -1, +1 }, sh[4] = { +1, +1, -1, -1 };
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < 4; ++i)
  {
    const Eigen::Vector3d p = c + sw[i] * 0.5 * w * ew + sh[i] * 0.5 * h * eh;
    out.emplace_back(cam.fx * p.x() / p.z() + cam.cx, cam.fy * p.y() / p.z() + cam.cy);
  }
  return out;
}

double handArea(const std::vector<Eigen::Vector2d>& q, Eigen::Vector2d* centroid)
{
  // split the convex quad into triangles (0,1,2) and (0,2,3)
  auto tri = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
    return 0.5 * std::fabs((b - a).x() * (c - a).y() - (c - a).x() * (b - a).y());
  };
  const double a1 = tri(q[0], q[1], q[2]), a2 = tri(q[0], q[2], q[3]);
  *centroid = (a1 * (q[0] + q[1] + q[2]) / 3.0 + a2 * (q[0] + q[2] + q[3]) / 3.0) / (a1 + a2);
  return a1 + a2;
}

struct Pose
{
  double D, X, Y, yaw_deg;
};
}  // namespace

class ProjectionTest : public ::testing::TestWithParam<Pose>
{};

TEST_P(ProjectionTest, AreaCentroidCornersMatchPinhole)
{
  const Pose p = GetParam();
  PlateShot shot;
  shot.plate.border_m = 0.0;  // target blends only with the plain background: coverage is measurable exactly
  shot.T_camera_plate = plateFacingCamera(p.D, p.yaw_deg * M_PI / 180.0, 0.0, 0.0, p.X, p.Y);
  PlateGroundTruth gt;
  const RgbaImage img = renderPlateShot(shot, &gt);
  ASSERT_TRUE(gt.in_front && gt.front_facing && gt.inside_image);

  const auto hand = handCorners(shot.camera, p.D, p.X, p.Y, p.yaw_deg * M_PI / 180.0, shot.plate.width_m,
                                shot.plate.height_m);
  Eigen::Vector2d hand_centroid;
  const double hand_area = handArea(hand, &hand_centroid);
  for (int i = 0; i < 4; ++i)
    EXPECT_LT((gt.inner_corners_px[i] - hand[i]).norm(), kCornerTolPx) << "corner " << i;
  EXPECT_NEAR(gt.inner_area_px, hand_area, 1e-6 * hand_area);
  EXPECT_LT((gt.inner_centroid_px - hand_centroid).norm(), 1e-6);

  const Measured m = measureCoverage(img, shot.plate.colour, Rgb{ 128.f, 128.f, 128.f });
  EXPECT_NEAR(m.area, hand_area, kAreaTolRel * hand_area) << "D=" << p.D << " yaw=" << p.yaw_deg;
  EXPECT_LT((m.centroid - hand_centroid).norm(), kCentroidTolPx)
      << "measured " << m.centroid.transpose() << " expected " << hand_centroid.transpose();
  // with exact coverage the match is much better than required
  EXPECT_NEAR(m.area, hand_area, 0.002 * hand_area);
  EXPECT_LT((m.centroid - hand_centroid).norm(), 0.05);

  // corners: a pixel on the corner's inner bisector whose centre is 1.5 px from both edges is pure
  // target colour, its mirror outside the corner pure background (a pixel is fully covered when its
  // centre is more than half a diagonal, 0.71 px, inside every edge; rounding moves it by <= 0.71 px)
  for (int i = 0; i < 4; ++i)
  {
    const Eigen::Vector2d e1 = (hand[(i + 1) % 4] - hand[i]).normalized(),
                          e2 = (hand[(i + 3) % 4] - hand[i]).normalized();
    const Eigen::Vector2d bis = (e1 + e2).normalized();
    const double half_angle = 0.5 * std::acos(std::max(-1.0, std::min(1.0, e1.dot(e2))));
    const double r = 1.5 / std::sin(half_angle);
    const Eigen::Vector2d in = hand[i] + r * bis, out = hand[i] - r * bis;
    const std::uint8_t* pi = img.pixel(static_cast<int>(std::lround(in.x())), static_cast<int>(std::lround(in.y())));
    const std::uint8_t* po = img.pixel(static_cast<int>(std::lround(out.x())), static_cast<int>(std::lround(out.y())));
    EXPECT_EQ(pi[0], 230) << "corner " << i << " inside";
    EXPECT_EQ(pi[1], 40) << "corner " << i << " inside";
    EXPECT_EQ(po[0], 128) << "corner " << i << " outside";
    EXPECT_EQ(po[1], 128) << "corner " << i << " outside";
  }
}

INSTANTIATE_TEST_SUITE_P(Poses, ProjectionTest,
                         ::testing::Values(Pose{ 1.5, 0.0, 0.0, 0.0 }, Pose{ 1.5, 0.0, 0.0, 45.0 },
                                           Pose{ 1.0, 0.1, -0.05, 30.0 }, Pose{ 2.5, -0.3, 0.05, -60.0 },
                                           Pose{ 0.6, 0.05, 0.02, 75.0 }, Pose{ 4.0, 0.5, -0.1, 20.0 },
                                           Pose{ 1.5, 0.0, 0.0, 80.0 }));

TEST(Projection, BorderAroundPlateMeasuresToo)
{
  // With the border on, the inner plate blends with the border colour at its edges.
  PlateShot shot;
  shot.T_camera_plate = plateFacingCamera(1.5, 40.0 * M_PI / 180.0, 0.05, 0.03);
  PlateGroundTruth gt;
  const RgbaImage img = renderPlateShot(shot, &gt);
  ASSERT_TRUE(gt.inside_image);
  // measure in the inner plate's bounding box grown by 2 px (the border is ~6 px wide here)
  double umin = 1e9, umax = -1e9, vmin = 1e9, vmax = -1e9;
  for (const auto& c : gt.inner_corners_px)
  {
    umin = std::min(umin, c.x());
    umax = std::max(umax, c.x());
    vmin = std::min(vmin, c.y());
    vmax = std::max(vmax, c.y());
  }
  const Measured m = measureCoverage(img, shot.plate.colour, shot.plate.border_colour, int(umin - 2), int(vmin - 2),
                                     int(umax + 2), int(vmax + 2));
  EXPECT_NEAR(m.area, gt.inner_area_px, kAreaTolRel * gt.inner_area_px);
  EXPECT_LT((m.centroid - gt.inner_centroid_px).norm(), kCentroidTolPx);
  // the projected plate centre differs from the area centroid under perspective, but little
  EXPECT_LT((gt.centre_px - gt.inner_centroid_px).norm(), 1.0);
}

TEST(Projection, PixelCoverageOfKnownShapes)
{
  // a unit square aligned with pixel (3, 4) covers it fully; shifted by half a pixel: half
  const std::vector<Eigen::Vector2d> sq{ { 2.5, 3.5 }, { 3.5, 3.5 }, { 3.5, 4.5 }, { 2.5, 4.5 } };
  EXPECT_NEAR(pixelCoverage(sq, 3, 4), 1.0, 1e-12);
  EXPECT_NEAR(pixelCoverage(sq, 4, 4), 0.0, 1e-12);
  const std::vector<Eigen::Vector2d> half{ { 3.0, 3.5 }, { 4.0, 3.5 }, { 4.0, 4.5 }, { 3.0, 4.5 } };
  EXPECT_NEAR(pixelCoverage(half, 3, 4), 0.5, 1e-12);
  // a triangle with its diagonal through the pixel centre
  const std::vector<Eigen::Vector2d> tri{ { 2.5, 3.5 }, { 3.5, 3.5 }, { 2.5, 4.5 } };
  EXPECT_NEAR(pixelCoverage(tri, 3, 4), 0.5, 1e-12);
  Eigen::Vector2d c;
  EXPECT_NEAR(std::fabs(polygonArea(sq, &c)), 1.0, 1e-12);
  EXPECT_NEAR((c - Eigen::Vector2d(3, 4)).norm(), 0.0, 1e-12);
}

TEST(Projection, PixelCentreConventionMatchesOpenCv)
{
  // A point on the optical axis projects to (cx, cy); with cx = 320 that is the centre of pixel column 320.
  PinholeCamera cam;
  const Eigen::Vector2d uv = cam.project(Eigen::Vector3d(0, 0, 2));
  EXPECT_DOUBLE_EQ(uv.x(), 320.0);
  EXPECT_DOUBLE_EQ(uv.y(), 240.0);
  // a fronto-parallel plate centred on the axis renders symmetrically about pixel (320, 240)
  PlateShot shot;
  shot.plate.border_m = 0.0;
  PlateGroundTruth gt;
  const RgbaImage img = renderPlateShot(shot, &gt);
  const Measured m = measureCoverage(img, shot.plate.colour, Rgb{ 128.f, 128.f, 128.f });
  EXPECT_NEAR(m.centroid.x(), 320.0, 0.01);
  EXPECT_NEAR(m.centroid.y(), 240.0, 0.01);
}

TEST(Projection, PlatePartlyBehindTheCameraDoesNotCrash)
{
  PlateShot shot;
  shot.plate.width_m = 2.0;
  shot.T_camera_plate = plateFacingCamera(0.2, 85.0 * M_PI / 180.0);
  PlateGroundTruth gt;
  EXPECT_NO_THROW(renderPlateShot(shot, &gt));
  EXPECT_FALSE(gt.in_front);
}

TEST(Projection, PlatePartlyOutsideTheImageAndFarAway)
{
  // half outside the right edge: the rendered part is the quadrilateral clipped to the image
  PlateShot shot;
  shot.plate.border_m = 0.0;
  shot.T_camera_plate = plateFacingCamera(1.5, 0.0, 0.0, 0.0, 320.0 / 835.235 * 1.5);  // centre on u = 640
  PlateGroundTruth gt;
  RgbaImage img = renderPlateShot(shot, &gt);
  EXPECT_TRUE(gt.in_front);
  EXPECT_FALSE(gt.inside_image);
  Measured m = measureCoverage(img, shot.plate.colour, Rgb{ 128.f, 128.f, 128.f });
  // the image ends at u = 639.5, half a pixel left of the plate's centre line
  const double visible = gt.inner_area_px * (0.5 - 0.5 / (gt.inner_corners_px[1].x() - gt.inner_corners_px[0].x()));
  EXPECT_NEAR(m.area, visible, 0.01 * visible);
  // 40 m away: a 1.9 x 1.3 px plate still has the right area and centroid
  shot.T_camera_plate = plateFacingCamera(40.0, 0.0, 0.0, 0.0, 0.1, 0.05);
  img = renderPlateShot(shot, &gt);
  m = measureCoverage(img, shot.plate.colour, Rgb{ 128.f, 128.f, 128.f });
  EXPECT_NEAR(m.area, gt.inner_area_px, 0.02 * gt.inner_area_px);
  EXPECT_LT((m.centroid - gt.inner_centroid_px).norm(), 0.05);
}

TEST(Projection, BackOfThePlateIsNotTheTargetColour)
{
  PlateShot shot;
  shot.plate.border_m = 0.0;
  shot.T_camera_plate = plateFacingCamera(1.5, M_PI);  // turned around
  PlateGroundTruth gt;
  const RgbaImage img = renderPlateShot(shot, &gt);
  EXPECT_FALSE(gt.front_facing);
  const std::uint8_t* p = img.pixel(320, 240);
  EXPECT_EQ(p[0], 70);
  EXPECT_EQ(p[1], 70);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
