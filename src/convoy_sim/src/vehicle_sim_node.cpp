// Node vehicle_sim: loads the VehicleSimNodelet in-process, so node and nodelet run the same code.
#include <nodelet/loader.h>
#include <ros/ros.h>

#include <exception>

int main(int argc, char** argv)
{
  ros::init(argc, argv, "vehicle_sim");
  nodelet::Loader loader;
  nodelet::M_string remap(ros::names::getRemappings());
  nodelet::V_string nargv;
  try
  {
    if (!loader.load(ros::this_node::getName(), "convoy_sim/VehicleSimNodelet", remap, nargv))
      return 1;
  }
  catch (const std::exception& e)
  {
    // the nodelet logged FATAL naming the parameter; the node exits non-zero
    ROS_FATAL_STREAM(ros::this_node::getName() << ": not started: " << e.what());
    return 1;
  }
  ros::spin();
  return 0;
}
