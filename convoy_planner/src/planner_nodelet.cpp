// Nodelet convoy_planner/PlannerNodelet: builds the wrapper; all the work is in PlannerRos.
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>

#include "convoy_planner/planner_ros.h"

namespace convoy_planner
{
class PlannerNodelet : public nodelet::Nodelet
{
  // the single-threaded queue: tf, odometry and breadcrumbs handled one at a time in arrival order
  // a bad parameter: FATAL naming it, and the load fails (the exception leaves onInit: roslaunch shows it)
  void onInit() override
  {
    try
    {
      planner_ = std::make_unique<PlannerRos>(getNodeHandle(), getPrivateNodeHandle(), getName());
    }
    catch (const std::exception& e)
    {
      NODELET_FATAL("planner not started: %s", e.what());
      throw;
    }
  }
  std::unique_ptr<PlannerRos> planner_;
};
}  // namespace convoy_planner

PLUGINLIB_EXPORT_CLASS(convoy_planner::PlannerNodelet, nodelet::Nodelet)
