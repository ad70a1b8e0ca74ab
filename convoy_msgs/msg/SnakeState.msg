# State of the statistical pressure snake after one camera frame (thesis Sec 3.1-3.2).
# Published by convoy_tracking's snake tracker for every image it processes.
# Why a new message: no standard message carries a contour together with its image moments
# and the tracker's status.
#
# header.stamp:    the stamp of the image this state was computed from (not the processing time)
# header.frame_id: the camera's optical frame (z forward, x right, y down), as in the image

std_msgs/Header header

# --- status (named constants; exactly one holds) ---
uint8 STATUS_IDLE=0          # no colour model yet (nothing to track)
uint8 STATUS_TRACKING=1      # the contour encloses the target; the moments below are valid
uint8 STATUS_LOST=2          # the target was lost this frame; moments hold the last good values
uint8 STATUS_ACQUIRING=3     # a candidate found after a loss is being confirmed (it did not match the last known
                             # target's size and position): not the target yet, no measurement; moments are the candidate's
uint8 status

# --- why it was lost (REASON_NONE while tracking) ---
uint8 REASON_NONE=0
uint8 REASON_AREA_COLLAPSE=1       # enclosed area fell below the minimum
uint8 REASON_COLOUR_MISMATCH=2     # the enclosed colour no longer matches the model
uint8 REASON_LEFT_IMAGE=3          # the contour left the image
uint8 REASON_SELF_INTERSECTION=4   # the contour crossed itself
uint8 REASON_BAD_IMAGE=5           # the image could not be used (empty, encoding, step)
uint8 REASON_NO_MODEL=6            # no colour model has been learned
uint8 REASON_IDENTITY=7            # the contour jumped: area or centroid changed more in a frame than the target can
uint8 REASON_UNCONFIRMED=8         # (ACQUIRING) the candidate is not confirmed as the target yet
uint8 reason

# --- quality flags (bit mask; may be set while tracking) ---
uint8 FLAG_NONE=0
uint8 FLAG_TOUCHES_BORDER=1        # part of the contour lies on the image border
uint8 FLAG_PARTIAL=2               # the target looks partly occluded (shape off a rectangle)
uint8 FLAG_REACQUIRED=4            # this frame re-acquired the target after a loss
uint8 flags

# Control points of the closed contour in image pixels (x right, y down from the top-left
# pixel's centre), counter-clockwise as seen in the image; z is unused (0).
geometry_msgs/Point32[] contour

float64 area_px2        # enclosed area M00, px^2 (Eq 3.5), positive
float64 xc_px           # centroid x (Eq 3.7a), px from the image's left edge
float64 yc_px           # centroid y (Eq 3.7b), px from the image's top edge
float64 l_px            # major extent l = sqrt(3 I1 / A) (Eq 3.9a), px
float64 h_px            # minor extent h = sqrt(3 I2 / A) (Eq 3.9b), px
float64 phi_rad         # principal angle Phi of the major axis from the image x axis, rad, in (-pi/2, pi/2]
                        # (image axes: positive Phi turns from +x towards +y, i.e. clockwise on screen)
float64 colour_match    # mean colour distance eps (Eq 3.4) inside the contour, unitless (lower = better)

uint32 image_width      # px, of the image processed
uint32 image_height     # px
uint32 iterations       # snake iterations spent on this frame
float32 processing_time_ms   # wall time of the snake core for this frame, ms
