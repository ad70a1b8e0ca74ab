#!/usr/bin/env python3
"""plot_run.py DIR: the figures of thesis Ch. 6 (Fig 6.1-6.12) from a run's DIR/trace.csv.

Reads DIR/trace.csv (columns: t, leader_x, leader_y, leader_yaw, leader_v, then per follower
<f>_x, <f>_y, <f>_yaw (world truth), <f>_odom_x ... <f>_ctrl_wl, "nan" where missing; written by
convoy_sim's recorder) and DIR/metrics.json if present, and writes PNGs into DIR:

  fig_path.png      inertial path of desired and actual with breadcrumbs, odom frame (Fig 6.1/6.7),
                    plus a world-frame panel with the leader's true path
  fig_position.png  x, y actual vs desired and their errors (Fig 6.2/6.8)
  fig_velocity.png  desired vs actual speed and the error (Fig 6.3/6.9)
  fig_heading.png   heading and heading rate, desired vs actual, and errors (Fig 6.4/6.10)
  fig_phi.png       snake principal angle (Fig 6.5/6.11)
  fig_sliding.png   sliding surfaces and control inputs (Fig 6.6/6.12)

With several followers the first one's figures are fig_*.png and the others' fig_*_<f>.png, and
  fig_convoy.png    every vehicle's true path (world) and every follower's gap error against time
Columns that are missing or all-nan are skipped; each figure says what it could not show.
Run with /usr/bin/python3 (matplotlib, Agg backend). Exit status 0 on success, 2 on bad input.
"""
import argparse
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

FOLLOWER_FIELDS = [
    "x", "y", "yaw", "odom_x", "odom_y", "odom_yaw", "odom_v", "odom_omega", "des_status", "des_x", "des_y",
    "des_path_angle", "des_speed", "des_path_angle_rate", "desired_error", "path_deviation", "gap_error",
    "clearance", "snake_status", "snake_phi", "snake_area", "crumb_new", "crumb_valid", "crumb_x", "crumb_y",
    "crumb_odom_x", "crumb_odom_y", "cmd_v", "cmd_omega", "ctrl_status", "ctrl_err_x", "ctrl_err_y",
    "ctrl_err_th", "ctrl_s_x", "ctrl_s_y", "ctrl_s_th", "ctrl_ueq_r", "ctrl_ueq_l", "ctrl_wr", "ctrl_wl",
    "snake_x", "snake_y", "tracked_ahead", "vehicle_gap", "leader_path_deviation",
]


def to_float(s):
    try:
        return float(s)
    except (TypeError, ValueError):
        return math.nan


def read_trace(path):
    with open(path, newline="") as f:
        reader = csv.reader(f)
        try:
            header = [h.strip() for h in next(reader)]
        except StopIteration:
            raise ValueError("%s is empty" % path)
        rows = [r for r in reader if r]
    cols = {}
    for i, name in enumerate(header):
        cols[name] = np.array([to_float(r[i]) if i < len(r) else math.nan for r in rows], dtype=float)
    return cols


def followers_of(cols):
    found = []
    for name in cols:
        if name.endswith("_odom_yaw"):  # (not _odom_x: <f>_crumb_odom_x would match too)
            f = name[: -len("_odom_yaw")]
            if f and f not in found:
                found.append(f)
    return found


def wrap(a):
    return (a + np.pi) % (2 * np.pi) - np.pi


class Figure:
    """A figure that records which series it could not draw."""

    def __init__(self, title, nrows, ncols, size):
        self.fig, axes = plt.subplots(nrows, ncols, figsize=size, squeeze=False)
        self.axes = axes.ravel()
        self.fig.suptitle(title)
        self.missing = []
        self.bottom = 0.03  # room under the axes (for a note)

    def line(self, ax, t, y, label, name, **kw):
        if t is None or y is None or not np.any(np.isfinite(y)):
            self.missing.append(name)
            return False
        ax.plot(t, y, label=label, **kw)
        return True

    def save(self, path):
        for ax in self.axes:
            if ax.get_legend_handles_labels()[0]:
                ax.legend(fontsize=8, loc="best")
            ax.grid(True, alpha=0.3)
        if self.missing:
            self.fig.text(0.01, 0.005, "missing (no finite data): " + ", ".join(sorted(set(self.missing))),
                          fontsize=7, color="firebrick")
        self.fig.tight_layout(rect=(0, self.bottom, 1, 0.95))
        self.fig.savefig(path, dpi=110)
        plt.close(self.fig)
        return sorted(set(self.missing))


def metrics_text(metrics, follower):
    if not isinstance(metrics, dict):
        return ""
    flat = {}

    def walk(prefix, obj):
        if isinstance(obj, dict):
            for k, v in obj.items():
                walk(prefix + [str(k)], v)
        elif isinstance(obj, (int, float)) and not isinstance(obj, bool):
            flat[".".join(prefix)] = obj

    walk([], metrics)
    keys = [k for k in flat if follower in k] or list(flat)
    keys = [k for k in keys if any(w in k for w in ("desired_error", "path_deviation", "gap", "clearance", "lost"))] \
        or keys
    return "\n".join("%s = %.4g" % (k, flat[k]) for k in keys[:8])


def plot_follower(cols, f, out_dir, suffix, metrics):
    def c(field):
        return cols.get("%s_%s" % (f, field))

    t = cols.get("t")
    written = {}

    # --- Fig 6.1 / 6.7: inertial path with breadcrumbs (odom frame) + world panel ---
    fig = Figure("%s: inertial path of the desired and actual path with breadcrumbs" % f, 1, 2, (13, 6))
    ax = fig.axes[0]
    ax.set_title("odometry frame (Fig 6.1/6.7)")
    if fig.line(ax, c("des_x"), c("des_y"), "desired", "des_x/des_y", color="tab:blue"):
        i0 = np.flatnonzero(np.isfinite(c("des_x")) & np.isfinite(c("des_y")))
        ax.plot(c("des_x")[i0[0]], c("des_y")[i0[0]], "s", color="tab:blue", label="initial desired")
    if fig.line(ax, c("odom_x"), c("odom_y"), "actual (odometry)", "odom_x/odom_y", color="k", ls="--"):
        i0 = np.flatnonzero(np.isfinite(c("odom_x")) & np.isfinite(c("odom_y")))
        ax.plot(c("odom_x")[i0[0]], c("odom_y")[i0[0]], "o", color="k", label="initial condition")
    cx, cy = c("crumb_odom_x"), c("crumb_odom_y")
    if cx is not None and cy is not None and np.any(np.isfinite(cx)):
        sel = np.isfinite(cx) & np.isfinite(cy)
        new, valid = c("crumb_new"), c("crumb_valid")
        if new is not None and np.any(np.isfinite(new)):
            sel &= new > 0.5
        if valid is not None and np.any(np.isfinite(valid)):
            sel &= valid > 0.5
        if np.any(sel):
            ax.plot(cx[sel], cy[sel], "x", color="tab:red", label="breadcrumbs")
            ax.plot(cx[sel][0], cy[sel][0], "D", color="tab:red", mfc="none", ms=9, label="initial breadcrumb")
        else:
            fig.missing.append("breadcrumbs (none new and valid)")
    else:
        fig.missing.append("crumb_odom_x/crumb_odom_y")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.axis("equal")
    ax = fig.axes[1]
    ax.set_title("world frame (ground truth)")
    fig.line(ax, cols.get("leader_x"), cols.get("leader_y"), "leader (true)", "leader_x/leader_y", color="tab:green")
    fig.line(ax, c("x"), c("y"), "%s (true)" % f, "x/y", color="k", ls="--")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.axis("equal")
    txt = metrics_text(metrics, f)
    if txt:
        ax.text(0.02, 0.98, txt, transform=ax.transAxes, va="top", fontsize=7, family="monospace",
                bbox=dict(facecolor="white", alpha=0.8))
    written["fig_path"] = fig.save(os.path.join(out_dir, "fig_path%s.png" % suffix))

    # --- Fig 6.2 / 6.8: positions and errors ---
    fig = Figure("%s: inertial positions (Fig 6.2/6.8)" % f, 1, 2, (13, 5))
    a, b = fig.axes
    a.set_title("(a) actual and desired position")
    fig.line(a, t, c("odom_x"), "x actual", "odom_x", color="tab:blue", ls="--")
    fig.line(a, t, c("des_x"), "x desired", "des_x", color="tab:blue")
    fig.line(a, t, c("odom_y"), "y actual", "odom_y", color="tab:orange", ls="--")
    fig.line(a, t, c("des_y"), "y desired", "des_y", color="tab:orange")
    a.set_xlabel("t (s)")
    a.set_ylabel("position (m)")
    b.set_title("(b) error actual - desired")
    ex, ey = c("ctrl_err_x"), c("ctrl_err_y")
    if ex is None or not np.any(np.isfinite(ex)):
        ex = c("odom_x") - c("des_x") if c("odom_x") is not None and c("des_x") is not None else None
    if ey is None or not np.any(np.isfinite(ey)):
        ey = c("odom_y") - c("des_y") if c("odom_y") is not None and c("des_y") is not None else None
    fig.line(b, t, None if ex is None else 100 * ex, "x error", "x error", color="tab:blue")
    fig.line(b, t, None if ey is None else 100 * ey, "y error", "y error", color="tab:orange")
    de = c("desired_error")
    fig.line(b, t, None if de is None else 100 * de, "|error| (desired error metric)", "desired_error", color="gray",
             lw=0.8)
    b.set_xlabel("t (s)")
    b.set_ylabel("error (cm)")
    written["fig_position"] = fig.save(os.path.join(out_dir, "fig_position%s.png" % suffix))

    # --- Fig 6.3 / 6.9: velocities ---
    fig = Figure("%s: velocity (Fig 6.3/6.9)" % f, 1, 2, (13, 5))
    a, b = fig.axes
    a.set_title("(a) desired and actual speed")
    fig.line(a, t, c("des_speed"), "desired", "des_speed", color="tab:blue")
    fig.line(a, t, c("odom_v"), "actual (odometry)", "odom_v", color="k", ls="--")
    fig.line(a, t, c("cmd_v"), "commanded", "cmd_v", color="tab:red", lw=0.7, alpha=0.7)
    a.set_xlabel("t (s)")
    a.set_ylabel("speed (m/s)")
    b.set_title("(b) error actual - desired")
    if c("odom_v") is not None and c("des_speed") is not None:
        fig.line(b, t, c("odom_v") - c("des_speed"), "speed error", "speed error", color="tab:purple")
    else:
        fig.missing.append("speed error")
    b.set_xlabel("t (s)")
    b.set_ylabel("m/s")
    written["fig_velocity"] = fig.save(os.path.join(out_dir, "fig_velocity%s.png" % suffix))

    # --- Fig 6.4 / 6.10: heading and heading rate ---
    fig = Figure("%s: heading and heading rate (Fig 6.4/6.10)" % f, 2, 2, (13, 8))
    a, b, cc, d = fig.axes
    a.set_title("(a) heading")
    yaw, pa = c("odom_yaw"), c("des_path_angle")
    fig.line(a, t, None if yaw is None else np.degrees(yaw), "actual", "odom_yaw", color="k", ls="--")
    fig.line(a, t, None if pa is None else np.degrees(pa), "desired (path angle)", "des_path_angle", color="tab:blue")
    a.set_ylabel("deg")
    b.set_title("(b) heading error")
    eth = c("ctrl_err_th")
    if (eth is None or not np.any(np.isfinite(eth))) and yaw is not None and pa is not None:
        eth = wrap(yaw - pa)
    fig.line(b, t, None if eth is None else np.degrees(eth), "heading error", "heading error", color="tab:red")
    b.set_ylabel("deg")
    cc.set_title("(a) heading rate")
    om, par = c("odom_omega"), c("des_path_angle_rate")
    fig.line(cc, t, None if om is None else np.degrees(om), "actual", "odom_omega", color="k", ls="--")
    fig.line(cc, t, None if par is None else np.degrees(par), "desired", "des_path_angle_rate", color="tab:blue")
    cc.set_ylabel("deg/s")
    cc.set_xlabel("t (s)")
    d.set_title("(b) heading rate error")
    if om is not None and par is not None:
        fig.line(d, t, np.degrees(om - par), "rate error", "heading rate error", color="tab:red")
    else:
        fig.missing.append("heading rate error")
    d.set_ylabel("deg/s")
    d.set_xlabel("t (s)")
    written["fig_heading"] = fig.save(os.path.join(out_dir, "fig_heading%s.png" % suffix))

    # --- Fig 6.5 / 6.11: principal angle ---
    fig = Figure("%s: principal rotation angle of the visual snake (Fig 6.5/6.11)" % f, 1, 1, (10, 4.5))
    a = fig.axes[0]
    phi = c("snake_phi")
    fig.line(a, t, None if phi is None else np.degrees(phi), "Phi", "snake_phi", color="tab:blue", marker=".",
             ls="none", ms=2)
    a.set_xlabel("t (s)")
    a.set_ylabel("Phi (deg)")
    written["fig_phi"] = fig.save(os.path.join(out_dir, "fig_phi%s.png" % suffix))

    # --- Fig 6.6 / 6.12: sliding surfaces and control inputs ---
    fig = Figure("%s: sliding surface and control input values (Fig 6.6/6.12)" % f, 1, 3, (16, 5))
    a, b, w = fig.axes
    a.set_title("(a) sliding surfaces")
    fig.line(a, t, c("ctrl_s_x"), "s_x (m)", "ctrl_s_x")
    fig.line(a, t, c("ctrl_s_y"), "s_y (m)", "ctrl_s_y")
    fig.line(a, t, c("ctrl_s_th"), "s_theta (rad)", "ctrl_s_th")
    a.set_xlabel("t (s)")
    b.set_title("(b) control inputs")
    fig.line(b, t, c("cmd_v"), "forward speed v (m/s)", "cmd_v", color="tab:blue")
    fig.line(b, t, c("cmd_omega"), "turn rate omega (rad/s)", "cmd_omega", color="tab:red")
    b.set_xlabel("t (s)")
    w.set_title("wheel rates (rad/s)")
    fig.line(w, t, c("ctrl_wr"), "right", "ctrl_wr", color="tab:green")
    fig.line(w, t, c("ctrl_wl"), "left", "ctrl_wl", color="tab:olive")
    fig.line(w, t, c("ctrl_ueq_r"), "u_eq right", "ctrl_ueq_r", color="tab:green", ls=":")
    fig.line(w, t, c("ctrl_ueq_l"), "u_eq left", "ctrl_ueq_l", color="tab:olive", ls=":")
    w.set_xlabel("t (s)")
    written["fig_sliding"] = fig.save(os.path.join(out_dir, "fig_sliding%s.png" % suffix))
    return written


def plot_convoy(cols, followers, out_dir, metrics):
    """fig_convoy.png: every vehicle's true path in the world frame, and every follower's gap error
    (distance to the vehicle it follows minus the follow distance) and body gap against time."""
    t = cols["t"]
    fig = Figure("convoy of %d: paths (world) and gap errors" % (len(followers) + 1), 1, 2, (14, 6))
    ax, ag = fig.axes
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    fig.line(ax, cols.get("leader_x"), cols.get("leader_y"), "leader", "leader_x/y", color="k", lw=2.0)
    for i, f in enumerate(followers):
        c = colours[i % len(colours)]
        fig.line(ax, cols.get(f + "_x"), cols.get(f + "_y"), f, f + "_x/y", color=c, lw=1.0)
        fig.line(ag, t, cols.get(f + "_gap_error"), "%s gap error" % f, f + "_gap_error", color=c)
        fig.line(ag, t, cols.get(f + "_vehicle_gap"), "%s closest body" % f, f + "_vehicle_gap", color=c, ls=":",
                 lw=0.8)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m] (world)")
    ax.set_ylabel("y [m]")
    ax.set_title("true paths: each follower retraces the leader's")
    ag.axhline(0.0, color="grey", lw=0.5)
    ag.set_xlabel("t [s]")
    ag.set_ylabel("[m]")
    ag.set_title("gap error (solid) and closest body-to-body gap (dotted)")
    if isinstance(metrics, dict):
        by = {m.get("name"): m for m in metrics.get("followers", []) if isinstance(m, dict)}
        lines = []
        for f in followers:
            m = by.get(f, {})

            def num(k, scale=1.0, fmt="%.2f"):
                v = m.get(k)
                return fmt % (v * scale) if isinstance(v, (int, float)) else "-"
            lines.append("%s: leader path dev max %s cm, gap ratio L2 %s / peak %s, min gap %s cm, swaps %s" % (
                f, num("max_leader_path_deviation_m", 100.0), num("gap_error_ratio_l2"), num("gap_error_ratio_peak"),
                num("min_vehicle_gap_m", 100.0), num("identity_swaps", 1.0, "%d")))
        fig.bottom = 0.03 + 0.028 * len(lines)
        fig.fig.text(0.01, 0.03, "\n".join(lines), fontsize=8, va="bottom", family="monospace")
    return {"fig_convoy": fig.save(os.path.join(out_dir, "fig_convoy.png"))}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dir", help="run directory holding trace.csv (and metrics.json)")
    args = ap.parse_args(argv)
    trace = os.path.join(args.dir, "trace.csv")
    if not os.path.isfile(trace):
        print("plot_run: %s not found" % trace, file=sys.stderr)
        return 2
    try:
        cols = read_trace(trace)
    except (ValueError, OSError) as e:
        print("plot_run: %s" % e, file=sys.stderr)
        return 2
    if "t" not in cols or cols["t"].size == 0:
        print("plot_run: %s has no 't' column or no rows" % trace, file=sys.stderr)
        return 2
    metrics = None
    mpath = os.path.join(args.dir, "metrics.json")
    if os.path.isfile(mpath):
        try:
            with open(mpath) as f:
                metrics = json.load(f)
        except (ValueError, OSError) as e:
            print("plot_run: ignoring %s: %s" % (mpath, e), file=sys.stderr)
    followers = followers_of(cols)
    if not followers:
        print("plot_run: no follower columns (<f>_odom_yaw) in %s" % trace, file=sys.stderr)
        return 2
    for i, f in enumerate(followers):
        suffix = "" if i == 0 else "_%s" % f
        written = plot_follower(cols, f, args.dir, suffix, metrics)
        for name, missing in written.items():
            note = ("  (missing: %s)" % ", ".join(missing)) if missing else ""
            print("%s%s.png%s" % (os.path.join(args.dir, name), suffix, note))
    if len(followers) > 1:
        for name, missing in plot_convoy(cols, followers, args.dir, metrics).items():
            note = ("  (missing: %s)" % ", ".join(missing)) if missing else ""
            print("%s.png%s" % (os.path.join(args.dir, name), note))
    return 0


if __name__ == "__main__":
    sys.exit(main())
