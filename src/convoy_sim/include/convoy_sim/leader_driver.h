// ROS-free driver of the leader along the scenario's path primitives.
//
// LeaderReference is the reference motion: the path's geometry exactly (straights and arcs
// joined end to start), with a trapezoidal speed profile (acceleration `accel_mps2`, below the
// base's limit) so a base with acceleration limits can follow it: it starts from rest, slows
// to each stop / end / reversal and to each slower segment ahead. It advances in fixed steps of
// sim time, so it is the same at every rate factor.
//
// trackReference() is the command the world sends the leader base: the reference's own (v, omega)
// plus a small feedback on the leader's true pose (Kanayama et al. 1990), which removes what
// command latency and the base's acceleration ramps would otherwise leave, so the leader's
// true path stays on the primitives.
#pragma once

#include <vector>

#include "convoy_sim/diff_drive.h"
#include "convoy_sim/scenario.h"

namespace convoy_sim
{
struct LeaderDriverParams
{
  double accel_mps2 = 0.25;           ///< reference acceleration, m/s^2 (> 0; keep below the base's 0.3)
  double k_x = 2.0;                   ///< along-track feedback gain, 1/s (>= 0)
  double k_y = 25.0;                  ///< cross-track feedback gain, 1/m^2 (>= 0)
  double k_theta = 7.0;               ///< heading feedback gain, 1/m (>= 0)
  double max_correction_mps = 0.05;   ///< |feedback on v| limit, m/s (>= 0)
  double max_correction_radps = 0.3;  ///< |feedback on omega| limit, rad/s (>= 0)
  /// Throws std::invalid_argument naming the parameter, value and range.
  void validate() const;
};

class LeaderReference
{
public:
  /// Throws std::invalid_argument if a segment is malformed (the scenario parser checks first).
  LeaderReference(const Pose2D& start, const std::vector<PathSegment>& path, double accel_mps2);

  /// Advances the reference by dt (s, > 0).
  void step(double dt);

  double time() const { return t_; }
  const Pose2D& pose() const { return pose_; }
  /// Reference body velocity (v signed: negative when reversing).
  BodyTwist twist() const;
  /// twist() extrapolated `lead_s` ahead along the current speed ramp (a command held for a
  /// period T is best taken at T/2 ahead: the base then covers what the reference covers).
  BodyTwist twistAhead(double lead_s) const;
  bool finished() const { return seg_ >= path_.size(); }
  std::size_t segment() const { return seg_; }
  /// Pose at the end of each segment (size = path size).
  const std::vector<Pose2D>& segmentEnds() const { return ends_; }

  /// The path's geometry sampled every `ds` m (and at every segment end), for markers and tests.
  static std::vector<Pose2D> samplePath(const Pose2D& start, const std::vector<PathSegment>& path, double ds);
  /// Least distance (m) from (x, y) to the sampled path polyline.
  static double distanceToPolyline(const std::vector<Pose2D>& polyline, double x, double y);

private:
  double segmentLength(std::size_t i) const;  // m (0 for stop)
  double direction(std::size_t i) const;      // +1 forward, -1 reverse, 0 stop
  double speedCap() const;                    // |v| allowed now by everything ahead
  void enterNext();
  void updatePose();

  std::vector<PathSegment> path_;
  std::vector<Pose2D> starts_, ends_;
  double accel_;
  std::size_t seg_ = 0;
  double s_ = 0.0;          // progress in the current segment: m, or s in a stop
  double speed_ = 0.0;      // |v|, m/s
  double accel_now_ = 0.0;  // d|v|/dt over the last step, m/s^2
  double t_ = 0.0;
  Pose2D pose_;
};

/// Pose of progress `s` (m) along a straight or arc segment starting at `start`.
Pose2D poseAlong(const Pose2D& start, const PathSegment& seg, double s);

/// Command for a base whose true pose is `truth` to follow the reference at `ref` moving with `ref_twist`.
/// A reference at rest gives exactly zero.
BodyTwist trackReference(const Pose2D& ref, const BodyTwist& ref_twist, const Pose2D& truth,
                         const LeaderDriverParams& params);

}  // namespace convoy_sim
