# convoy_tracking defaults, loaded by launch/tracking.launch into the vehicle namespace
# (so snake_tracker/* and interface/* are the private parameters of the two nodelets).
snake_tracker:
  # --- colour model (thesis Eq 3.4) ---
  mode: hsv                 # hsv | hue (hue only: infinite S and V gains) | value (grey images)
  gain_hue: 3.0             # k_H, unitless (eps = 1 at k sigma)
  gain_sat: 3.0             # k_S, unitless
  gain_val: 3.0             # k_V, unitless
  sigma_floor_hue_deg: 3.0  # floor on the learned hue std, deg (a uniform patch still works)
  sigma_floor_sat: 0.03     # floor on the saturation std, 0..1
  sigma_floor_val: 0.03     # floor on the value std, 0..1
  min_saturation: 0.12      # below it a pixel's hue is undefined (never the target in hue modes), 0..1
  # Initial target: either ~roi [x, y, w, h] (px, learned from the first image) or, when roi is
  # absent, auto-acquisition by a coarse colour search for this colour (scenario.h Target::colour).
  target_rgb: [230, 40, 140]      # sRGB 0..255
  target_hsv_std: [3.0, 0.05, 0.05]  # expected spread: hue deg, S, V (floored as above)
  # --- contour ---
  spacing_px: 2.0           # control point spacing, px (insert / delete keeps it)
  min_points: 12            # control points at least
  max_points: 400           # control points at most
  pressure_step_px: 0.6     # rho: largest move along the normal per iteration, px
  internal_weight: 0.12     # constant-third-derivative pull per iteration, unitless 0..0.5
  max_iterations: 40        # iterations per frame while tracking
  reacquire_iterations: 200 # iterations on a frame that (re-)acquires the target
  converge_px: 0.05         # converged when the RMS control point move is below this, px
  refine_range_px: 3.0      # sub-pixel refinement of the reported contour, +- px along the normal (0: off)
  max_prediction_px: 30.0   # the contour is first moved by the last centroid velocity, at most this, px/frame (0: off)
  adapt_rate: 0.2           # per tracked frame, the model's S and V means follow the interior (slow lighting drift; 0: off)
  # --- status ---
  min_area_px2: 30.0        # smaller: lost (area collapse), px^2
  max_colour_mismatch: 0.5  # lost when over this fraction of the interior samples do not match
  partial_area_drop: 0.15   # flag partial when the area falls this fraction below its recent mean
  partial_rectangularity: 0.88  # flag partial when A / (4 l h) is below this
  overlay_rate_hz: 10.0     # camera/image_overlay (debug, only while subscribed) at most this often, Hz of image time
  search_step_px: 6         # grid step of the coarse colour search (re-acquisition), px
  min_search_cells: 4       # smallest colour blob (grid cells) the search accepts
  # --- target identity (a confident track never jumps to another blob, e.g. the plate of the vehicle
  #     beyond the one ahead; docs/tracking.md "Identity") ---
  max_area_change: 0.5      # a frame whose area is > (1 + this) x or < 1 / (1 + this) of the last frame's: not the target, per frame
  max_centroid_jump_px: 40.0  # ... nor one whose centroid jumped more than this beyond the predicted motion, px per frame
  reacquire_area_ratio: 2.0 # after a loss a candidate is the target again at once only within this factor of the last area ...
  reacquire_radius_px: 60.0 #   ... and this far from the last centroid, px ...
  reacquire_radius_growth_px: 10.0  #   ... plus this per frame lost, px/frame
  confirm_frames: 5         # any other candidate is followed this many frames (status ACQUIRING, no breadcrumbs) first, frames

interface:
  # depth_gain and focal_length_px come from config/calibration.yaml (loaded after this file)
  breadcrumb_rate_hz: 1.0   # Table 6.1 snake setFrameRate, Hz
  depth_axis: switch        # switch (Eq 3.17) | minor | major
  switch_angle_deg: 45.0    # Eq 3.17: minor axis below |Phi| < this, major at and above, deg
  max_state_age_s: 0.5      # an older snake_state gives an invalid breadcrumb, s
  use_tf: true              # camera mount from tf (base_link <- camera frame) when available
  camera_x: 0.1             # else: optical centre in base_link, m (scenario.h Camera::mount_*)
  camera_y: 0.0
  camera_z: 0.3
  calibration_timeout_s: 30.0  # the calibrate service gives up after this, s (wall time)
  # --- intrinsics you can trust (docs/tracking.md) ---
  # A CameraInfo is refused (breadcrumbs invalid, diagnostic ERROR) when it is a placeholder (fx = fy = 1),
  # zero or non-finite, has its principal point outside the image, or an fx more than this fraction away
  # from focal_length_px (the f the depth gain was calibrated with: gamma = L f).
  focal_tolerance: 0.2
  # Intrinsics from a calibration file instead of camera/camera_info (camera_info_manager URL: file://,
  # package://, ${ROS_HOME}; e.g. the ost.yaml of Debian's camera_calibration). Empty: the topic.
  camera_info_url: ""
  # No CameraInfo yet: no breadcrumbs for this long (image time) after the first snake state, then the
  # calibrated focal length and the image centre (a camera that publishes none), s.
  camera_info_wait_s: 1.0
  # The calibrate service writes user_calibration_file (default ${ROS_HOME}/convoy/<namespace>/calibration.yaml,
  # ROS_HOME defaulting to ~/.ros), never into the package; when the file exists it overrides
  # depth_gain / focal_length_px at start-up (load_user_calibration: false to ignore it).
  load_user_calibration: true
