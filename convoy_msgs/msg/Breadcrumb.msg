# One breadcrumb: the leader's target position relative to the follower (thesis Sec 3.2-3.3),
# published by convoy_tracking's interface at the breadcrumb rate (Table 6.1: 1 Hz).
#
# header.stamp:    the stamp of the image the position was measured in (the planner looks up
#                  odom <- base_link at this time with tf2, not at its arrival time)
# header.frame_id: the follower's body frame (REP-103 base_link: x forward, y left, z up)

std_msgs/Header header

bool valid                      # false: no usable measurement (target lost); position is then NaN

geometry_msgs/Point position    # target centre in header.frame_id, m (z: height above base_link)
geometry_msgs/Point position_camera   # same point in the camera optical frame (z forward, x right, y down), m

float64 depth_m                 # D = gamma / b along the optical axis (Eq 3.16-3.17), m
float64 bearing_rad             # bearing of the target from the optical axis (Eq 3.10), rad, positive to the left (REP-103)

uint8 AXIS_MINOR=0              # depth from h (Phi < 45 deg, Eq 3.17a)
uint8 AXIS_MAJOR=1              # depth from l (Phi >= 45 deg, Eq 3.17b)
uint8 depth_axis

uint8 FLAG_NONE=0
uint8 FLAG_PARTIAL=1            # snake flagged a partial (occluded or border-touching) target
uint8 FLAG_REACQUIRED=2         # first crumb after a loss
uint8 flags

float64 phi_rad                 # snake principal angle of the frame, rad (see SnakeState)
