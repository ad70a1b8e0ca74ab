// interface_node: runs convoy_tracking/InterfaceNodelet in its own process (same code as the nodelet).
#include <nodelet/loader.h>
#include <ros/ros.h>

#include <exception>

int main(int argc, char** argv)
{
  ros::init(argc, argv, "interface");
  nodelet::Loader loader;
  nodelet::M_string remap(ros::names::getRemappings());
  nodelet::V_string nargv;
  try
  {
    if (!loader.load(ros::this_node::getName(), "convoy_tracking/InterfaceNodelet", remap, nargv))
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
