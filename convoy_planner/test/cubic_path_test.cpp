// gtest of CubicPath alone: least-squares fit, degenerate sets, arc length by quadrature vs the
// thesis's 1e-6 stepping, root solve for tau, closest point, path angle (REP-103).
#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cmath>
#include <random>

#include "convoy_planner/cubic_path.h"

using convoy_planner::CubicPath;

namespace
{
constexpr double kCoefTol = 1e-9;   // exact data: coefficients recovered to round-off
constexpr double kArcTol = 1e-6;    // quadrature vs closed form / stepping, m
constexpr double kPointTol = 1e-3;  // issue: the same point as 1e-6 stepping to < 1 mm

CubicPath::Coefficients curvy()
{
  CubicPath::Coefficients c;
  c << 0.2, -0.1,  //
      1.5, 0.3,    //
      -0.4, 0.8,   //
      0.3, -0.5;
  return c;
}

void sample(const CubicPath::Coefficients& c, int n, double noise, Eigen::VectorXd* tau, Eigen::MatrixX2d* xy)
{
  CubicPath truth;
  truth.setCoefficients(c);
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0.0, noise);
  tau->resize(n);
  xy->resize(n, 2);
  for (int i = 0; i < n; ++i)
  {
    (*tau)(i) = static_cast<double>(i) / (n - 1);
    xy->row(i) = truth.position((*tau)(i)).transpose();
    if (noise > 0.0)
    {
      (*xy)(i, 0) += g(rng);
      (*xy)(i, 1) += g(rng);
    }
  }
}
}  // namespace

TEST(CubicPath, FitRecoversExactCubic)
{
  Eigen::VectorXd tau;
  Eigen::MatrixX2d xy;
  sample(curvy(), 20, 0.0, &tau, &xy);
  CubicPath p;
  ASSERT_TRUE(p.fit(tau, xy));
  EXPECT_EQ(p.degree(), 3);
  EXPECT_LT((p.coefficients() - curvy()).cwiseAbs().maxCoeff(), kCoefTol) << p.coefficients();
}

TEST(CubicPath, FitMatchesNormalEquationsOnNoisyData)
{
  Eigen::VectorXd tau;
  Eigen::MatrixX2d xy;
  sample(curvy(), 30, 0.025, &tau, &xy);
  CubicPath p;
  ASSERT_TRUE(p.fit(tau, xy));
  // Eq 4.4-4.5 the thesis's way, as an independent check of the QR solution
  Eigen::MatrixXd m(tau.size(), 4);
  for (int i = 0; i < tau.size(); ++i)
  {
    m.row(i) << 1.0, tau(i), tau(i) * tau(i), tau(i) * tau(i) * tau(i);
  }
  const Eigen::Matrix4d mtm = m.transpose() * m;
  const Eigen::Matrix<double, 4, 2> a = mtm.inverse() * m.transpose() * xy;
  EXPECT_LT((p.coefficients() - a).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(CubicPath, DegenerateSetsLowerTheDegree)
{
  CubicPath p;
  Eigen::VectorXd tau(3);
  Eigen::MatrixX2d xy(3, 2);
  tau << 0.0, 0.5, 1.0;
  xy << 0, 0, 1, 1, 2, 4;
  ASSERT_TRUE(p.fit(tau, xy));
  EXPECT_EQ(p.degree(), 2) << "3 distinct times determine a quadratic";
  EXPECT_NEAR(p.position(0.5).y(), 1.0, 1e-9);

  // coincident times: 5 crumbs at 2 times -> a line through the two means
  Eigen::VectorXd tau2(5);
  Eigen::MatrixX2d xy2(5, 2);
  tau2 << 0, 0, 0, 1, 1;
  xy2 << 0, 0, 0, 0.2, 0, -0.2, 1, 0, 1, 0;
  ASSERT_TRUE(p.fit(tau2, xy2));
  EXPECT_EQ(p.degree(), 1);
  EXPECT_NEAR(p.position(0.5).x(), 0.5, 1e-9);

  // one point (or all coincident): a constant
  Eigen::VectorXd tau3(4);
  Eigen::MatrixX2d xy3(4, 2);
  tau3.setZero();
  xy3.setConstant(0.3);
  ASSERT_TRUE(p.fit(tau3, xy3));
  EXPECT_EQ(p.degree(), 0);
  EXPECT_NEAR(p.arcLength(0.0, 1.0), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(p.pathAngle(0.5, 0.7), 0.7) << "no derivative: the fallback angle";
}

TEST(CubicPath, RejectsEmptyAndNonFinite)
{
  CubicPath p;
  EXPECT_FALSE(p.fit(Eigen::VectorXd(), Eigen::MatrixX2d()));
  EXPECT_FALSE(p.valid());
  Eigen::VectorXd tau(4);
  Eigen::MatrixX2d xy(4, 2);
  tau << 0, 0.3, 0.6, 1;
  xy.setZero();
  xy(2, 1) = std::nan("");
  EXPECT_FALSE(p.fit(tau, xy));
  EXPECT_FALSE(p.valid());
}

TEST(CubicPath, ArcLengthOfLineAndAgainstStepping)
{
  CubicPath line;
  CubicPath::Coefficients c = CubicPath::Coefficients::Zero();
  c.row(1) << 3.0, 4.0;  // 5 m per unit tau
  line.setCoefficients(c, 1);
  EXPECT_NEAR(line.arcLength(0.0, 1.0), 5.0, 1e-12);
  EXPECT_NEAR(line.arcLength(1.0, 0.2), -4.0, 1e-12) << "signed";

  CubicPath p;
  p.setCoefficients(curvy());
  for (double t1 : { 0.3, 0.7, 1.1 })
  {
    const double quad = p.arcLength(0.0, t1);
    const double step = p.arcLengthStepping(0.0, t1);
    EXPECT_NEAR(quad, step, kArcTol) << "tau1 " << t1;
  }
}

TEST(CubicPath, TauAtArcLengthMatchesSteppingToAMillimetre)
{
  CubicPath p;
  p.setCoefficients(curvy());
  for (double s : { 0.05, 0.4, 1.0, -0.3, -1.0 })
  {
    const double t0 = s > 0 ? 0.1 : 1.0;
    const double tq = p.tauAtArcLength(t0, s, 0.0, 1.1);
    const double ts = p.tauAtArcLengthStepping(t0, s, 0.0, 1.1);
    EXPECT_NEAR(p.arcLength(t0, tq), s, 1e-9) << "s " << s;
    EXPECT_LT((p.position(tq) - p.position(ts)).norm(), kPointTol) << "s " << s;
  }
  bool clamped = false;
  EXPECT_DOUBLE_EQ(p.tauAtArcLength(0.5, -100.0, 0.0, 1.1, &clamped), 0.0);
  EXPECT_TRUE(clamped) << "path shorter than asked: clamped to the bound";
}

TEST(CubicPath, ClosestPointAndPathAngle)
{
  CubicPath line;
  CubicPath::Coefficients c = CubicPath::Coefficients::Zero();
  c.row(0) << 1.0, 0.0;
  c.row(1) << 0.0, 2.0;  // x = 1, y = 2 tau: heading +y (REP-103: +pi/2)
  line.setCoefficients(c, 1);
  EXPECT_NEAR(line.closestTau(Eigen::Vector2d(3.0, 0.8), 0.0, 1.1, 111), 0.4, 1e-8);
  EXPECT_NEAR(line.closestTau(Eigen::Vector2d(0.0, 5.0), 0.0, 1.1, 111), 1.1, 1e-12) << "beyond the end: the bound";
  EXPECT_NEAR(line.pathAngle(0.3), M_PI / 2, 1e-12);
  EXPECT_NEAR(line.curvature(0.3), 0.0, 1e-12);

  // a curve: the closest point's offset is normal to the tangent
  CubicPath p;
  p.setCoefficients(curvy());
  const Eigen::Vector2d q(1.0, 0.5);
  const double t = p.closestTau(q, 0.0, 1.1, 111);
  EXPECT_NEAR((p.position(t) - q).dot(p.derivative(t).normalized()), 0.0, 1e-7);
}

TEST(CubicPath, ClosestTauStaysInItsIntervalOnAHugePath)
{
  // found by fuzz_planner: on a path of 1e300 m the squared distances overflow, the Newton polish
  // turned inf / inf into a NaN tau, and arcLength cast it to int (undefined behaviour)
  CubicPath path;
  CubicPath::Coefficients c;
  c << 1e300, 1e300, 1e300, -1e300, 0.0, 0.0, 0.0, 0.0;
  path.setCoefficients(c, 1);
  const double t = path.closestTau(Eigen::Vector2d(0.0, 0.0), 0.0, 1.1, 111);
  EXPECT_TRUE(std::isfinite(t)) << t;
  EXPECT_GE(t, 0.0);
  EXPECT_LE(t, 1.1);
  EXPECT_TRUE(std::isfinite(path.tauAtArcLength(t, -1.0, 0.0, t)));
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
