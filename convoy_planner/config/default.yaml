# convoy_planner defaults (thesis Table 6.1 where the thesis gives a value). Loaded into the
# planner nodelet's private namespace by launch/planner.launch. The five marked [live] can be
# changed at run time with dynamic_reconfigure (rqt_reconfigure), the thesis's Tcl/Tk calls.
# Every default here equals PlannerParams / RosParams (planner_params.h, planner_ros.h) and cfg/Planner.cfg:
# test/params_consistency_test.cpp fails when they drift (docs/parameters.md). An unknown key in the
# planner's private namespace refuses the start, naming the nearest known key.

# --- Table 6.1 -------------------------------------------------------------------------------
follow_distance_m: 1.0     # [live] arc length from the leader's point on the cubic back to the desired point, m (Sec 4.1.3)
spacing: constant_distance # constant_distance (the thesis: the gap is follow_distance_m) | time_headway: the gap along the
                           #   leader's path is follow_distance_m + time_headway_s * the follower's own odometry speed
                           #   (issue 16: a convoy that does not amplify gap errors down the line, docs/spacing.md)
time_headway_s: 1.0        # [live] h of time_headway, s (ACC uses 0.8-2.2 s); unused with constant_distance
headway_speed_cutoff_hz: 0.2  # that speed is low-passed at this cutoff, Hz (unfiltered, the point's speed oscillates at the cap)
headway_on_odometry: false # v of time_headway: false = the speed of the follower's own desired point (what it is told to
                           #   drive); true = its odometry speed (a derivative loop through latency and base lag: chatters)
forget_distance_m: 0.5     # [live] crumbs this far behind the follower are forgotten, m (Sec 4.1.2); also the initial line's reach (Sec 4.1.5)
cutoff_hz: 0.2             # [live] low-pass cutoff of the desired speed, Hz (Eq 4.7 uses omega_c = 2 pi cutoff_hz)
uniqueness_radius_m: 0.05  # [live] a crumb within this of the last accepted one is dropped and the speed input set to 0, m (Eq 4.8; 3 sigma of snake noise)
initial_fill: 10           # INITIAL_FILL: artificial crumbs laid on the first crumb's line (Sec 4.1.5)

# --- choices the thesis leaves open ------------------------------------------------------------
capacity: 1000             # ring-buffer capacity, crumbs; overflow drops the oldest with a warning
initial_time_min_s: 10.0   # t1 (first crumb time since start) is clamped to [min, max] s; the fill's times run
initial_time_max_s: 30.0   #   from -t1 to t1 (Sec 4.1.5); 10 s keeps the fill's virtual speed near 0.1 m/s
speed_hold_s: 1.5          # a non-unique crumb zeroes the speed input only after this long without a unique one, s
                           #   (0 = the thesis: at once; at 5 cm/s and 1 Hz that halves the speed, docs/planner.md)
smooth_desired: true       # the published desired point moves continuously (projected onto each new cubic, then v_f plus
                           #   a bounded catch-up towards the thesis's point); false = the thesis's jump at every crumb
catchup_gain_per_s: 0.5    # catch-up rate per m of arc between the published and the thesis's point, 1/s
max_catchup_mps: 0.05      # bound of that catch-up speed, m/s ...
catchup_speed_fraction: 0.3  #   ... or this fraction of v_f, whichever is larger (a 0.5 m/s leader is caught up at 0.15 m/s)
max_point_accel_mps2: 0.25 # the published point's speed changes at most this fast, m/s^2, and it brakes to meet the
                           #   follow-distance cap (keep it under the controller's and the base's limits); 0 = unlimited.
                           #   DesiredState.speed is that point's own speed: the controller's feed-forward matches it
brake_for_leader: false    # while the leader track shows the leader braking, the desired point keeps a speed from which it
                           #   stops (max_point_accel_mps2) behind where the leader will stand, instead of running into the
                           #   follow-distance cap at its old speed; false = the cap alone (docs/spacing.md, issue 16's stops)
restart_speed_after_stop: true  # after a standstill Eq 4.6 measures the first step from the last crumb (the leader still
                           #   stood then), not from the last accepted crumb long before; false = the thesis
chord_parametrization: true  # tau runs with the distance along the crumbs, not their time: a cubic in time cannot follow a
                           #   leader that speeds up from rest and swings across the path at the corner; false = the thesis
forget_search_arc_m: 4.0   # the crumb closest to the follower is searched only this far back along the crumbs, m (a path
                           #   that crosses itself, e.g. a full lap, would otherwise keep the whole lap); 0 = the thesis
keep_follow_distance: true # the desired point never closes in on the leader past the follow distance (from the latest
                           #   crumb, unique or not, plus v_f times the time since); false = the thesis, which coasts on
                           #   the decaying speed after the leader stops (~v / omega_c too close)
max_crumb_gap_s: 1.0       # waits between accepted crumbs longer than this are cut to it in the fit's time, s
                           #   (a leader that stood still must not squeeze the older crumbs to one end of tau)
stale_timeout_s: 3.0       # no breadcrumb for this long: status STALE, desired speed decays to 0 through the low-pass, s
closest_tau_max: 1.1       # closest point to the newest crumb searched over tau in [0, this] (Sec 4.1.3)
closest_samples: 111       # coarse samples of that search (then refined), count
min_fit_crumbs: 4          # forgetting never leaves fewer crumbs than this (a cubic needs 4)
gate_leader: true          # every breadcrumb and leader position must lie where the vehicle ahead can be (a filter of its
                           #   position, speed and acceleration; docs/planner.md "Identity"): refused ones are counted, not used
leader_sigma_m: 0.03       # noise of a measured leader position in odom, m (never below the true noise: true ones get refused)
leader_jerk_sigma_mps3: 0.5  # the leader's white jerk (how fast its acceleration can change), m/s^3
leader_gate_nis: 16.0      # the gate on the normalised innovation squared (2 dof; 16: 0.03 % of true measurements refused)
leader_reinit_s: 5.0       # no accepted measurement for this long: the next one starts a new track, s
leader_init_speed_sigma_mps: 1.0    # prior std of the leader's velocity at a new track, m/s
leader_init_accel_sigma_mps2: 1.0   # prior std of its acceleration, m/s^2
leader_late_s: 1.0         # a measurement up to this much older than the newest (out of order: a breadcrumb waiting for tf)
                           #   is gated against the track as it was at its time, s
lost_max_time_s: 20.0      # path memory on loss: with the target lost the desired point goes on along the remembered cubic
                           #   to one follow distance behind where the leader was last seen (never past the newest crumb)
                           #   and brakes to rest there (status LOST_FOLLOWING_PATH, then LOST_STOPPED); after this long
                           #   lost it brakes where it is, s; 0 = no memory: the loss is ignored here and the controller
                           #   stops on the tracker's word (STOPPED_LOST, zero command), the behaviour before issue 11
                           #   (follower.launch lost_memory:=false)
lost_max_distance_m: 3.0   # ... or after the desired point moved this far since the loss, m
lost_max_leader_speed_mps: 1.2  # re-acquisition: a measurement after a loss must lie within this speed times the time
                           #   lost (+ 4 leader_sigma_m) of where the leader was last seen, m/s; else refused
reproject_desired: false   # false (thesis): on each new crumb the desired point is one follow distance behind the leader's point;
                           #   true: the previous desired point is projected onto the new cubic (no jumps, may drift)

# --- ROS side ------------------------------------------------------------------------------------
cycle: timer               # timer: a cycle at rate_hz; leader_position: one cycle per leader_position message (every
                           #   camera frame, at its stamp; the lock-step simulation sets it, docs/simulation.md)
rate_hz: 30.0              # planner cycle and output rate with cycle: timer, Hz (sim time when /use_sim_time is set)
odom_frame: odom           # the follower's odometry frame (planner.launch sets "<name>/odom")
base_frame: base_link      # the follower's body frame (planner.launch sets "<name>/base_link")
path_samples: 50           # poses in planned_path (tau 0..1), count
tf_wait_s: 0.5             # a breadcrumb waits up to this for tf odom <- its frame at its stamp, then is dropped, s
odom_timeout_s: 0.5        # odometry older than this is not used as the follower's position (tf is), s
use_leader_position: true  # the cap also follows the tracker's every-frame relative position on leader_position
                           #   (docs/planner.md); false = the thesis (follower.launch leader_position:=false)
