# The simulated camera's true pose for one image (sim only; vehicle_sim publishes it on camera/pose_truth
# after the image, docs/sensing.md "The identity judge"): camera_optical_frame in the world at the
# middle of the image's exposure, on the real mount (vibration, pan). The recorder's identity judge
# projects the plates through it.
# Why a new message: geometry_msgs/PoseStamped has one stamp and the judge needs two: the image's stamp
# (to pair the pose with the tracker's SnakeState of that image) and the instant the image shows
# (stamp - latency - jitter: where the other vehicles were).
#
# header.stamp:    the image's stamp
# header.frame_id: the world frame
std_msgs/Header header
time exposure_mid            # the instant the image shows (the middle of its exposure), sim time
geometry_msgs/Pose pose      # camera_optical_frame in the world at exposure_mid (z forward, x right, y down), m
