#include "convoy_sim/vehicle_plant.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <utility>

namespace convoy_sim
{
VehiclePlant::VehiclePlant(std::string name, const DiffDriveParams& params, const Pose2D& start)
  : name_(std::move(name)), base_(params, start)
{
  base_.start(0.0);
}

bool VehiclePlant::command(double apply_t, double v, double omega)
{
  if (!std::isfinite(apply_t) || !std::isfinite(v) || !std::isfinite(omega))
    return false;
  if (apply_t < base_.time())
    apply_t = base_.time();
  // keep the queue sorted; the latest command for an instant wins
  auto it = queue_.end();
  while (it != queue_.begin() && std::prev(it)->apply_t > apply_t)
    --it;
  if (it != queue_.begin() && std::prev(it)->apply_t == apply_t)
    *std::prev(it) = Pending{ apply_t, v, omega };
  else
    queue_.insert(it, Pending{ apply_t, v, omega });
  return true;
}

void VehiclePlant::advanceTo(double t)
{
  while (!queue_.empty() && queue_.front().apply_t <= t)
  {
    const Pending c = queue_.front();
    queue_.pop_front();
    base_.setCommand(std::max(c.apply_t, base_.time()), c.v, c.omega);
  }
  if (t > base_.time())
    base_.advance(t);
}

BodyTwist VehiclePlant::executing() const
{
  return base_.watchdogExpired() ? BodyTwist{} : base_.command();
}

}  // namespace convoy_sim
