# The simulated world at one instant, published by the world on /world/state (docs/simulation.md).
# One message carries every vehicle, so whoever reads it sees all of them at the same instant and
# in order: the vehicle nodelet in each follower's manager republishes its own vehicle's odometry,
# tf and ground truth from it and renders the camera frame when `frame` is set.
# Why a new message: per-vehicle nav_msgs/Odometry topics arrive over separate connections in no
# defined order, which is what made runs differ from one another.
#
# header.stamp:    sim time of this state
# header.frame_id: the world frame

std_msgs/Header header
bool frame                   # a camera frame is due at this instant (every camera renders it)
uint64 frame_index           # index of that frame on the camera's grid: stamp = frame_index / rate_hz
bool lockstep                # the world waits for every follower's command of this frame before it goes on
VehicleState[] vehicles      # the leader first, then the followers in scenario order
