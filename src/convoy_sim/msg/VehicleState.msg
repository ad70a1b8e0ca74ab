# One simulated vehicle at one instant (part of WorldState).
string name                  # "leader" or the follower's name (its namespace)
geometry_msgs/Pose2D truth   # true pose in the world frame: x, y (m), theta = yaw (rad, CCW from world x)
float64 truth_v              # true forward speed, m/s (body x)
float64 truth_omega          # true yaw rate, rad/s
geometry_msgs/Pose2D odom    # the pose its wheel odometry reports, in <name>/odom (starts at 0, 0, 0)
float64 odom_v               # speed from the encoders, m/s
float64 odom_omega           # yaw rate from the encoders, rad/s
geometry_msgs/Twist command  # the command its base is executing (after the modelled latency), body frame
