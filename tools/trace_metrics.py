"""Metrics computed from a run's trace.csv beyond those of metrics.json (docs/metrics.md).

moving_desired_error(): the desired error (follower odometry vs the planner's desired point) while
the leader moves, after the follower first came within 5 cm of the desired point. DESIGN.md's
desired error counts from that first instant, so its maximum is ~5 cm by construction (the tail of
the initial catch-up); the thesis's < 4 cm (Fig 6.8) is about following a moving target, which is
what this measures. Used by launch/test/check_closed_loop.py and tools/compare_laws.py.

min_gap_error(): the closest the follower came to the leader, as gap error (negative: closer than the
follow distance) — what a stop costs.

omega_ripple(): how much the commanded turn rate oscillates about its own 1 s running mean while the
leader moves, after settling (RMS, rad/s): a heading loop that limit-cycles shows up here even when
the position error stays small (thesis Table 6.1's heading gains on the Pioneer's turn acceleration).
"""
import csv
import math

SETTLE_M = 0.05          # DESIGN.md's 5 cm start rule
MOVING_MPS = 1e-3        # the leader counts as moving above this speed


def load(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def num(row, key):
    try:
        return float(row[key])
    except (KeyError, ValueError, TypeError):
        return math.nan


def moving_desired_error(rows, name):
    """(max, rms) in m of the desired error while the leader moves, after settling; (None, None) if none."""
    settled = False
    errors = []
    for r in rows:
        e = num(r, name + "_desired_error")
        if not math.isfinite(e):
            continue
        settled = settled or e < SETTLE_M
        if settled and abs(num(r, "leader_v")) > MOVING_MPS:
            errors.append(e)
    if not errors:
        return None, None
    return max(errors), math.sqrt(sum(e * e for e in errors) / len(errors))


def min_gap_error(rows, name):
    """Most negative gap error in m (how much closer than the follow distance the follower came, from
    ground truth, every row); None if there is none."""
    gaps = [g for g in (num(r, name + "_gap_error") for r in rows) if math.isfinite(g)]
    return min(gaps) if gaps else None


def omega_ripple(rows, name, window_s=1.0):
    """RMS in rad/s of cmd_omega minus its centred running mean over window_s, while the leader moves after
    settling; None if there is nothing to measure."""
    t = [num(r, "t") for r in rows]
    w = [num(r, name + "_cmd_omega") for r in rows]
    e = [num(r, name + "_desired_error") for r in rows]
    v = [abs(num(r, "leader_v")) for r in rows]
    settled = False
    keep = []
    for i in range(len(rows)):
        settled = settled or (math.isfinite(e[i]) and e[i] < SETTLE_M)
        keep.append(settled and v[i] > MOVING_MPS and math.isfinite(w[i]))
    dt = (t[-1] - t[0]) / max(1, len(t) - 1) if len(t) > 1 else 0.05
    half = max(1, int(round(0.5 * window_s / dt)))
    sq = []
    for i, k in enumerate(keep):
        if not k or i < half or i + half >= len(rows):
            continue
        win = [x for x in w[i - half:i + half + 1] if math.isfinite(x)]
        if win:
            sq.append((w[i] - sum(win) / len(win)) ** 2)
    return math.sqrt(sum(sq) / len(sq)) if sq else None
