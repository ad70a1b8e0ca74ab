// Contour moments by Green's theorem (Eq 3.5-3.9) against ViSP's vpMomentObject and analytic shapes.
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <visp3/core/vpMomentObject.h>
#include <visp3/core/vpPoint.h>

#include "convoy_tracking/moments.h"

using convoy_tracking::computeMoments;
using convoy_tracking::ContourMoments;
using Poly = std::vector<Eigen::Vector2d>;

namespace
{
const double kRelTol = 1e-9;

Poly randomStarPolygon(std::mt19937& rng, int n)
{
  std::uniform_real_distribution<double> r(5.0, 60.0), c(-200.0, 400.0), jitter(0.0, 1.0);
  const Eigen::Vector2d centre(c(rng), c(rng));
  std::vector<double> angles;
  for (int i = 0; i < n; ++i)
    angles.push_back(2 * M_PI * (i + 0.9 * jitter(rng)) / n);
  Poly p;
  for (double a : angles)
  {
    const double rad = r(rng);
    p.push_back(centre + rad * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return p;
}

double vispMoment(const Poly& p, unsigned i, unsigned j)
{
  vpMomentObject obj(3);
  obj.setType(vpMomentObject::DENSE_POLYGON);
  std::vector<vpPoint> pts;
  for (const auto& q : p)
  {
    vpPoint pt;
    pt.set_x(q.x());
    pt.set_y(q.y());
    pts.push_back(pt);
  }
  pts.push_back(pts.front());  // ViSP wants the polygon closed
  obj.fromVector(pts);
  return obj.get(i, j);
}

void expectRel(double expected, double actual, double tol, const char* what)
{
  EXPECT_NEAR(actual, expected, tol * std::max(1.0, std::fabs(expected))) << what;
}
}  // namespace

TEST(Moments, MatchViSPDensePolygonOnRandomPolygonsEitherOrientation)
{
  std::mt19937 rng(42);
  for (int trial = 0; trial < 200; ++trial)
  {
    Poly p = randomStarPolygon(rng, 3 + trial % 40);
    const ContourMoments m = computeMoments(p);
    ASSERT_TRUE(m.valid);
    // ViSP's moments carry the contour's orientation: the sign of its M00 is the orientation's.
    const double s = vispMoment(p, 0, 0) < 0 ? -1.0 : 1.0;
    expectRel(s * vispMoment(p, 0, 0), m.m00, kRelTol, "m00");
    expectRel(s * vispMoment(p, 1, 0), m.m10, kRelTol, "m10");
    expectRel(s * vispMoment(p, 0, 1), m.m01, kRelTol, "m01");
    expectRel(s * vispMoment(p, 2, 0), m.m20, kRelTol, "m20");
    expectRel(s * vispMoment(p, 1, 1), m.m11, kRelTol, "m11");
    expectRel(s * vispMoment(p, 0, 2), m.m02, kRelTol, "m02");
    // reversing the contour flips ViSP's signs but not ours
    Poly rev(p.rbegin(), p.rend());
    const ContourMoments mr = computeMoments(rev);
    EXPECT_NEAR(vispMoment(rev, 0, 0), -vispMoment(p, 0, 0), 1e-9 * m.m00);
    expectRel(m.m00, mr.m00, kRelTol, "reversed m00");
    expectRel(m.m11, mr.m11, kRelTol, "reversed m11");
    EXPECT_NEAR(mr.phi, m.phi, 1e-9);
    EXPECT_NEAR(mr.signed_area, -m.signed_area, 1e-9 * m.m00);
  }
}

TEST(Moments, RotatedRectangleAnalytic)
{
  const double w = 90.0, h = 60.0;
  for (double deg = -89.0; deg <= 90.0; deg += 7.0)
  {
    const double a = deg * M_PI / 180.0;
    const Eigen::Vector2d c(320.5, 240.25), u(std::cos(a), std::sin(a)), v(-std::sin(a), std::cos(a));
    const Poly p{ c - 0.5 * w * u - 0.5 * h * v, c + 0.5 * w * u - 0.5 * h * v, c + 0.5 * w * u + 0.5 * h * v,
                  c - 0.5 * w * u + 0.5 * h * v };
    const ContourMoments m = computeMoments(p);
    EXPECT_NEAR(m.m00, w * h, 1e-6);
    EXPECT_NEAR(m.xc, c.x(), 1e-9);
    EXPECT_NEAR(m.yc, c.y(), 1e-9);
    EXPECT_NEAR(m.l, w / 2, 1e-9) << "l = sqrt(3 I1 / A) is half the long side";
    EXPECT_NEAR(m.h, h / 2, 1e-9);
    EXPECT_GE(m.i1, m.i2);
    EXPECT_NEAR(m.phi, a, 1e-9) << "principal angle at " << deg << " deg";
  }
}

TEST(Moments, EllipseAnalytic)
{
  const double a = 50.0, b = 20.0, rot = 0.3;
  Poly p;
  const int n = 4000;
  for (int i = 0; i < n; ++i)
  {
    const double t = 2 * M_PI * i / n;
    const Eigen::Vector2d e(a * std::cos(t), b * std::sin(t));
    p.push_back(Eigen::Vector2d(100 + std::cos(rot) * e.x() - std::sin(rot) * e.y(),
                                80 + std::sin(rot) * e.x() + std::cos(rot) * e.y()));
  }
  const ContourMoments m = computeMoments(p);
  EXPECT_NEAR(m.m00, M_PI * a * b, 1e-3 * M_PI * a * b);
  EXPECT_NEAR(m.i1, M_PI * a * a * a * b / 4, 1e-3 * M_PI * a * a * a * b / 4);
  EXPECT_NEAR(m.i2, M_PI * a * b * b * b / 4, 1e-3 * M_PI * a * b * b * b / 4);
  EXPECT_NEAR(m.l, a * std::sqrt(3.0) / 2, 1e-3 * a);
  EXPECT_NEAR(m.phi, rot, 1e-6);
  EXPECT_NEAR(m.xc, 100, 1e-6);
  EXPECT_NEAR(m.yc, 80, 1e-6);
}

TEST(Moments, DegenerateInputIsInvalid)
{
  EXPECT_FALSE(computeMoments({}).valid);
  EXPECT_FALSE(computeMoments({ { 0, 0 }, { 1, 1 } }).valid);
  EXPECT_FALSE(computeMoments({ { 0, 0 }, { 1, 1 }, { 2, 2 } }).valid) << "collinear: zero area";
  EXPECT_FALSE(computeMoments({ { 0, 0 }, { NAN, 1 }, { 2, 0 } }).valid);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
