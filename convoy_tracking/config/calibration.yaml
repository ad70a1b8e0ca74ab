# convoy_tracking calibration (thesis Sec 3.2.1, Table 6.1); the calibrate service rewrites this file.
# focal length f = x_c / tan(theta) (Eq 3.10), px
focal_length_px: 835.235
# depth gain gamma = D b (Eq 3.15), m px (b: the target's vertical side in the image, px)
depth_gain: 50.067
