// Reading and writing a params struct's parameters (its forEachParam, convoy_common/validation.h)
// through a ROS node handle, without naming ROS: the node handle is a template parameter (anything
// with param(name, field, default) and setParam(name, value), e.g. ros::NodeHandle). Header-only.
//
//   std::vector<std::string> known;
//   convoy_common::readParams(pnh, &params, &known);   // every parameter, the struct's value where unset
//   ... validate, report unknownNames(namesUnder(given, pnh.getNamespace()), known) ...
//   convoy_common::writeParams(pnh, params);           // the values in use back to the server
#pragma once

#include <string>
#include <vector>

namespace convoy_common
{
/// Reads every parameter of *params from nh (the struct's value where one is not set) and appends its
/// name to *known.
template <typename NodeHandle, typename Params>
void readParams(NodeHandle& nh, Params* params, std::vector<std::string>* known)
{
  params->forEachParam([&](const std::string& name, auto& field, const std::string& /*unit*/, auto&&... /*range*/) {
    known->push_back(name);
    nh.param(name, field, field);
  });
}

/// Writes the values in use back to the parameter server: what `rosparam get` shows, and what a
/// dynamic_reconfigure server starts from (never its .cfg defaults).
template <typename NodeHandle, typename Params>
void writeParams(NodeHandle& nh, Params params)
{
  params.forEachParam([&](const std::string& name, auto& field, const std::string& /*unit*/, auto&&... /*range*/) {
    nh.setParam(name, field);
  });
}

}  // namespace convoy_common
