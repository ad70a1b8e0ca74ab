# Simulated follower devices (convoy_sim/VehicleSimNodelet), private parameters. docs/camera.md.
# The camera itself (intrinsics, rate, noise, mount), the plate, obstacles, lighting, jitter and
# background come from the scenario: set `scenario_file` and `vehicle` (launch/sim_follower.launch
# does). Frames come when the world's /world/state says `frame: true` (the scenario's camera rate).
state_topic: /world/state    # convoy_sim/WorldState: every vehicle's truth and odometry at one instant
camera: true                 # render the camera (false: odometry only)
odom_topic: odom             # where the odometry goes (stage: odom; p2os: pose)
publish_tf: true             # tf <vehicle>/odom -> base_link; static base_link -> camera_link -> camera_optical_frame
render_leader_body: true     # draw the plate carriers' bodies (red Pioneer-sized boxes) and the plates' masts
# target: leader             # the vehicle whose plate is tracked; default: the scenario's `follows` of this vehicle
# frame ids default to "<vehicle>/odom", "<vehicle>/base_link", "<vehicle>/camera_link", "<vehicle>/camera_optical_frame":
# odom_frame: follower0/odom
# base_frame: follower0/base_link
# camera_frame: follower0/camera_link
# optical_frame: follower0/camera_optical_frame
#
# Plain overrides of the scenario's values (uncomment to use; they win over the scenario):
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
