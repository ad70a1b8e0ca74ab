// Least-squares cubic path x(tau), y(tau) over normalised time (thesis Eq 4.2-4.5, 4.14-4.15),
// with arc length by Gauss-Legendre quadrature and a safeguarded Newton root solve for tau.
#pragma once

#include <Eigen/Core>

namespace convoy_planner
{
class CubicPath
{
public:
  /// Coefficients: row i holds (a_i, b_i) of x(tau) = sum a_i tau^i, y(tau) = sum b_i tau^i.
  using Coefficients = Eigen::Matrix<double, 4, 2>;

  /// Least-squares fit of the points xy (n x 2, m) at normalised times tau (n), by column-pivoting
  /// Householder QR of the Vandermonde matrix M of Eq 4.3 (no normal equations, no 4x4 inverse).
  /// Degenerate sets fall back to a lower degree: min(3, distinct taus - 1), lowered further while
  /// M is rank deficient (coincident times). Returns false (path left invalid) for no points or
  /// non-finite input.
  bool fit(const Eigen::VectorXd& tau, const Eigen::MatrixX2d& xy);

  /// Set the coefficients directly (tests, analytic paths). degree = highest non-zero power used.
  void setCoefficients(const Coefficients& c, int degree = 3);

  bool valid() const { return degree_ >= 0; }
  int degree() const { return degree_; }
  const Coefficients& coefficients() const { return c_; }

  Eigen::Vector2d position(double tau) const;          ///< (x, y)(tau), m (Eq 4.2)
  Eigen::Vector2d derivative(double tau) const;        ///< d(x, y)/dtau, m (Eq 4.14)
  Eigen::Vector2d secondDerivative(double tau) const;  ///< d2(x, y)/dtau2, m
  double speed(double tau) const;                      ///< |d(x, y)/dtau|, m per unit tau

  /// Path angle atan2(dy/dtau, dx/dtau) (Eq 4.15 in REP-103 form), rad in (-pi, pi];
  /// `fallback` when the derivative vanishes.
  double pathAngle(double tau, double fallback = 0.0) const;
  /// Signed curvature (x'y'' - y'x'') / |c'|^3, 1/m (0 where the derivative vanishes).
  double curvature(double tau) const;

  /// Signed arc length from tau0 to tau1 (negative when tau1 < tau0), m, by composite
  /// 5-point Gauss-Legendre quadrature of |c'(tau)|.
  double arcLength(double tau0, double tau1) const;

  /// The tau in [lo, hi] with arcLength(tau0, tau) = s (s < 0: backwards). Clamped to lo / hi when
  /// the path there is shorter than |s|; *clamped (if given) tells. Newton on the quadrature with
  /// a bisection bracket; converges to 1e-10 m.
  double tauAtArcLength(double tau0, double s, double lo, double hi, bool* clamped = nullptr) const;

  /// tau in [lo, hi] of the point of the path closest to p: `samples` coarse samples, then a
  /// golden-section refinement around the best one.
  double closestTau(const Eigen::Vector2d& p, double lo, double hi, int samples) const;

  // ---- Reference of the thesis's method (Sec 4.1.3, 4.2): sum chords over tau steps of `step`.
  // Kept only for the benchmark and the tests that compare the quadrature against it.
  double arcLengthStepping(double tau0, double tau1, double step = 1e-6) const;
  double tauAtArcLengthStepping(double tau0, double s, double lo, double hi, double step = 1e-6) const;

private:
  Coefficients c_ = Coefficients::Zero();
  int degree_ = -1;
};

}  // namespace convoy_planner
