# Simulated camera (convoy_sim/CameraSimNodelet), private parameters. docs/camera.md.
# The camera itself (intrinsics, rate, noise, mount), the plate, obstacles, lighting, jitter and
# background come from the scenario: set `scenario_file` and `follower` (launch/sim_follower.launch
# does). Only what the scenario does not say is set here.
follower_truth_topic: base_pose_ground_truth          # nav_msgs/Odometry in world: this follower's true pose (relative name)
leader_truth_topic: /leader/base_pose_ground_truth    # nav_msgs/Odometry in world: the vehicle carrying the plate
other_vehicle_topics: []     # Odometry (world) of other vehicles to draw, not track (convoys: e.g. [/leader/base_pose_ground_truth] for follower1)
publish_tf: true             # static tf <follower>/base_link -> camera_link -> camera_optical_frame
render_leader_body: true     # draw the plate carrier's body (red Pioneer-sized box) and the plate's mast
max_extrapolation_s: 0.5     # s: a pose up to this far from the image stamp is extrapolated with its twist; older: held
pose_timeout_s: 2.0          # s: a leader pose older than this is dropped (the frame shows no plate)
# frame ids default to "<follower>/base_link", "<follower>/camera_link", "<follower>/camera_optical_frame":
# base_frame: follower0/base_link
# camera_frame: follower0/camera_link
# optical_frame: follower0/camera_optical_frame
#
# Plain overrides of the scenario's values (uncomment to use; they win over the scenario):
# rate_hz: 30.0              # Hz, image rate on ROS (sim) time
# width: 640                 # px
# height: 480                # px
# fx: 835.235                # px
# fy: 835.235                # px
# cx: 320.0                  # px (pixel-centre convention of OpenCV: pixel i's centre is at u = i)
# cy: 240.0                  # px
# noise_std: 2.0             # grey levels, Gaussian, per channel
# mount_x: 0.1               # m, camera in base_link (looks along +x)
# mount_y: 0.0               # m
# mount_z: 0.3               # m (also the plate's height on the vehicle ahead)
# background_texture: true   # false: flat grey room
