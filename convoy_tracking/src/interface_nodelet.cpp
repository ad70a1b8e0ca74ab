// convoy_tracking/InterfaceNodelet: builds the wrapper (all logic in interface_ros.cpp).
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "convoy_tracking/interface_ros.h"

namespace convoy_tracking
{
class InterfaceNodelet : public nodelet::Nodelet
{
  void onInit() override
  {
    try
    {
      interface_.reset(new InterfaceRos(getNodeHandle(), getPrivateNodeHandle()));
    }
    // a bad parameter: FATAL naming it, and the load fails (rethrown out of onInit: roslaunch shows it)
    catch (const std::exception& e)
    {
      NODELET_FATAL("interface not started: %s", e.what());
      throw;
    }
  }
  std::unique_ptr<InterfaceRos> interface_;
};
}  // namespace convoy_tracking
PLUGINLIB_EXPORT_CLASS(convoy_tracking::InterfaceNodelet, nodelet::Nodelet)
