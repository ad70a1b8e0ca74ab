# Pan controller (convoy_tracking/PanControllerNodelet, docs/pan.md): keeps the snake's centroid
# centred with a camera on a pan joint (the simulator's, or a Canon VC-C4 through p2os).
deadband_deg: 2.0          # deg: a centroid this close to the optical axis leaves the pan where it is (~29 px at f 835 px)
max_rate_dps: 90.0         # deg/s: the command's slew limit (VC-C4: up to 90)
limit_deg: 98.0            # deg: commands stay within +-limit_deg of body x (VC-C4: +-98)
search_rate_dps: 30.0      # deg/s: the sweep while the target is lost
search_delay_s: 0.5        # s: lost this long before the sweep starts
# base_frame: follower0/base_link   # default "<namespace>/base_link" (follower.launch sets it)
# focal_length_px: 835.235          # px: used until camera/camera_info arrives
