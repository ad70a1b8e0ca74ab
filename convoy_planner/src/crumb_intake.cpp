#include "convoy_planner/crumb_intake.h"

namespace convoy_planner
{
bool holdsStillAtFollower(PathPlanner::Status status)
{
  return status == PathPlanner::Status::Idle;
}

DesiredPose desiredPose(const PathPlanner::Output& out, const Eigen::Vector2d& follower_position, double follower_yaw)
{
  DesiredPose d;
  if (holdsStillAtFollower(out.status))
  {
    d.position = follower_position;
    d.path_angle = follower_yaw;
  }
  else
  {
    d.position = out.position;
    d.path_angle = out.path_angle;
  }
  return d;
}

bool forgetsFromImagePose(PathPlanner::Status status)
{
  return status == PathPlanner::Status::Idle;
}

}  // namespace convoy_planner
