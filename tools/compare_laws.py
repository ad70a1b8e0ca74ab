#!/usr/bin/env python3
"""compare_laws.py [--rate-factor R] [--scenarios a.yaml,b.yaml] [--laws l1,l2] [--breadcrumb-rates 1,5]
                 [--table NAME] [--out DIR]

`./convoy bench closed-loop`: the closed loop (camera -> snake -> breadcrumbs -> planner -> controller
-> base) of each scenario run once per control law, in the simulated world, judged from ground truth
with the recorder's metrics (docs/metrics.md). Writes DIR/compare.csv, DIR/compare.md, and the
table to docs/generated/NAME.md (NAME `compare` by default; docs/closed_loop.md links to it).
`./convoy bench crumb-rate` runs the 0.5 m/s scenarios at several breadcrumb rates (table `crumbrate`).
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import time

import trace_metrics
from docs_table import write_generated

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_SCENARIOS = ["fixed_target.yaml", "circle_2p75.yaml", "circle_fast.yaml", "circle_fast_stop.yaml"]
DEFAULT_LAWS = ["sliding_mode", "path_frame_smc"]
COLUMNS = [("max_moving_error_m", "max err, leader moving [cm]", 100.0),
           ("rms_moving_error_m", "RMS err, leader moving [cm]", 100.0),
           ("max_desired_error_m", "max desired err [cm]", 100.0),
           ("rms_desired_error_m", "RMS desired err [cm]", 100.0),
           ("max_path_deviation_m", "max path dev [cm]", 100.0),
           ("rms_path_deviation_m", "RMS path dev [cm]", 100.0),
           ("rms_gap_error_m", "RMS gap err [cm]", 100.0),
           ("final_gap_error_m", "final gap err [cm]", 100.0),
           ("min_gap_error_m", "min gap err [cm]", 100.0),
           ("omega_ripple_radps", "turn-rate ripple [mrad/s]", 1000.0),
           ("settle_time_s", "settle [s]", 1.0),
           ("target_lost_s", "target lost [s]", 1.0),
           ("breadcrumbs_accepted", "crumbs", 1.0)]
# --convoy: every follower of each run, judged against the vehicle it follows and the leader's path
CONVOY_COLUMNS = [("max_moving_error_m", "max err, leader moving [cm]", 100.0),
                  ("max_path_deviation_m", "max path dev from the vehicle ahead [cm]", 100.0),
                  ("max_leader_path_deviation_m", "max dev from the leader's path [cm]", 100.0),
                  ("gap_error_peak_m", "gap err peak [cm]", 100.0),
                  ("gap_error_ratio_l2", "gap err L2 / vehicle ahead's", 1.0),
                  ("gap_error_ratio_peak", "gap err peak / vehicle ahead's", 1.0),
                  ("min_vehicle_gap_m", "min vehicle gap [cm]", 100.0),
                  ("vehicle_collisions", "vehicle contacts", 1.0),
                  ("collisions", "contacts (all)", 1.0),
                  ("identity_swaps", "identity swaps", 1.0),
                  ("other_plate_in_view_s", "other plate in view [s]", 1.0),
                  ("target_lost_s", "target lost [s]", 1.0)]


def fmt(v, scale):
    if v is None:
        return "null"
    if isinstance(v, int) and scale == 1.0:
        return str(v)
    return "%.2f" % (v * scale)


def run_dir(out, name, law, hz, leader_position):
    """Where one run of the table goes: the default crumb rate and cap add nothing to the name."""
    return os.path.join(out, "%s_%s%s%s" % (name, law, "" if hz == 1.0 else "_%ghz" % hz,
                                            "_lp" if leader_position == "on" else ""))


def plot_gap(runs, png):
    """Gap error and desired speed over time, one line per run (label, run_dir) of one scenario."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a, b) = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    for label, directory in runs:
        path = os.path.join(directory, "trace.csv")
        if not os.path.exists(path):
            continue
        rows = trace_metrics.load(path)
        t = [trace_metrics.num(r, "t") for r in rows]
        a.plot(t, [100.0 * trace_metrics.num(r, "follower0_gap_error") for r in rows], label=label)
        b.plot(t, [trace_metrics.num(r, "follower0_odom_v") for r in rows], label=label)
    a.axhline(0.0, color="k", lw=0.5)
    a.set_ylabel("gap error [cm]\n(< 0: closer than the follow distance)")
    a.legend()
    a.grid(True, alpha=0.3)
    b.plot(t, [trace_metrics.num(r, "leader_v") for r in rows], "k--", lw=0.8, label="leader")
    b.set_ylabel("speed [m/s]")
    b.set_xlabel("t [s]")
    b.legend()
    b.grid(True, alpha=0.3)
    fig.suptitle(os.path.splitext(os.path.basename(png))[0])
    fig.tight_layout()
    fig.savefig(png, dpi=90)
    plt.close(fig)
    print("[compare] wrote %s" % png)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rate-factor", default="max", help="max (lock-step, as fast as the machine allows) or a number")
    ap.add_argument("--scenarios", default=",".join(DEFAULT_SCENARIOS))
    ap.add_argument("--laws", default=",".join(DEFAULT_LAWS))
    ap.add_argument("--out", default=os.path.join(ROOT, ".runs", "compare"))
    ap.add_argument("--breadcrumb-rates", default="1", help="comma-separated interface rates, Hz (Table 6.1: 1)")
    ap.add_argument("--leader-position", choices=["on", "off"], default=None,
                    help="the planner's cap on the tracker's every-frame relative position (default: the launch's)")
    ap.add_argument("--table", "--markers", dest="table", default="compare",
                    help="write the table to docs/generated/TABLE.md; with several --breadcrumb-rates also the "
                         "prefix of the figures docs/images/TABLE_SCENARIO_crumb_rates.png (--markers: the old name)")
    ap.add_argument("--bench-name", default="closed-loop",
                    help="`./convoy bench NAME`, named in the table's stamp and header")
    ap.add_argument("--no-docs", action="store_true", help="do not write docs/generated/TABLE.md nor the figures")
    ap.add_argument("--convoy", action="store_true",
                    help="a row per follower of each run, with the convoy columns (identity, contacts, string stability)")
    opts = ap.parse_args()
    columns = CONVOY_COLUMNS if opts.convoy else COLUMNS
    rates = [float(r) for r in opts.breadcrumb_rates.split(",")]
    scenarios = [s if os.path.isabs(s) else os.path.join(ROOT, "scenarios", s) for s in opts.scenarios.split(",")]
    laws = opts.laws.split(",")
    os.makedirs(opts.out, exist_ok=True)
    rows = []
    runs = [(scen, law, hz) for scen in scenarios for law in laws for hz in rates]
    for i, (scen, law, hz) in enumerate(runs, 1):
        name = os.path.splitext(os.path.basename(scen))[0]
        out_dir = run_dir(opts.out, name, law, hz, opts.leader_position)
        print("[compare] %d/%d: %s with %s, %g crumbs/s -> %s" % (i, len(runs), name, law, hz, out_dir), flush=True)
        t0 = time.time()
        rc = subprocess.call(["/usr/bin/python3", os.path.join(ROOT, "tools", "run_scenario.py"), scen,
                              "--out", out_dir, "--law", law, "--rate-factor", str(opts.rate_factor),
                              "--breadcrumb-rate", str(hz)] + (["--leader-position", opts.leader_position] if opts.leader_position else []))
        metrics_file = os.path.join(out_dir, "metrics.json")
        if rc != 0 or not os.path.exists(metrics_file):
            print("[compare] %s / %s failed (exit %d)" % (name, law, rc), file=sys.stderr)
            rows.append({"scenario": name, "law": law, "crumb_hz": hz})
            continue
        with open(metrics_file) as f:
            followers = json.load(f)["followers"]
        trace = trace_metrics.load(os.path.join(out_dir, "trace.csv"))
        for m in (followers if opts.convoy else followers[:1]):
            m.update({"scenario": name, "law": law, "crumb_hz": hz, "wall_s": round(time.time() - t0, 1)})
            mx, rms = trace_metrics.moving_desired_error(trace, m["name"])
            m.update({"max_moving_error_m": mx, "rms_moving_error_m": rms,
                      "min_gap_error_m": trace_metrics.min_gap_error(trace, m["name"]),
                      "omega_ripple_radps": trace_metrics.omega_ripple(trace, m["name"])})
            rows.append(m)
    keys = ["scenario", "law", "crumb_hz", "name"] + [c[0] for c in columns]
    with open(os.path.join(opts.out, "compare.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow(r)
    many = len(rates) > 1
    who = "follower | " if opts.convoy else ""
    table = ["| scenario | law | " + who + ("crumbs/s | " if many else "") + " | ".join(c[1] for c in columns) + " |",
             "|---|---|" + ("---|" if who else "") + ("---|" if many else "") + "---|" * len(columns)]
    for r in rows:
        table.append("| %s | `%s` | " % (r["scenario"], r["law"]) + ("%s | " % r.get("name", "?") if who else "")
                     + ("%g | " % r["crumb_hz"] if many else "")
                     + " | ".join(fmt(r.get(k), s) for k, _, s in columns) + " |")
    text = "\n".join(table) + "\n"
    with open(os.path.join(opts.out, "compare.md"), "w") as f:
        f.write(text)
    print(text)
    if len(rates) > 1 and not opts.no_docs:
        for scen in scenarios:
            name = os.path.splitext(os.path.basename(scen))[0]
            for law in laws:
                plot_gap([("%g crumbs/s" % hz, run_dir(opts.out, name, law, hz, opts.leader_position))
                          for hz in rates],
                    os.path.join(ROOT, "docs", "images", "%s_%s_crumb_rates.png" % (opts.table, name)))
    if not opts.no_docs:
        command = "./convoy bench %s" % opts.bench_name
        stamp = "Measured by `%s` (lock-step, rate factor %s%s), %s.\n\n" % (
            command, opts.rate_factor,
            ", leader_position %s" % opts.leader_position if opts.leader_position else "", time.strftime("%Y-%m-%d"))
        print("[compare] table written to %s" % write_generated(opts.table, stamp + text, command))
    return 0 if all("max_desired_error_m" in r for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
