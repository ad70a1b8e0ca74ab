#!/usr/bin/env python3
"""bench_tracking.py [--frames N]: `./convoy bench tracking`.

Runs convoy_tracking's tracking_eval bench (the snake, OpenCV inRange + findContours + moments, and a
hue mask + vpDot2, on the same rendered frames at 320x240, 640x480, 1280x960, 1920x1080) and writes
docs/tracking_bench.csv and the plot docs/images/tracking_bench.png (and the contour snapshot
docs/images/tracking_overlay.png). Timings are this machine's, now.
"""
import csv
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BUILD = os.environ.get("CONVOY_BUILD_DIR", os.path.join(ROOT, ".build"))
EXE = os.path.join(BUILD, "devel", "lib", "convoy_tracking", "tracking_eval")
CSV = os.path.join(ROOT, "docs", "tracking_bench.csv")
PNG = os.path.join(ROOT, "docs", "images", "tracking_bench.png")


def main(argv):
    if not os.access(EXE, os.X_OK):
        sys.exit("bench_tracking: %s was not built (needs convoy_sim in the build)" % EXE)
    os.makedirs(os.path.dirname(PNG), exist_ok=True)
    rc = subprocess.call([EXE, "bench", "--out", CSV] + argv)
    if rc != 0:
        return rc
    overlay = os.path.join(ROOT, "docs", "images", "tracking_overlay.png")
    subprocess.call([EXE, "snapshot", "--out", overlay])
    rows = list(csv.DictReader(open(CSV)))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.5))
    labels = {"snake": "statistical pressure snake (this package)",
              "opencv_inrange": "OpenCV cvtColor HSV + inRange + findContours + moments",
              "huemask_vpdot2": "ViSP RGBa->HSV hue mask + vpDot2"}
    for method, label in labels.items():
        r = [x for x in rows if x["method"] == method]
        px = [int(x["width"]) * int(x["height"]) / 1e6 for x in r]
        ax.plot(px, [float(x["median_ms"]) for x in r], "o-", label=label)
        for x, p in zip(r, px):
            ax.annotate("%sx%s" % (x["width"], x["height"]), (p, float(x["median_ms"])), fontsize=7,
                        textcoords="offset points", xytext=(3, 3))
    ax.axhline(0.3, color="grey", ls="--", lw=0.8, label="goal 0.3 ms at 640x480")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("image size, megapixels")
    ax.set_ylabel("median time per frame, ms")
    ax.set_title("Target tracking time per frame (same rendered frames, f = 835 px)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(PNG, dpi=110)
    print("wrote %s" % PNG)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
