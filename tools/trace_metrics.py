"""Metrics computed from a run's trace.csv beyond those of metrics.json (docs/metrics.md).

moving_desired_error(): the desired error (follower odometry vs the planner's desired point) while
the leader moves, after the follower first came within 5 cm of the desired point. DESIGN.md's
desired error counts from that first instant, so its maximum is ~5 cm by construction (the tail of
the initial catch-up); the thesis's < 4 cm (Fig 6.8) is about following a moving target, which is
what this measures. Used by launch/test/check_closed_loop.py and tools/compare_laws.py.

min_gap_error(): the closest the follower came to the leader, as gap error (negative: closer than the
follow distance) — what a stop costs.

loss_episodes(): every interval the tracker had no target (lost or acquiring) and what the follower did
meanwhile (issue 11's path memory): deviation from the leader's path, how far along that path it got
against where the leader was last seen, how long it stood, when it drove again after re-acquisition and
how hard the command changed then. `python3 tools/trace_metrics.py lost DIR/trace.csv` prints them.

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


LOST_STATUSES = (2.0, 3.0)  # SnakeState STATUS_LOST, STATUS_ACQUIRING: no measurement
RESUMED_MPS = 0.01          # the follower drives again above this commanded speed


class _LeaderPath:
    """The leader's ground-truth trajectory as a polyline with arc length, growing row by row."""

    def __init__(self):
        self.pts = []
        self.arc = []

    def add(self, x, y):
        if not (math.isfinite(x) and math.isfinite(y)):
            return
        if self.pts and math.hypot(x - self.pts[-1][0], y - self.pts[-1][1]) < 1e-4:
            return
        self.arc.append(self.arc[-1] + math.hypot(x - self.pts[-1][0], y - self.pts[-1][1]) if self.pts else 0.0)
        self.pts.append((x, y))

    def project(self, x, y):
        """Arc length of the point of the path nearest (x, y) (before the start: negative, along the start)."""
        best, best_s = math.inf, 0.0
        for i in range(len(self.pts) - 1):
            (ax, ay), (bx, by) = self.pts[i], self.pts[i + 1]
            dx, dy = bx - ax, by - ay
            ll = dx * dx + dy * dy
            u = ((x - ax) * dx + (y - ay) * dy) / ll
            if i > 0:
                u = max(u, 0.0)
            u = min(u, 1.0)
            d = math.hypot(ax + u * dx - x, ay + u * dy - y)
            if d < best:
                best, best_s = d, self.arc[i] + u * math.sqrt(ll)
        return best_s


def loss_episodes(rows, name, follow_distance=1.0, resume_window_s=3.0):
    """One dict per interval without a target after the first tracked frame:
    t_lost, t_back (None: never re-acquired), lost_s; max_deviation_m (the follower's path deviation while
    lost); behind_last_seen_m (arc along the leader's path from the farthest point the follower reached
    while lost to where the leader was when last seen: >= 0 means it never went beyond, about the follow
    distance means it stopped where the memory says); past_stop_m (how far beyond the last seen position
    minus the follow distance it got: the braking); stood_s (time at |v| < 1 mm/s while lost);
    resume_s (re-acquisition to a commanded speed > 1 cm/s; None if it never drove again);
    max_dv_dt, max_domega_dt (the largest change of the commanded speed and turn rate per second in
    resume_window_s after the re-acquisition: m/s^2, rad/s^2)."""
    path = _LeaderPath()
    episodes = []
    cur = None
    seen = None  # arc of the leader at the last tracked row
    tracked_once = False
    prev = None
    for r in rows:
        t = num(r, "t")
        path.add(num(r, "leader_x"), num(r, "leader_y"))
        st = num(r, name + "_snake_status")
        lost = st in LOST_STATUSES
        if not lost and st == 1.0:
            tracked_once = True
            if cur is not None and cur["t_back"] is None:
                cur["t_back"] = t
            seen = path.arc[-1] if path.arc else 0.0
        if lost and tracked_once:
            if cur is None or cur["t_back"] is not None:
                if cur is not None:
                    episodes.append(cur)
                cur = {"t_lost": t, "t_back": None, "seen_arc": seen, "reach_arc": -math.inf,
                       "max_deviation_m": 0.0, "stood_s": 0.0, "resume_s": None, "max_dv_dt": 0.0,
                       "max_domega_dt": 0.0}
            s_f = path.project(num(r, name + "_x"), num(r, name + "_y"))
            cur["reach_arc"] = max(cur["reach_arc"], s_f)
            dev = num(r, name + "_path_deviation")
            if math.isfinite(dev):
                cur["max_deviation_m"] = max(cur["max_deviation_m"], dev)
            if prev is not None and abs(num(r, name + "_odom_v")) < 1e-3:
                cur["stood_s"] += t - num(prev, "t")
        elif cur is not None and cur["t_back"] is not None and prev is not None:
            since = t - cur["t_back"]
            if cur["resume_s"] is None and abs(num(r, name + "_cmd_v")) > RESUMED_MPS:
                cur["resume_s"] = since
            if since <= resume_window_s:
                dt = t - num(prev, "t")
                if dt > 0:
                    dv = abs(num(r, name + "_cmd_v") - num(prev, name + "_cmd_v")) / dt
                    dw = abs(num(r, name + "_cmd_omega") - num(prev, name + "_cmd_omega")) / dt
                    if math.isfinite(dv):
                        cur["max_dv_dt"] = max(cur["max_dv_dt"], dv)
                    if math.isfinite(dw):
                        cur["max_domega_dt"] = max(cur["max_domega_dt"], dw)
        prev = r
    if cur is not None:
        episodes.append(cur)
    end = num(rows[-1], "t") if rows else 0.0
    for e in episodes:
        e["lost_s"] = (e["t_back"] if e["t_back"] is not None else end) - e["t_lost"]
        e["behind_last_seen_m"] = e["seen_arc"] - e["reach_arc"]
        e["past_stop_m"] = e["reach_arc"] - (e["seen_arc"] - follow_distance)
        del e["seen_arc"], e["reach_arc"]
    return episodes


def final_gap_error(rows, name, window_rows=20):
    """Mean gap error of the last window_rows rows (the last second at 20 rows/s), m; None if none."""
    gaps = [g for g in (num(r, name + "_gap_error") for r in rows[-window_rows:]) if math.isfinite(g)]
    return sum(gaps) / len(gaps) if gaps else None


if __name__ == "__main__":
    import argparse
    import json
    ap = argparse.ArgumentParser(description="metrics of a run's trace.csv beyond metrics.json")
    ap.add_argument("what", choices=["lost"], help="lost: the intervals without a target (loss_episodes)")
    ap.add_argument("trace", help="DIR/trace.csv of a run")
    ap.add_argument("--follower", default="follower0")
    ap.add_argument("--follow-distance", type=float, default=1.0, help="m (the scenario's)")
    a = ap.parse_args()
    trace_rows = load(a.trace)
    out = {"episodes": loss_episodes(trace_rows, a.follower, a.follow_distance),
           "final_gap_error_m": final_gap_error(trace_rows, a.follower)}
    print(json.dumps(out, indent=1, sort_keys=True))
