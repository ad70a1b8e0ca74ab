// tracking_eval sensing: the breadcrumb scatter of the thesis's two standing-target tests through the
// simulated camera device with a sensing profile (docs/sensing.md), the snake, the contour
// rectification and the interface maths, offline.
#pragma once

namespace convoy_tracking_eval
{
/// tracking_eval sensing --scenario FILE [--realism clean|thesis_hardware] [--only EFFECT]
///                       [--study stationary|yaw|both] [--distance M] [--seconds S] [--seed N] [--csv]
/// Exit 0, or 2 on bad usage.
int sensingEval(int argc, char** argv);

}  // namespace convoy_tracking_eval
