// Benchmark of the planner core (./convoy bench planner): per-crumb processing and per-cycle
// propagation time with 50, 200 and 1000 crumbs in the buffer, and the arc-length root solve by
// quadrature against the thesis's 1e-6 stepping (same point; time ratio). Prints CSV lines
// ("table,..." and "arc,...") that tools/bench.py turns into docs/planner_bench.md and a plot.
// Fixed seed; times are wall-clock medians.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include "convoy_planner/path_planner.h"

using convoy_planner::PathPlanner;
using convoy_planner::PlannerParams;
using Clock = std::chrono::steady_clock;

namespace
{
double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// leader on the thesis's 2.75 m circle at 5 cm/s with 2.5 cm noise; forgetting disabled by a
// huge forget distance so that the buffer holds `n` crumbs
void benchBuffer(int n)
{
  PlannerParams p;
  p.capacity = n;
  p.forget_distance_m = 50.0;
  p.uniqueness_radius_m = 0.0;
  PathPlanner planner(p);
  planner.reset(0.0);
  std::mt19937 rng(1);
  std::normal_distribution<double> g(0.0, 0.025);
  const double r = 2.75, v = 0.05;
  auto leader = [&](double t) { return Eigen::Vector2d(r * std::sin(v * t / r), r - r * std::cos(v * t / r)); };
  const Eigen::Vector2d follower(-1.0, 0.0);
  std::vector<double> crumb_us, cycle_us;
  const int total = n + 300;
  double t = 0.0;
  for (int i = 1; i <= total; ++i)
  {
    t = i;
    const Eigen::Vector2d c = leader(t) + Eigen::Vector2d(g(rng), g(rng));
    const auto t0 = Clock::now();
    planner.addCrumb(t, c, follower, 0.0);
    const auto t1 = Clock::now();
    for (int k = 0; k < 30; ++k)  // 30 cycles per crumb (30 Hz, 1 Hz crumbs)
    {
      const auto c0 = Clock::now();
      planner.propagate(t + k / 30.0);
      const auto c1 = Clock::now();
      if (i > n)
      {
        cycle_us.push_back(std::chrono::duration<double, std::micro>(c1 - c0).count());
      }
    }
    if (i > n)  // buffer full: steady state
    {
      crumb_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
  }
  std::printf("table,%d,%zu,%.3f,%.3f\n", n, planner.buffer().size(), median(crumb_us), median(cycle_us));
}

void benchArc()
{
  convoy_planner::CubicPath path;
  convoy_planner::CubicPath::Coefficients c;
  // a 2 m, gently curving cubic like the planner fits
  c << 0.0, 0.0, 1.8, 0.1, 0.3, 0.4, -0.2, -0.1;
  path.setCoefficients(c);
  for (double s : { 0.01, 0.1, 0.5, 1.0 })
  {
    const double tau0 = 0.05;
    std::vector<double> tq, ts;
    double tau_q = 0.0, tau_s = 0.0;
    for (int rep = 0; rep < 21; ++rep)
    {
      auto a = Clock::now();
      tau_q = path.tauAtArcLength(tau0, s, 0.0, 1.1);
      auto b = Clock::now();
      tq.push_back(std::chrono::duration<double, std::micro>(b - a).count());
      if (rep < 5)
      {
        a = Clock::now();
        tau_s = path.tauAtArcLengthStepping(tau0, s, 0.0, 1.1);
        b = Clock::now();
        ts.push_back(std::chrono::duration<double, std::micro>(b - a).count());
      }
    }
    const double diff_mm = 1e3 * (path.position(tau_q) - path.position(tau_s)).norm();
    std::printf("arc,%.3f,%.9f,%.9f,%.6f,%.3f,%.1f,%.0f\n", s, tau_q, tau_s, diff_mm, median(tq), median(ts),
                median(ts) / median(tq));
  }
}
}  // namespace

int main()
{
  std::printf("# table,crumbs,buffer,crumb_us,cycle_us\n");
  for (int n : { 50, 200, 1000 })
  {
    benchBuffer(n);
  }
  std::printf("# arc,s_m,tau_quadrature,tau_stepping,point_diff_mm,quadrature_us,stepping_us,ratio\n");
  benchArc();
  return 0;
}
