#!/usr/bin/env python3
"""gap_error_windows.py TRACE.csv [--window S]: where a convoy's gap error comes from, window by window.

For each window of sim time, every follower's integral of gap_error^2 (m^2 s, the square of the L2
norm's share from that window; trace rows at their own spacing), with the leader's heading and mean
speed, so a gap-error ratio above 1 can be placed: the start, a corner, a stop (docs/spacing.md).
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import trace_metrics  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("trace")
    ap.add_argument("--window", type=float, default=10.0, help="window length, s of sim time")
    opts = ap.parse_args()
    rows = trace_metrics.load(opts.trace)
    names = sorted({k[:-len("_gap_error")] for k in rows[0] if k.endswith("_gap_error")})
    t = [trace_metrics.num(r, "t") for r in rows]
    print("| window [s] | leader heading [rad] | leader mean speed [m/s] | " +
          " | ".join("%s gap err^2 [m^2 s]" % n for n in names) + " |")
    print("|---|---|---|" + "---|" * len(names))
    w0 = 0.0
    while w0 <= t[-1]:
        idx = [i for i in range(1, len(rows)) if w0 <= t[i] < w0 + opts.window]
        if idx:
            sums = []
            for n in names:
                s = 0.0
                for i in idx:
                    g = trace_metrics.num(rows[i], n + "_gap_error")
                    if math.isfinite(g):
                        s += g * g * (t[i] - t[i - 1])
                sums.append(s)
            yaw = [trace_metrics.num(rows[i], "leader_yaw") for i in idx]
            v = [trace_metrics.num(rows[i], "leader_v") for i in idx]
            print("| %g-%g | %.2f..%.2f | %.2f | %s |" % (w0, w0 + opts.window, yaw[0], yaw[-1], sum(v) / len(v),
                                                       " | ".join("%.4f" % s for s in sums)))
        w0 += opts.window
    return 0


if __name__ == "__main__":
    sys.exit(main())
