// convoy_control/ControllerNodelet: builds the ControllerRos wrapper (all the code is there).
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "convoy_control/controller_ros.h"

namespace convoy_control
{
class ControllerNodelet : public nodelet::Nodelet
{
  void onInit() override
  {
    // the single-threaded queue: callbacks in arrival order (odometry before the desired state that follows it)
    // a bad parameter: FATAL naming it, and the load fails (the exception leaves onInit: roslaunch shows it)
    try
    {
      controller_ = std::make_unique<ControllerRos>(getNodeHandle(), getPrivateNodeHandle(), getName());
    }
    catch (const std::exception& e)
    {
      NODELET_FATAL("controller not started: %s", e.what());
      throw;
    }
  }
  std::unique_ptr<ControllerRos> controller_;
};
}  // namespace convoy_control

PLUGINLIB_EXPORT_CLASS(convoy_control::ControllerNodelet, nodelet::Nodelet)
