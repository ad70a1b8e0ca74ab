// The planner's decisions about its inputs that are not the path (ROS-free, std + Eigen): what it
// publishes while it has no path, which follower pose forgetting measures from, and how many
// breadcrumbs wait for their tf. The ROS wrapper (planner_ros.cpp) asks these; gtested in
// test/crumb_intake_test.cpp.
#pragma once

#include <Eigen/Core>

#include <cstddef>

#include "convoy_planner/path_planner.h"

namespace convoy_planner
{
/// Breadcrumbs at most waiting for the tf at their stamp (odom <- base_link, up to tf_wait_s
/// each); one more drops the oldest waiting one (counted as a tf rejection).
constexpr std::size_t kMaxCrumbsAwaitingTf = 10;

/// The desired pose the planner publishes (odom frame).
struct DesiredPose
{
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< m
  double path_angle = 0.0;                             ///< rad
};

/// True when the published desired pose is the follower's own (Idle: no crumb yet, no path): the
/// follower is told to hold still where it is. The wrapper looks the follower up only then.
bool holdsStillAtFollower(PathPlanner::Status status);

/// The desired pose for a propagated output: the path's point and angle, or, when
/// holdsStillAtFollower(out.status), the follower's position and heading (the controller's error
/// is then zero and the speed is zero).
DesiredPose desiredPose(const PathPlanner::Output& out, const Eigen::Vector2d& follower_position, double follower_yaw);

/// True when a crumb's forgetting (Sec 4.1.2) and initial line use the follower's pose at the
/// crumb's image time, false when they use its pose now. Only the first crumb (status Idle) uses
/// the image time: it lays the initial line from where the follower was when it saw the leader;
/// later crumbs forget what lies behind where the follower is now. (Both are the same pose for the
/// thesis's 1 Hz crumbs and slow robot.)
bool forgetsFromImagePose(PathPlanner::Status status);

}  // namespace convoy_planner
