// tracking_eval sensing: the breadcrumb scatter of the thesis's two standing-target tests through the
// simulated camera device with a sensing profile (docs/sensing.md), the snake, the contour
// rectification and the interface maths, offline.
#pragma once

namespace convoy_tracking_eval
{
/// tracking_eval sensing --scenario FILE [--realism clean|thesis_hardware] [--only EFFECT]
///                       [--study stationary|yaw|both] [--distance M] [--seconds S] [--seed N] [--csv] [--trace]
///   --trace: every breadcrumb and every lost frame
///   --csv: one line per study: study,camera,seed,crumb_std_cm,frame_std_cm,crumbs,frames,lost_frames,
///          mean_depth_error_cm,mean_lateral_error_cm,crumb_robust_std_cm (1.4826 MAD per axis),
///          pan_amplitude_deg,rms_error_cm,fixed_mount_rms_error_cm (--pan-amplitude-deg A, --pan-period-s T)
/// Exit 0, or 2 on bad usage.
int sensingEval(int argc, char** argv);

}  // namespace convoy_tracking_eval
