# State of the follower's controller for one control cycle (thesis Ch. 5), published by
# convoy_control beside cmd_vel. Vectors of the state x = (x, y, theta) are ordered
# [x (m), y (m), theta (rad)] in the odometry frame; wheel vectors are [right, left].
#
# header.stamp:    the control cycle's time
# header.frame_id: the follower's odometry frame (odom)

std_msgs/Header header
time source_stamp            # the desired state's source_stamp: the newest camera image behind this command

string law                   # control law in use, e.g. "sliding_mode"

uint8 STATUS_RUNNING=0       # commanding from a fresh desired state
uint8 STATUS_STOPPED_STALE=1 # desired state or odometry older than the timeout: zero command
uint8 STATUS_STOPPED_LOST=2  # tracker reports the target lost: zero command
uint8 STATUS_STOPPED_IDLE=3  # planner has no path yet: zero command
uint8 STATUS_STOPPED_INVALID=4 # non-finite input rejected: zero command
uint8 STATUS_STOPPED_CAMERA=5  # no snake_state for camera_timeout_s (camera or tracker silent): zero command
uint8 STATUS_LOST_FOLLOWING_PATH=6  # target lost, the planner's point goes on along the remembered path: commanding
uint8 STATUS_LOST_STOPPED=7  # target lost, the planner's point at rest (stop point or memory limit): zero command
uint8 status

float64[3] error             # x~ = x - x_d (Eq 5.11): m, m, rad (heading wrapped to (-pi, pi])
float64[3] error_integral    # integral of x~ dt (Eq 5.12): m s, m s, rad s
float64[3] sliding_surface   # s = x~ + Lambda * integral (Eq 5.3): m, m, rad
float64[3] desired_rate      # x_d dot (Eq 5.13-5.15): m/s, m/s, rad/s
float64[2] u_eq              # equivalent control B+ (x_d dot - Lambda x~) (Eq 5.6): wheel rates, rad/s
float64[2] wheel_rates       # commanded wheel rates after switching term and limits (Eq 5.9), rad/s

float64 v                    # commanded forward speed, m/s (cmd_vel.linear.x)
float64 omega                # commanded turn rate, rad/s, CCW positive (cmd_vel.angular.z)
bool saturated               # a speed, turn-rate or acceleration limit clipped the command
