// recorder node: samples a scenario run into DIR/trace.csv and writes DIR/metrics.json at its end
// (docs/metrics.md). Exits 0 once metrics.json is written (launch it required="true"), 2 on bad set-up.
#include <ros/ros.h>

#include "convoy_sim/recorder.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "recorder");
  ros::NodeHandle nh, pnh("~");
  convoy_sim::Recorder recorder(nh, pnh);
  if (!recorder.ok())
    return 2;
  ros::spin();
  return recorder.finished() ? 0 : 1;
}
