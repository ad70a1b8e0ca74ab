# The simulated 640x480 camera (Table 6.1: f = 835.235 px, principal point at the image centre) in the
# format Debian's camera_calibration writes (ost.yaml) and camera_info_manager reads: a camera_info_url
# for image_publisher or the interface (~camera_info_url: file://.../camera_835.yaml).
image_width: 640
image_height: 480
camera_name: camera
camera_matrix:
  rows: 3
  cols: 3
  data: [835.235, 0, 320, 0, 835.235, 240, 0, 0, 1]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [0, 0, 0, 0, 0]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]
projection_matrix:
  rows: 3
  cols: 4
  data: [835.235, 0, 320, 0, 0, 835.235, 240, 0, 0, 0, 1, 0]
