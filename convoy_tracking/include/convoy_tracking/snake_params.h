// Parameters of the statistical pressure snake (thesis Sec 3.1). Plain struct, defaults here.
#pragma once

#include <convoy_common/validation.h>

#include <array>
#include <stdexcept>
#include <string>

#include "convoy_tracking/colour_model.h"

namespace convoy_tracking
{
struct SnakeParams
{
  ColourMode mode = ColourMode::Hsv;                 ///< colour channels used in eps (hsv | hue | value)
  std::array<double, 3> gains{ { 3.0, 3.0, 3.0 } };  ///< k_H, k_S, k_V of Eq 3.4, unitless, (0, 1000]
  SigmaFloor sigma_floor;                            ///< deg, unitless, unitless
  double min_saturation = 0.12;                      ///< below it a pixel's hue is undefined, [0, 1)

  double spacing_px = 2.0;         ///< target distance between control points, px, [1, 50]
  int min_points = 12;             ///< control points kept at least, [6, 1000]
  int max_points = 400;            ///< control points at most, [min_points, 5000]
  double pressure_step_px = 0.6;   ///< rho: largest move along the normal per iteration, px, (0, 5]
  double internal_weight = 0.12;   ///< pull towards the constant-third-derivative position, per iteration, [0, 0.5]
  int max_iterations = 40;         ///< iterations per frame while tracking, [1, 10000]
  int reacquire_iterations = 200;  ///< iterations on the frame that (re-)acquires the target, [1, 10000]
  double converge_px =
      0.05;  ///< converged when the RMS move of the control points in an iteration is below this, px, (0, 10]
  double refine_range_px =
      3.0;  ///< sub-pixel refinement of the reported contour searches +- this along the normal, px (0: off), [0, 10]

  double max_prediction_px =
      30.0;  ///< the contour is moved by the last centroid velocity, at most this, px/frame (0: off), [0, 1000]
  double adapt_rate =
      0.2;  ///< per tracked frame, the model's S and V means move this fraction towards the interior's (lighting drift; 0: off), [0, 1)
  double min_area_px2 = 30.0;        ///< smaller: lost (area collapse), px^2, [1, 1e7]
  double max_colour_mismatch = 0.5;  ///< lost when fewer than (1 - this) of the interior samples match, (0, 1)
  double partial_area_drop = 0.15;   ///< flag partial when the area drops this fraction below its recent mean, (0, 1)
  double partial_rectangularity = 0.88;  ///< flag partial when A / (4 l h) is below this (1 for a rectangle), (0, 1]
  int search_step_px = 6;                ///< grid step of the coarse colour search, px, [1, 64]
  int min_search_cells = 4;              ///< a colour blob of fewer grid cells is ignored, [1, 100000]

  // --- target identity: a confident track never jumps to another blob (another vehicle's plate) ---
  double max_area_change =
      0.5;  ///< a tracked frame whose area is more than (1 + this) times or less than 1 / (1 + this)
            ///< of the previous frame's is not the same target: lost (identity), per frame, (0, 100]
  double max_centroid_jump_px =
      40.0;  ///< ... nor one whose centroid moved more than this beyond the predicted motion, px per frame, (0, 1e4]
  double reacquire_area_ratio =
      2.0;  ///< after a loss, a candidate is the target again at once only if its area is within this
            ///< factor of the last known one, [1, 1e4] ...
  double reacquire_radius_px = 60.0;  ///< ... and its centroid within this of the last known one, px, (0, 1e4] ...
  double reacquire_radius_growth_px = 10.0;  ///< ... plus this per frame lost, px/frame, [0, 1e4]
  int confirm_frames = 5;  ///< a candidate that does not match is tracked this many frames (status ACQUIRING, no
                           ///< measurement) before it counts as the target, frames, [1, 1000]

  /// Empty when valid, else every bad field as "name = value unit: allowed range unit", '; '-separated
  /// (convoy_common/validation.h).
  std::string validate() const;

  /// Every parameter once: f(name, field, unit, range) for a number, f(name, field, unit) for the mode
  /// (its name: an unknown one throws std::invalid_argument). name is the ROS parameter and the
  /// snake_tracker section's key of config/default.yaml. The one list the wrapper reads and validate() checks.
  template <typename F>
  void forEachParam(F&& f);
};

template <typename F>
void SnakeParams::forEachParam(F&& f)
{
  using convoy_common::Range;
  std::string mode_name = colourModeName(mode);
  f("mode", mode_name, "");
  if (!parseColourMode(mode_name, &mode))
    throw std::invalid_argument("mode = '" + mode_name + "': allowed one of hsv | hue | value");
  f("gain_hue", gains[0], "", Range::leftOpen(0.0, 1000.0));
  f("gain_sat", gains[1], "", Range::leftOpen(0.0, 1000.0));
  f("gain_val", gains[2], "", Range::leftOpen(0.0, 1000.0));
  f("sigma_floor_hue_deg", sigma_floor.hue_deg, "deg", Range::leftOpen(0.0, 180.0));
  f("sigma_floor_sat", sigma_floor.sat, "", Range::leftOpen(0.0, 1.0));
  f("sigma_floor_val", sigma_floor.val, "", Range::leftOpen(0.0, 1.0));
  f("min_saturation", min_saturation, "", Range::rightOpen(0.0, 1.0));
  f("spacing_px", spacing_px, "px", Range::closed(1.0, 50.0));
  f("min_points", min_points, "", Range::closed(6, 1000));
  f("max_points", max_points, "", Range::closed(min_points, 5000));
  f("pressure_step_px", pressure_step_px, "px", Range::leftOpen(0.0, 5.0));
  f("internal_weight", internal_weight, "", Range::closed(0.0, 0.5));
  f("max_iterations", max_iterations, "", Range::closed(1, 10000));
  f("reacquire_iterations", reacquire_iterations, "", Range::closed(1, 10000));
  f("converge_px", converge_px, "px", Range::leftOpen(0.0, 10.0));
  f("refine_range_px", refine_range_px, "px", Range::closed(0.0, 10.0));
  f("max_prediction_px", max_prediction_px, "px/frame", Range::closed(0.0, 1000.0));
  f("adapt_rate", adapt_rate, "", Range::rightOpen(0.0, 1.0));
  f("min_area_px2", min_area_px2, "px^2", Range::closed(1.0, 1e7));
  f("max_colour_mismatch", max_colour_mismatch, "", Range::open(0.0, 1.0));
  f("partial_area_drop", partial_area_drop, "", Range::open(0.0, 1.0));
  f("partial_rectangularity", partial_rectangularity, "", Range::leftOpen(0.0, 1.0));
  f("search_step_px", search_step_px, "px", Range::closed(1, 64));
  f("min_search_cells", min_search_cells, "", Range::closed(1, 100000));
  f("max_area_change", max_area_change, "", Range::leftOpen(0.0, 100.0));
  f("max_centroid_jump_px", max_centroid_jump_px, "px", Range::leftOpen(0.0, 1e4));
  f("reacquire_area_ratio", reacquire_area_ratio, "", Range::closed(1.0, 1e4));
  f("reacquire_radius_px", reacquire_radius_px, "px", Range::leftOpen(0.0, 1e4));
  f("reacquire_radius_growth_px", reacquire_radius_growth_px, "px/frame", Range::closed(0.0, 1e4));
  f("confirm_frames", confirm_frames, "frames", Range::closed(1, 1000));
}

}  // namespace convoy_tracking
