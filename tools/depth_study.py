#!/usr/bin/env python3
"""depth_study.py [--step DEG]: `./convoy depth-study`, the depth-error study of thesis Fig 3.6-3.9.

Renders the 0.09 x 0.06 m plate at 1.0 m (convoy_sim_render, noise 2 grey levels), yawed 0-90 deg for
discrete roll (0-20 deg) and pitch (5-20 deg) angles, tracks every image with the real snake (acquired
from scratch by the colour search) and computes the depth error of three strategies: the major axis,
the minor axis, and the switching rule of Eq 3.17 (gamma calibrated on the upright plate, Eq 3.15).
The same errors from the analytic moments of the projected plate are in the CSV too (an_* columns).
Writes docs/generated/depth_study/depth_study.csv and fig3_6_major.png, fig3_7_minor.png,
fig3_8_switch.png, fig3_9_switch_zoom.png, then checks the thesis's statements (exit status 1 if one fails).
"""
import csv
import math
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BUILD = os.environ.get("CONVOY_BUILD_DIR", os.path.join(ROOT, ".build"))
EXE = os.path.join(BUILD, "devel", "lib", "convoy_eval", "tracking_eval")
OUT = os.path.join(ROOT, "docs", "generated", "depth_study")


def num(x):
    try:
        return float(x)
    except ValueError:
        return float("nan")


def main(argv):
    if not os.access(EXE, os.X_OK):
        sys.exit("depth_study: %s was not built (needs convoy_sim in the build)" % EXE)
    os.makedirs(OUT, exist_ok=True)
    path = os.path.join(OUT, "depth_study.csv")
    rc = subprocess.call([EXE, "depth-study", "--out", path] + argv)
    if rc != 0:
        return rc
    rows = list(csv.DictReader(open(path)))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    def series(kind, angle, col):
        """(yaw, error %) of one curve: roll sweeps have pitch 0; pitch sweeps have roll 0 (pitch 0 = roll 0)."""
        if kind == "roll" or angle == 0:
            r = [x for x in rows if x["series"] == "roll" and num(x["roll_deg"]) == (angle if kind == "roll" else 0)]
        else:
            r = [x for x in rows if x["series"] == "pitch" and num(x["pitch_deg"]) == angle]
        r.sort(key=lambda x: num(x["yaw_deg"]))
        return [num(x["yaw_deg"]) for x in r], [100 * num(x[col]) for x in r]

    figs = [("fig3_6_major.png", "err_major", "major inertia axis (Fig 3.6)", None),
            ("fig3_7_minor.png", "err_minor", "minor inertia axis (Fig 3.7)", None),
            ("fig3_8_switch.png", "err_switch", "switching rule, Eq 3.17 (Fig 3.8)", None),
            ("fig3_9_switch_zoom.png", "err_switch", "switching rule, small angles (Fig 3.9)", (-20, 20))]
    for name, col, title, ylim in figs:
        fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
        for ax, kind, angles in ((axes[0], "roll", [0, 5, 10, 15, 20]), (axes[1], "pitch", [0, 5, 10, 15, 20])):
            for a in angles:
                x, y = series(kind, a, col)
                ax.plot(x, y, "o-", ms=3, label="%s %g deg" % (kind, a))
                xa, ya = series(kind, a, "an_" + col)
                ax.plot(xa, ya, ":", lw=0.8, color=ax.lines[-1].get_color())
            ax.set_xlabel("target yaw, deg")
            ax.set_title("(%s) %s" % ("a" if kind == "roll" else "b", kind))
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7)
            ax.set_ylim(*(ylim or (-30, 150)))
        axes[0].set_ylabel("distance error, %  (solid: snake, dotted: analytic)")
        fig.suptitle("Depth error at 1.0 m using the " + title)
        fig.tight_layout()
        fig.savefig(os.path.join(OUT, name), dpi=100)
        plt.close(fig)
        print("wrote %s" % os.path.join(OUT, name))

    # the thesis's statements (Sec 3.2.2)
    def worst(pred):
        v = [abs(num(x["err_switch"])) for x in rows if pred(x)]
        return max(v) if v else float("nan"), sum(1 for x in rows if pred(x) and x["tracked"] != "1")
    checks = [
        ("switching, pure yaw 0-80 deg: |error| near 0 (< 2 %)",
         lambda x: x["series"] == "roll" and num(x["roll_deg"]) == 0 and num(x["yaw_deg"]) <= 80, 0.02),
        ("switching, pitch < 10 deg (5 deg), yaw 0-80: |error| < 10 %",
         lambda x: x["series"] == "pitch" and num(x["pitch_deg"]) < 10 and num(x["yaw_deg"]) <= 80, 0.10),
        ("switching, roll < 10 deg (0, 5 deg), yaw 0-80: |error| < 15 %",
         lambda x: x["series"] == "roll" and num(x["roll_deg"]) < 10 and num(x["yaw_deg"]) <= 80, 0.15),
    ]
    failed = 0
    for text, pred, limit in checks:
        w, untracked = worst(pred)
        ok = w < limit and untracked == 0
        failed += 0 if ok else 1
        print("%-62s worst %6.2f %%  untracked %d  %s" % (text, 100 * w, untracked, "ok" if ok else "FAILED"))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
