#include "convoy_planner/spacing_policy.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace convoy_planner
{
SpacingPolicy parseSpacingPolicy(const std::string& name)
{
  if (name == "constant_distance")
    return SpacingPolicy::ConstantDistance;
  if (name == "time_headway")
    return SpacingPolicy::TimeHeadway;
  throw std::invalid_argument("parameter 'spacing' = '" + name + "' must be constant_distance or time_headway");
}

const char* spacingPolicyName(SpacingPolicy policy)
{
  return policy == SpacingPolicy::TimeHeadway ? "time_headway" : "constant_distance";
}

double desiredGap(SpacingPolicy policy, double standstill_m, double time_headway_s, double follower_speed_mps)
{
  if (policy == SpacingPolicy::ConstantDistance)
    return standstill_m;
  const double v = std::isfinite(follower_speed_mps) ? std::max(0.0, follower_speed_mps) : 0.0;
  return standstill_m + time_headway_s * v;
}

}  // namespace convoy_planner
