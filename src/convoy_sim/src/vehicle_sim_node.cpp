// Node vehicle_sim: loads the VehicleSimNodelet in-process, so node and nodelet run the same code.
#include <nodelet/loader.h>
#include <ros/ros.h>

int main(int argc, char** argv)
{
  ros::init(argc, argv, "vehicle_sim");
  nodelet::Loader loader;
  nodelet::M_string remap(ros::names::getRemappings());
  nodelet::V_string nargv;
  if (!loader.load(ros::this_node::getName(), "convoy_sim/VehicleSimNodelet", remap, nargv))
    return 1;
  ros::spin();
  return 0;
}
