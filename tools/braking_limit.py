"""braking_limit.py: the closest approach braking physics allows when the vehicle ahead brakes (issue 16).

At the instant the leader starts to brake (speed v_leader, deceleration leader_decel until it stands)
the follower is at speed v_follower with gap error gap_error0 (positive: farther than its follow
distance). The best any follower can do is keep its speed for the loop latency, then brake at its own
limit follower_decel until it stands. closest_approach() is the most negative gap error of that
ideal pair: both speed profiles integrated exactly (piecewise linear speeds, so the gap is piecewise
quadratic and its minimum lies where the follower's speed falls below the leader's, or where both
stand). No reverse: the speeds stop at 0.
"""
import math


def _speed(v0, decel, delay, t):
    """Speed at t of a vehicle holding v0 for `delay` s, then braking at `decel` (inf: at once) to rest."""
    if t <= delay:
        return v0
    if math.isinf(decel):
        return 0.0
    return max(0.0, v0 - decel * (t - delay))


def _distance(v0, decel, delay, t):
    """Distance covered by t with the same profile."""
    d = v0 * min(t, delay)
    if t <= delay or math.isinf(decel):
        return d
    tb = min(t - delay, v0 / decel)
    return d + v0 * tb - 0.5 * decel * tb * tb


def closest_approach(gap_error0, v_follower, v_leader, follower_decel, leader_decel, latency):
    """Most negative gap error (m) of the ideal follower; see the module text. Decelerations in m/s^2
    (> 0, leader_decel may be inf: a dead stop), speeds in m/s (>= 0), latency in s (>= 0)."""
    for name, v in (("follower_decel", follower_decel), ("leader_decel", leader_decel)):
        if not v > 0.0:
            raise ValueError("%s must be > 0, got %r" % (name, v))
    if v_follower < 0.0 or v_leader < 0.0 or latency < 0.0:
        raise ValueError("speeds and latency must be >= 0")
    t_leader = 0.0 if math.isinf(leader_decel) else v_leader / leader_decel
    t_follower = latency + v_follower / follower_decel
    # candidate times: start, both ends of each vehicle's braking, and where the speeds cross
    candidates = {0.0, latency, t_leader, t_follower}
    if not math.isinf(leader_decel):
        # during the follower's braking: v_f - a_f (t - tau) = v_l - b_l t
        if follower_decel != leader_decel:
            candidates.add((v_follower + follower_decel * latency - v_leader) / (follower_decel - leader_decel))
        # during the latency: v_f = v_l - b_l t
        candidates.add((v_leader - v_follower) / leader_decel)
    end = max(t_leader, t_follower)
    best = gap_error0
    for t in candidates:
        if 0.0 <= t <= end:
            gap = gap_error0 + _distance(v_leader, leader_decel, 0.0, t) - _distance(v_follower, follower_decel, latency, t)
            best = min(best, gap)
    return best
