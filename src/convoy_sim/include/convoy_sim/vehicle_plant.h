// One vehicle of the simulated world (ROS-free): its differential-drive base and the commands
// waiting to take effect. The world owns one per vehicle and integrates them all in one loop,
// as stage does, so every vehicle is at the same instant whenever the world publishes a state.
//
//   VehiclePlant p("follower0", params, start_pose);
//   p.command(t_image + latency, v, omega);   // takes effect when the integration reaches that time
//   p.advanceTo(t);                           // integrates, applying due commands at their own times
//
// A command computed from the camera frame taken at t_k reaches the wheels at t_k + latency
// (docs/simulation.md "Lock-step"): that is the loop delay a real robot has, modelled instead of
// whatever the host's scheduling happens to give. Not thread-safe: the owner serialises calls.
#pragma once

#include <deque>
#include <string>

#include "convoy_sim/diff_drive.h"

namespace convoy_sim
{
class VehiclePlant
{
public:
  /// `start` is the true start pose in the world frame; time starts at 0. Throws on bad params.
  VehiclePlant(std::string name, const DiffDriveParams& params, const Pose2D& start);

  const std::string& name() const { return name_; }

  /// Queues (v, omega) to take effect at `apply_t` (s). A time at or before the plant's current
  /// time takes effect at the current time. Commands keep their order of apply times; one queued
  /// for the same instant as an earlier one replaces it. Returns false (ignored) for non-finite input.
  bool command(double apply_t, double v, double omega);

  /// Integrates to t (s), applying each due command at its own apply time. No-op for t <= time().
  void advanceTo(double t);

  double time() const { return base_.time(); }
  const DiffDrive& base() const { return base_; }
  /// The command the base is executing now (zero after the watchdog expired), body frame.
  BodyTwist executing() const;
  /// Commands still waiting for their apply time.
  std::size_t pending() const { return queue_.size(); }

private:
  struct Pending
  {
    double apply_t;
    double v;
    double omega;
  };
  std::string name_;
  DiffDrive base_;
  std::deque<Pending> queue_;  // sorted by apply_t
};

}  // namespace convoy_sim
