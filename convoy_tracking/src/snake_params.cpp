#include "convoy_tracking/snake_params.h"

#include <cmath>
#include <sstream>

namespace convoy_tracking
{
namespace
{
template <typename T>
bool outside(std::ostringstream& out, const char* name, T value, T lo, T hi, const char* range)
{
  if (!(value >= lo && value <= hi) || !std::isfinite(static_cast<double>(value)))
  {
    out << "parameter '" << name << "' = " << value << " is outside " << range;
    return true;
  }
  return false;
}
}  // namespace

std::string SnakeParams::validate() const
{
  std::ostringstream o;
  const double kTiny = 1e-9;
  (void)(outside(o, "gain_hue", gains[0], kTiny, 1000.0, "(0, 1000]") ||
         outside(o, "gain_sat", gains[1], kTiny, 1000.0, "(0, 1000]") ||
         outside(o, "gain_val", gains[2], kTiny, 1000.0, "(0, 1000]") ||
         outside(o, "sigma_floor_hue_deg", sigma_floor.hue_deg, kTiny, 180.0, "(0, 180]") ||
         outside(o, "sigma_floor_sat", sigma_floor.sat, kTiny, 1.0, "(0, 1]") ||
         outside(o, "sigma_floor_val", sigma_floor.val, kTiny, 1.0, "(0, 1]") ||
         outside(o, "min_saturation", min_saturation, 0.0, 0.999, "[0, 1)") ||
         outside(o, "spacing_px", spacing_px, 1.0, 50.0, "[1, 50]") ||
         outside(o, "min_points", min_points, 6, 1000, "[6, 1000]") ||
         outside(o, "max_points", max_points, min_points, 5000, "[min_points, 5000]") ||
         outside(o, "pressure_step_px", pressure_step_px, kTiny, 5.0, "(0, 5]") ||
         outside(o, "internal_weight", internal_weight, 0.0, 0.5, "[0, 0.5]") ||
         outside(o, "max_iterations", max_iterations, 1, 10000, "[1, 10000]") ||
         outside(o, "reacquire_iterations", reacquire_iterations, 1, 10000, "[1, 10000]") ||
         outside(o, "converge_px", converge_px, kTiny, 10.0, "(0, 10]") ||
         outside(o, "refine_range_px", refine_range_px, 0.0, 10.0, "[0, 10]") ||
         outside(o, "max_prediction_px", max_prediction_px, 0.0, 1000.0, "[0, 1000]") ||
         outside(o, "adapt_rate", adapt_rate, 0.0, 0.999, "[0, 1)") ||
         outside(o, "min_area_px2", min_area_px2, 1.0, 1e7, "[1, 1e7]") ||
         outside(o, "max_colour_mismatch", max_colour_mismatch, kTiny, 1.0 - kTiny, "(0, 1)") ||
         outside(o, "partial_area_drop", partial_area_drop, kTiny, 1.0 - kTiny, "(0, 1)") ||
         outside(o, "partial_rectangularity", partial_rectangularity, kTiny, 1.0, "(0, 1]") ||
         outside(o, "search_step_px", search_step_px, 1, 64, "[1, 64]") ||
         outside(o, "min_search_cells", min_search_cells, 1, 100000, "[1, 100000]") ||
         outside(o, "max_area_change", max_area_change, kTiny, 100.0, "(0, 100]") ||
         outside(o, "max_centroid_jump_px", max_centroid_jump_px, kTiny, 1e4, "(0, 1e4]") ||
         outside(o, "reacquire_area_ratio", reacquire_area_ratio, 1.0, 1e4, "[1, 1e4]") ||
         outside(o, "reacquire_radius_px", reacquire_radius_px, kTiny, 1e4, "(0, 1e4]") ||
         outside(o, "reacquire_radius_growth_px", reacquire_radius_growth_px, 0.0, 1e4, "[0, 1e4]") ||
         outside(o, "confirm_frames", confirm_frames, 1, 1000, "[1, 1000]"));
  return o.str();
}

}  // namespace convoy_tracking
