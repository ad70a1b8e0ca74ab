# The thesis's planner (Ch. 4): every switch that departs from the thesis (their comments here, in
# default.yaml and planner_params.h say so), at the thesis's value. Loaded over default.yaml by follower.launch preset:=thesis (docs/parameters.md,
# "The thesis's behaviour"); any argument given to follower.launch still wins over it. Every key here
# is a key of default.yaml (launch/test/test_follower_launch.py checks it). Table 6.1's values
# (follow distance, cutoff, uniqueness radius, ...) are default.yaml's already.
spacing: constant_distance       # the gap is follow_distance_m along the leader's path
speed_hold_s: 0.0                # a non-unique crumb zeroes the speed input at once (Eq 4.8)
smooth_desired: false            # the desired point jumps to one follow distance behind at every crumb
restart_speed_after_stop: false  # Eq 4.6 after a standstill measures from the last accepted crumb
chord_parametrization: false     # tau is the crumbs' time
forget_search_arc_m: 0.0         # the crumb closest to the follower is searched over all crumbs
keep_follow_distance: false      # the desired point coasts on the decaying speed after the leader stops
reproject_desired: false         # (default.yaml's too) on each new cubic, one follow distance behind the leader's point
gate_leader: false               # every breadcrumb is taken
use_leader_position: false       # the follow-distance cap moves only at the breadcrumbs
brake_for_leader: false          # (default.yaml's too) no braking on the leader track's estimate
