#!/usr/bin/env python3
"""bench_spacing.py [--headways 0,2] [--scenarios a.yaml,b.yaml] [--out DIR] [--no-docs]:
`./convoy bench spacing` (issue 16).

The five-vehicle convoys (stop-and-go, corner) under constant spacing (h = 0) and time headway h
(the planner's spacing, docs/spacing.md), every follower: gap error L2 and peak and their ratios to
the vehicle ahead's (string stability: goal <= 1; the gap error of a time-headway follower is
measured against its own policy, follow distance + h * its true speed), the closest body-to-body gap,
contacts, identity swaps and the most negative speed commanded (reverse). Lock-step: the same numbers
on every run. Writes DIR/spacing.md and the table to docs/generated/convoy_spacing.md (docs/spacing.md
links to it).
"""
import argparse
import datetime
import json
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import trace_metrics  # noqa: E402
from docs_table import write_generated  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def fmt(v, scale=1.0, digits=2):
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "—"
    return "%.*f" % (digits, v * scale)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--headways", default="0,2", help="comma-separated time headways, s (0: constant distance)")
    ap.add_argument("--scenarios", default="convoy_5_stop_go.yaml,convoy_5.yaml")
    ap.add_argument("--out", default=os.path.join(ROOT, ".runs", "spacing"))
    ap.add_argument("--table", "--markers", dest="table", default="convoy_spacing",
                    help="write the table to docs/generated/TABLE.md (--markers: the old name)")
    ap.add_argument("--no-docs", action="store_true", help="do not write docs/generated/TABLE.md")
    opts = ap.parse_args()
    command = "./convoy bench spacing" + ("" if opts.headways == "0,2" else " --headways " + opts.headways)
    lines = ["Measured by `%s` (lock-step), %s." % (command, datetime.date.today().isoformat()),
             "",
             "| scenario | spacing | follower | gap err L2 [m s^0.5] | gap err peak [cm] | L2 / vehicle ahead's "
             "| peak / vehicle ahead's | min vehicle gap [cm] | contacts | identity swaps | min cmd_v [m/s] |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for sc in opts.scenarios.split(","):
        name = os.path.splitext(sc)[0]
        for h in [float(x) for x in opts.headways.split(",")]:
            out = os.path.join(opts.out, "%s_h%g" % (name, h))
            cmd = ["/usr/bin/python3", os.path.join(ROOT, "tools", "run_scenario.py"), os.path.join(ROOT, "scenarios", sc),
                   "--out", out, "--time-headway", str(h)]
            print("[spacing] " + " ".join(cmd), flush=True)
            if subprocess.call(cmd) != 0:
                sys.exit("bench_spacing: %s with h %g failed (see %s)" % (name, h, out))
            with open(os.path.join(out, "metrics.json")) as f:
                followers = json.load(f)["followers"]
            trace = trace_metrics.load(os.path.join(out, "trace.csv"))
            for m in followers:
                cmds = [trace_metrics.num(r, m["name"] + "_cmd_v") for r in trace]
                min_cmd = min(c for c in cmds if math.isfinite(c))
                lines.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %.3f |" % (
                    name, "constant" if h == 0.0 else "headway %g s" % h, m["name"], fmt(m.get("gap_error_l2"), 1.0, 3),
                    fmt(m.get("gap_error_peak_m"), 100.0, 1), fmt(m.get("gap_error_ratio_l2")),
                    fmt(m.get("gap_error_ratio_peak")), fmt(m.get("min_vehicle_gap_m"), 100.0, 1),
                    m.get("vehicle_collisions"), m.get("identity_swaps"), min_cmd))
            print("\n".join(lines[-len(followers):]), flush=True)
    table = "\n".join(lines) + "\n"
    os.makedirs(opts.out, exist_ok=True)
    with open(os.path.join(opts.out, "spacing.md"), "w") as f:
        f.write(table)
    print(table)
    if not opts.no_docs:
        print("[spacing] table written to %s" % write_generated(opts.table, table, command))
    return 0


if __name__ == "__main__":
    sys.exit(main())
