#include "convoy_tracking/snake_params.h"

namespace convoy_tracking
{
std::string SnakeParams::validate() const
{
  SnakeParams copy = *this;  // forEachParam takes fields by reference
  convoy_common::ParamErrors errors;
  copy.forEachParam(errors);
  return errors.str();
}

}  // namespace convoy_tracking
