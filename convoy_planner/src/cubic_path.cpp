#include "convoy_planner/cubic_path.h"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <vector>

namespace convoy_planner
{
namespace
{
// 5-point Gauss-Legendre nodes and weights on [-1, 1].
constexpr double kGlNodes[5] = { -0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                                 0.9061798459386640 };
constexpr double kGlWeights[5] = { 0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                                   0.2369268850561891 };
// Quadrature panel width in tau: |c'| is the root of a quartic, smooth; 0.1 keeps the error far
// below a micrometre for the paths a follower sees.
constexpr double kPanelTau = 0.1;
constexpr double kTauEqual = 1e-9;  // times closer than this count as one for the degree choice
}  // namespace

bool CubicPath::fit(const Eigen::VectorXd& tau, const Eigen::MatrixX2d& xy)
{
  degree_ = -1;
  c_.setZero();
  const Eigen::Index n = tau.size();
  if (n == 0 || xy.rows() != n || !tau.allFinite() || !xy.allFinite())
  {
    return false;
  }
  // distinct times bound the degree a least-squares fit can determine
  std::vector<double> sorted(tau.data(), tau.data() + n);
  std::sort(sorted.begin(), sorted.end());
  int distinct = 1;
  for (Eigen::Index i = 1; i < n; ++i)
  {
    if (sorted[i] - sorted[i - 1] > kTauEqual)
    {
      ++distinct;
    }
  }
  int degree = std::min(3, distinct - 1);
  Eigen::MatrixXd m(n, 4);
  for (Eigen::Index i = 0; i < n; ++i)
  {
    const double t = tau(i);
    m(i, 0) = 1.0;
    m(i, 1) = t;
    m(i, 2) = t * t;
    m(i, 3) = t * t * t;
  }
  while (degree >= 0)
  {
    const auto cols = m.leftCols(degree + 1);
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(cols);
    if (qr.rank() == degree + 1)
    {
      c_.topRows(degree + 1) = qr.solve(xy);
      if (!c_.allFinite())
      {
        c_.setZero();
        return false;
      }
      degree_ = degree;
      return true;
    }
    --degree;
  }
  return false;
}

void CubicPath::setCoefficients(const Coefficients& c, int degree)
{
  c_ = c;
  degree_ = degree;
}

Eigen::Vector2d CubicPath::position(double t) const
{
  return ((c_.row(3) * t + c_.row(2)) * t + c_.row(1)) * t + c_.row(0);
}

Eigen::Vector2d CubicPath::derivative(double t) const
{
  return (3.0 * c_.row(3) * t + 2.0 * c_.row(2)) * t + c_.row(1);
}

Eigen::Vector2d CubicPath::secondDerivative(double t) const
{
  return 6.0 * c_.row(3) * t + 2.0 * c_.row(2);
}

double CubicPath::speed(double t) const
{
  return derivative(t).norm();
}

double CubicPath::pathAngle(double t, double fallback) const
{
  const Eigen::Vector2d d = derivative(t);
  if (d.norm() < 1e-12)
  {
    return fallback;
  }
  return std::atan2(d.y(), d.x());
}

double CubicPath::curvature(double t) const
{
  const Eigen::Vector2d d = derivative(t);
  const Eigen::Vector2d dd = secondDerivative(t);
  const double s = d.norm();
  if (s < 1e-12)
  {
    return 0.0;
  }
  return (d.x() * dd.y() - d.y() * dd.x()) / (s * s * s);
}

double CubicPath::arcLength(double tau0, double tau1) const
{
  if (tau1 == tau0)
  {
    return 0.0;
  }
  const double span = tau1 - tau0;
  const int panels = std::max(1, static_cast<int>(std::ceil(std::abs(span) / kPanelTau)));
  const double h = span / panels;
  double sum = 0.0;
  for (int p = 0; p < panels; ++p)
  {
    const double mid = tau0 + (p + 0.5) * h;
    double panel = 0.0;
    for (int k = 0; k < 5; ++k)
    {
      panel += kGlWeights[k] * speed(mid + 0.5 * h * kGlNodes[k]);
    }
    sum += panel;
  }
  return 0.5 * h * sum;  // signed through h
}

double CubicPath::tauAtArcLength(double tau0, double s, double lo, double hi, bool* clamped) const
{
  if (clamped)
  {
    *clamped = false;
  }
  tau0 = std::clamp(tau0, lo, hi);
  if (s == 0.0 || !std::isfinite(s))
  {
    return tau0;
  }
  // bracket [a, b] of tau with f(a) <= 0 <= f(b) for f(tau) = |arc(tau0, tau)| - |s|
  const bool forward = s > 0.0;
  const double target = std::abs(s);
  const double end = forward ? hi : lo;
  const double total = std::abs(arcLength(tau0, end));
  if (total <= target)
  {
    if (clamped)
    {
      *clamped = true;
    }
    return end;
  }
  double a = tau0;  // f(a) = -target < 0
  double b = end;   // f(b) > 0
  const double v0 = speed(tau0);
  double t = v0 > 1e-9 ? tau0 + (forward ? 1.0 : -1.0) * target / v0 : 0.5 * (a + b);
  if ((forward && (t <= a || t >= b)) || (!forward && (t >= a || t <= b)))
  {
    t = 0.5 * (a + b);
  }
  for (int it = 0; it < 60; ++it)
  {
    const double f = std::abs(arcLength(tau0, t)) - target;
    if (std::abs(f) < 1e-10)
    {
      return t;
    }
    if (f < 0.0)
    {
      a = t;
    }
    else
    {
      b = t;
    }
    const double v = speed(t);
    double next = v > 1e-9 ? t - (forward ? 1.0 : -1.0) * f / v : 0.5 * (a + b);
    const bool inside = forward ? (next > a && next < b) : (next < a && next > b);
    if (!inside)
    {
      next = 0.5 * (a + b);
    }
    if (std::abs(next - t) < 1e-15)
    {
      return next;
    }
    t = next;
  }
  return t;
}

double CubicPath::closestTau(const Eigen::Vector2d& p, double lo, double hi, int samples) const
{
  if (hi <= lo)
  {
    return lo;
  }
  samples = std::max(samples, 2);
  const double h = (hi - lo) / (samples - 1);
  int best = 0;
  double best_d2 = (position(lo) - p).squaredNorm();
  for (int i = 1; i < samples; ++i)
  {
    const double d2 = (position(lo + i * h) - p).squaredNorm();
    if (d2 < best_d2)
    {
      best_d2 = d2;
      best = i;
    }
  }
  // golden-section search on the bracket around the best sample
  double a = std::max(lo, lo + (best - 1) * h);
  double b = std::min(hi, lo + (best + 1) * h);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - g * (b - a);
  double x2 = a + g * (b - a);
  double f1 = (position(x1) - p).squaredNorm();
  double f2 = (position(x2) - p).squaredNorm();
  while (b - a > 1e-10)
  {
    if (f1 < f2)
    {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - g * (b - a);
      f1 = (position(x1) - p).squaredNorm();
    }
    else
    {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + g * (b - a);
      f2 = (position(x2) - p).squaredNorm();
    }
  }
  // the golden section resolves tau only to ~sqrt(eps) where the distance is flat: polish with
  // Newton on g = (c - p) . c' (its root is the minimum), kept inside the sample bracket
  const double lo_b = std::max(lo, lo + (best - 1) * h);
  const double hi_b = std::min(hi, lo + (best + 1) * h);
  double t = 0.5 * (a + b);
  for (int it = 0; it < 3; ++it)
  {
    const Eigen::Vector2d r = position(t) - p;
    const Eigen::Vector2d d1 = derivative(t);
    const double g1 = r.dot(d1);
    const double g2 = d1.squaredNorm() + r.dot(secondDerivative(t));
    if (!(g2 > 0.0))
    {
      break;
    }
    const double next = t - g1 / g2;
    // (not a number either: on a path of 1e300 m the squared distances overflow, inf / inf is NaN,
    // and a NaN tau reached arcLength's int cast, UB: found by fuzz_planner)
    if (!std::isfinite(next) || next < lo_b || next > hi_b)
    {
      break;
    }
    t = next;
  }
  // the sampled end points can beat the interior refinement (minimum on the boundary)
  double result = t;
  double result_d2 = (position(t) - p).squaredNorm();
  for (double e : { lo, hi })
  {
    const double d2 = (position(e) - p).squaredNorm();
    if (d2 < result_d2)
    {
      result_d2 = d2;
      result = e;
    }
  }
  return result;
}

double CubicPath::arcLengthStepping(double tau0, double tau1, double step) const
{
  const double dir = tau1 >= tau0 ? 1.0 : -1.0;
  const long n = static_cast<long>(std::floor(std::abs(tau1 - tau0) / step));
  double sum = 0.0;
  Eigen::Vector2d prev = position(tau0);
  for (long i = 1; i <= n; ++i)
  {
    const Eigen::Vector2d cur = position(tau0 + dir * i * step);
    sum += (cur - prev).norm();
    prev = cur;
  }
  sum += (position(tau1) - prev).norm();
  return dir * sum;
}

double CubicPath::tauAtArcLengthStepping(double tau0, double s, double lo, double hi, double step) const
{
  const double dir = s >= 0.0 ? 1.0 : -1.0;
  const double target = std::abs(s);
  double sum = 0.0;
  double t = tau0;
  Eigen::Vector2d prev = position(t);
  // the thesis's loop: add up the intervals until the distance is exceeded
  for (long i = 1;; ++i)
  {
    const double next = tau0 + dir * i * step;
    if (next > hi || next < lo)
    {
      return dir > 0 ? hi : lo;
    }
    const Eigen::Vector2d cur = position(next);
    sum += (cur - prev).norm();
    prev = cur;
    t = next;
    if (sum >= target)
    {
      return t;
    }
  }
}

}  // namespace convoy_planner
