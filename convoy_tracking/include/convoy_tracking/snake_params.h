// Parameters of the statistical pressure snake (thesis Sec 3.1). Plain struct, defaults here.
#pragma once

#include <array>
#include <string>

#include "convoy_tracking/colour_model.h"

namespace convoy_tracking
{
struct SnakeParams
{
  ColourMode mode = ColourMode::Hsv;           ///< colour channels used in eps (hsv | hue | value)
  std::array<double, 3> gains{ { 3.0, 3.0, 3.0 } };  ///< k_H, k_S, k_V of Eq 3.4, unitless, (0, 1000]
  SigmaFloor sigma_floor;                       ///< deg, unitless, unitless
  double min_saturation = 0.12;                 ///< below it a pixel's hue is undefined, [0, 1)

  double spacing_px = 2.0;          ///< target distance between control points, px, [1, 50]
  int min_points = 12;              ///< control points kept at least, [6, 1000]
  int max_points = 400;             ///< control points at most, [min_points, 5000]
  double pressure_step_px = 0.6;    ///< rho: largest move along the normal per iteration, px, (0, 5]
  double internal_weight = 0.12;    ///< pull towards the constant-third-derivative position, per iteration, [0, 0.5]
  int max_iterations = 40;          ///< iterations per frame while tracking, [1, 10000]
  int reacquire_iterations = 200;   ///< iterations on the frame that (re-)acquires the target, [1, 10000]
  double converge_px = 0.05;        ///< converged when the RMS move of the control points in an iteration is below this, px, (0, 10]
  double refine_range_px = 3.0;     ///< sub-pixel refinement of the reported contour searches +- this along the normal, px (0: off), [0, 10]

  double max_prediction_px = 30.0;  ///< the contour is moved by the last centroid velocity, at most this, px/frame (0: off), [0, 1000]
  double adapt_rate = 0.2;          ///< per tracked frame, the model's S and V means move this fraction towards the interior's (lighting drift; 0: off), [0, 1)
  double min_area_px2 = 30.0;       ///< smaller: lost (area collapse), px^2, [1, 1e7]
  double max_colour_mismatch = 0.5; ///< lost when fewer than (1 - this) of the interior samples match, (0, 1)
  double partial_area_drop = 0.15;  ///< flag partial when the area drops this fraction below its recent mean, (0, 1)
  double partial_rectangularity = 0.88;  ///< flag partial when A / (4 l h) is below this (1 for a rectangle), (0, 1]
  int search_step_px = 6;           ///< grid step of the coarse colour search, px, [1, 64]
  int min_search_cells = 4;         ///< a colour blob of fewer grid cells is ignored, [1, 100000]

  // --- target identity: a confident track never jumps to another blob (another vehicle's plate) ---
  double max_area_change = 0.5;     ///< a tracked frame whose area is more than (1 + this) times or less than 1 / (1 + this)
                                    ///< of the previous frame's is not the same target: lost (identity), per frame, (0, 100]
  double max_centroid_jump_px = 40.0;  ///< ... nor one whose centroid moved more than this beyond the predicted motion, px per frame, (0, 1e4]
  double reacquire_area_ratio = 2.0;   ///< after a loss, a candidate is the target again at once only if its area is within this
                                       ///< factor of the last known one, [1, 1e4] ...
  double reacquire_radius_px = 60.0;   ///< ... and its centroid within this of the last known one, px, (0, 1e4] ...
  double reacquire_radius_growth_px = 10.0;  ///< ... plus this per frame lost, px/frame, [0, 1e4]
  int confirm_frames = 5;           ///< a candidate that does not match is tracked this many frames (status ACQUIRING, no
                                    ///< measurement) before it counts as the target, frames, [1, 1000]

  /// Empty when valid; otherwise names the first invalid parameter, its value and the allowed range.
  std::string validate() const;
};

}  // namespace convoy_tracking
