# The desired state of the follower from the breadcrumb path planner (thesis Ch. 4),
# published by convoy_planner at the planner rate.
#
# header.stamp:    the time this desired state holds for
# header.frame_id: the follower's odometry frame (inertial frame N, REP-105 odom)

std_msgs/Header header
time source_stamp            # stamp of the newest camera image that went into this state (breadcrumb or
                             # leader position); zero before the first (latency: image -> command)

uint8 STATUS_IDLE=0          # no breadcrumb yet: hold still (speed 0)
uint8 STATUS_INITIALIZING=1  # only the first crumb and the artificial fill: speed 0 (Sec 4.1.5)
uint8 STATUS_TRACKING=2      # fitted on real crumbs
uint8 STATUS_STALE=3         # no crumb for longer than the timeout: speed decaying to 0
uint8 STATUS_LOST_FOLLOWING_PATH=4  # target lost: the point goes on along the remembered path to one follow distance
                             # behind where the leader was last seen (never past the newest crumb), braking to rest there
uint8 STATUS_LOST_STOPPED=5  # target lost, the point at rest (there, or a memory limit reached): speed 0
uint8 status

float64 x                    # desired position, m, in header.frame_id
float64 y                    # m
float64 path_angle           # theta_p = atan2(dy/dtau, dx/dtau) (Eq 4.15, REP-103), rad, from odom x, CCW, in (-pi, pi]
float64 speed                # speed of the desired point along the path, the controller's feed-forward, m/s:
                             # filtered_speed when smoothing is off (the thesis); with smooth_desired v_f plus
                             # the bounded catch-up, acceleration-limited, negative while the point backs off
float64 filtered_speed       # low-pass filtered desired speed v_f (Eq 4.7), m/s, >= 0
float64 path_angle_rate      # d(theta_p)/dt = curvature * speed, rad/s (0 when the planner leaves it to the controller)
float64 tau                  # normalised time of the desired point on the cubic (0 oldest crumb, 1 newest)

uint32 crumbs_in_buffer      # breadcrumbs the cubic is fitted to (artificial included)
uint32 crumbs_accepted       # real breadcrumbs accepted since start (unique, finite, transformed)
uint32 crumbs_refused        # breadcrumbs refused since start: not where the vehicle ahead can be (identity gate)
uint32 positions_refused     # leader positions (every frame) refused since start by the same gate

float64 leader_speed         # the vehicle ahead's speed, filtered from its measured positions, m/s (0 before any)
float64 leader_accel         # its acceleration along its heading, m/s^2 (negative: braking)
