// Node convoy_planner_node: loads convoy_planner/PlannerNodelet in-process, so both run one code.
#include <nodelet/loader.h>
#include <ros/ros.h>

#include <exception>

int main(int argc, char** argv)
{
  ros::init(argc, argv, "planner");
  nodelet::Loader loader(false);
  const nodelet::M_string remappings(ros::names::getRemappings());
  const nodelet::V_string args(argv + 1, argv + argc);
  try
  {
    if (!loader.load(ros::this_node::getName(), "convoy_planner/PlannerNodelet", remappings, args))
    {
      ROS_FATAL("could not load convoy_planner/PlannerNodelet");
      return 1;
    }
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
