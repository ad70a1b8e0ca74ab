// Test-only: change one parameter of a node's dynamic_reconfigure server through its set_parameters
// service, as rqt_reconfigure does, and read back what the server holds afterwards (a refused change
// leaves the last valid value). Used by the controller's, the planner's and the tracker's rostests.
#pragma once

#include <dynamic_reconfigure/Reconfigure.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <cmath>
#include <string>

namespace convoy_common
{
namespace testing
{
/// Sets `name` = value on `server` (e.g. "controller", resolved like any service name); as_int: an int
/// parameter. Returns the server's configuration after the call (waits up to 20 s for the service).
inline dynamic_reconfigure::Config setParameter(const std::string& server, const std::string& name, double value,
                                                bool as_int = false)
{
  dynamic_reconfigure::Reconfigure srv;
  if (as_int)
  {
    dynamic_reconfigure::IntParameter p;
    p.name = name;
    p.value = static_cast<int>(value);
    srv.request.config.ints.push_back(p);
  }
  else
  {
    dynamic_reconfigure::DoubleParameter p;
    p.name = name;
    p.value = value;
    srv.request.config.doubles.push_back(p);
  }
  EXPECT_TRUE(ros::service::waitForService(server + "/set_parameters", ros::Duration(20.0)));
  EXPECT_TRUE(ros::service::call(server + "/set_parameters", srv)) << server << " set_parameters " << name;
  return srv.response.config;
}

/// The double `name` of a configuration (a failure and NaN when it has none).
inline double doubleOf(const dynamic_reconfigure::Config& c, const std::string& name)
{
  for (const auto& d : c.doubles)
    if (d.name == name)
      return d.value;
  ADD_FAILURE() << name << " missing from the server's configuration";
  return std::nan("");
}

/// The int `name` of a configuration (a failure and -1 when it has none).
inline int intOf(const dynamic_reconfigure::Config& c, const std::string& name)
{
  for (const auto& d : c.ints)
    if (d.name == name)
      return d.value;
  ADD_FAILURE() << name << " missing from the server's configuration";
  return -1;
}

/// Sets a double parameter and returns the value the server holds after it.
inline double reconfigure(const std::string& server, const std::string& name, double value)
{
  return doubleOf(setParameter(server, name, value), name);
}

}  // namespace testing
}  // namespace convoy_common
