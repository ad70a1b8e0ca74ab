// Shared by the evaluation tool (tracking_eval) and the rendered-image tests: rendering plate shots
// with convoy_sim_render, running the real snake on them, and the thesis's depth-error study.
#pragma once

#include <string>
#include <vector>

#include <convoy_sim/renderer.h>

#include "convoy_tracking/image_view.h"
#include "convoy_tracking/moments.h"
#include "convoy_tracking/relative_position.h"
#include "convoy_tracking/snake.h"

namespace convoy_tracking_eval
{
using namespace convoy_tracking;

/// The scenario's default camera at a resolution (f held at 835.235 px: the target keeps its image size).
convoy_sim::PinholeCamera camera(int width, int height);

/// The colour model the sim closed loop uses: the target colour given, not learned.
ColourModel targetColourModel(const SnakeParams& p);

/// Analytic moments of the projected inner plate (polygon of the ground-truth corners).
ContourMoments truthMoments(const convoy_sim::PlateGroundTruth& gt);

struct Errors
{
  double centroid_px = 0, area_rel = 0, phi_deg = 0, l_rel = 0, h_rel = 0;
};
Errors compare(const ContourMoments& measured, const ContourMoments& truth);

/// One point of the depth study: the plate at distance D, turned by yaw / pitch / roll (deg).
struct DepthPoint
{
  double yaw_deg = 0, pitch_deg = 0, roll_deg = 0;
  bool tracked = false;                                                ///< the snake tracked the rendered image
  double phi_deg = 0;                                                  ///< snake principal angle
  double err_major = NAN, err_minor = NAN, err_switch = NAN;           ///< from the snake, relative (0.1 = 10 %)
  double an_err_major = NAN, an_err_minor = NAN, an_err_switch = NAN;  ///< from the analytic polygon moments
};

/// Depth gains calibrated on the upright plate at distance D (Eq 3.15), per axis, from the snake
/// and from the analytic moments.
struct DepthGains
{
  double minor = 0, major = 0, an_minor = 0, an_major = 0;
};

class DepthStudy
{
public:
  explicit DepthStudy(double distance_m = 1.0, double noise_std = 2.0);
  const DepthGains& gains() const { return gains_; }
  DepthPoint run(double yaw_deg, double pitch_deg, double roll_deg);

private:
  bool measure(const convoy_sim::PlateShot& shot, ContourMoments* snake_m, ContourMoments* truth_m);
  double d_, noise_;
  DepthGains gains_;
  std::uint64_t frame_ = 0;
};

}  // namespace convoy_tracking_eval
