// convoy_tracking/SnakeTrackerNodelet: builds the wrapper (all logic in snake_tracker_ros.cpp).
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "convoy_tracking/snake_tracker_ros.h"

namespace convoy_tracking
{
class SnakeTrackerNodelet : public nodelet::Nodelet
{
  void onInit() override
  {
    try
    {
      tracker_.reset(new SnakeTrackerRos(getNodeHandle(), getPrivateNodeHandle()));
    }
    // a bad parameter: FATAL naming it, and the load fails (rethrown out of onInit: roslaunch shows it)
    catch (const std::exception& e)
    {
      NODELET_FATAL("snake tracker not started: %s", e.what());
      throw;
    }
  }
  std::unique_ptr<SnakeTrackerRos> tracker_;
};
}  // namespace convoy_tracking
PLUGINLIB_EXPORT_CLASS(convoy_tracking::SnakeTrackerNodelet, nodelet::Nodelet)
