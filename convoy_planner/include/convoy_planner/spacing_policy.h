// Spacing policy of the planner (issue 16): how far behind the leader, along the leader's path (arc
// length on the breadcrumb cubic), the desired point lies.
//   constant distance (the thesis, Sec 4.1.3):  gap = d0
//   time headway (Ploeg et al. 2014; ACC, ISO 15622): gap = d0 + h * max(v, 0)
// d0 is the planner's follow_distance_m (the standstill gap), h the time headway in s and v the
// FOLLOWER's own speed (its odometry): with its own speed the policy puts a first-order low-pass
// 1 / (1 + h s) between the gap the vehicle ahead leaves and the one this follower keeps, which is
// what damps a gap error down the line (docs/spacing.md); the leader's estimated speed would only
// shift the target in time and filters nothing. ROS-free.
#pragma once

#include <string>

namespace convoy_planner
{
enum class SpacingPolicy
{
  ConstantDistance,  ///< gap = follow_distance_m (the thesis)
  TimeHeadway        ///< gap = follow_distance_m + time_headway_s * follower speed
};

/// "constant_distance" or "time_headway"; anything else throws std::invalid_argument naming it.
SpacingPolicy parseSpacingPolicy(const std::string& name);
const char* spacingPolicyName(SpacingPolicy policy);

/// The desired gap along the leader's path, m. standstill_m = d0 (> 0); time_headway_s = h (>= 0, used
/// with TimeHeadway only); follower_speed_mps = v (negative counts as 0; non-finite counts as 0: a bad
/// odometry speed never shortens the gap below d0).
double desiredGap(SpacingPolicy policy, double standstill_m, double time_headway_s, double follower_speed_mps);

}  // namespace convoy_planner
