// Parameters of the run recorder (docs/metrics.md). Read once at start-up from the private namespace.
#pragma once

#include <string>
#include <vector>

namespace convoy_sim
{
struct RecorderParams
{
  std::string scenario_file;         ///< ~scenario_file: the scenario being run (follower names, duration, obstacles)
  std::string out_dir;               ///< ~out_dir: trace.csv, metrics.json and progress are written here
  double rate_hz = 20.0;             ///< ~rate_hz: trace rows per second of sim time, Hz
  std::string leader_ns = "leader";  ///< ~leader_ns: the leader's namespace
  double footprint_radius_m = 0.25;  ///< ~footprint_radius_m: follower footprint circle for clearance, m
  double settle_threshold_m = 0.05;  ///< ~settle_threshold_m: desired error / path deviation count once below this, m
  double lag_s = 0.5;  ///< ~lag_s: a row is written once the world's state is this far past it, s of sim time
  /// ~gate_topics: per follower (relative to its namespace), topics that need a publisher before ~start_gate opens
  std::vector<std::string> gate_topics{ "desired_state", "snake_state", "controller_state", "cmd_vel" };

  /// Throws std::invalid_argument naming the parameter, its value and the allowed range.
  void validate() const;
};
}  // namespace convoy_sim
