#!/usr/bin/env python3
"""bench_tracking.py [--frames N] [--nodelet-frames N] [--no-nodelet]: `./convoy bench tracking`.

1. convoy_eval's tracking_eval bench: the snake, OpenCV inRange + findContours + moments, and a hue
   mask + vpDot2 on the same rendered frames at 320x240 ... 1920x1080; the snake at 640x480 in every
   encoding it reads (rgba8, bgra8, rgb8, bgr8, mono8, yuv422, yuv422_yuy2, bgr8 with padded rows).
2. Through the nodelet (tools/bench_tracking_nodelet.py): a manager with an image source and the
   SnakeTrackerNodelet, 640x480 at 30 Hz, per encoding and with Debian's image_publisher playing an MJPG
   video as bgr8: the thread CPU time of the image callback per frame, and the manager's CPU per frame
   -> docs/generated/tracking_bench_nodelet.csv; its callback rows are appended to
   docs/generated/tracking_bench.csv as method "nodelet_callback_cpu".
Writes docs/generated/tracking_bench.csv, docs/images/tracking_bench.png (and the contour snapshot
docs/images/tracking_overlay.png). Timings are this machine's, now.
"""
import argparse
import csv
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BUILD = os.environ.get("CONVOY_BUILD_DIR", os.path.join(ROOT, ".build"))
EXE = os.path.join(BUILD, "devel", "lib", "convoy_eval", "tracking_eval")
CSV = os.path.join(ROOT, "docs", "generated", "tracking_bench.csv")
NODELET_CSV = os.path.join(ROOT, "docs", "generated", "tracking_bench_nodelet.csv")
PNG = os.path.join(ROOT, "docs", "images", "tracking_bench.png")


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--frames", default="60", help="frames per size / encoding for the core bench")
    ap.add_argument("--nodelet-frames", default="300", help="frames per case through the nodelet")
    ap.add_argument("--no-nodelet", action="store_true", help="only the core bench")
    ap.add_argument("--plot-only", action="store_true",
                    help="only redraw the plot from docs/generated/tracking_bench.csv")
    a = ap.parse_args(argv)
    if a.plot_only:
        return plot()
    if not os.access(EXE, os.X_OK):
        sys.exit("bench_tracking: %s was not built (needs convoy_sim in the build)" % EXE)
    os.makedirs(os.path.dirname(PNG), exist_ok=True)
    os.makedirs(os.path.dirname(CSV), exist_ok=True)
    rc = subprocess.call([EXE, "bench", "--out", CSV, "--frames", a.frames])
    if rc != 0:
        return rc
    if not a.no_nodelet:
        rc = subprocess.call(["/usr/bin/python3", os.path.join(ROOT, "tools", "bench_tracking_nodelet.py"),
                              "--frames", a.nodelet_frames, "--out", NODELET_CSV])
        if rc != 0:
            return rc
        with open(CSV, "a") as out:
            for r in csv.DictReader(open(NODELET_CSV)):
                out.write("nodelet_callback_cpu,%s (%s),%s,%s,%s,%s,%s,%s,%s,\n" % (
                    r["encoding"], r["case"], r["width"], r["height"], r["frames"], r["callback_cpu_median_ms"],
                    r["callback_cpu_mean_ms"], r["callback_cpu_p95_ms"], r["tracked_frames"]))
    overlay = os.path.join(ROOT, "docs", "images", "tracking_overlay.png")
    subprocess.call([EXE, "snapshot", "--out", overlay])
    return plot()


def plot():
    rows = list(csv.DictReader(open(CSV)))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(13, 4.8), gridspec_kw={"width_ratios": [1.1, 1]})
    labels = {"snake": "statistical pressure snake (this package)",
              "opencv_inrange": "OpenCV cvtColor HSV + inRange + findContours + moments",
              "huemask_vpdot2": "ViSP RGBa->HSV hue mask + vpDot2"}
    for method, label in labels.items():
        r = [x for x in rows if x["method"] == method and x["encoding"].startswith("rgba8")]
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
    # per encoding at 640x480: the core, and the whole image callback through the nodelet
    core = {}
    for x in rows:
        if x["method"] == "snake_encoding":
            core[x["encoding"].split(" ")[0]] = float(x["median_ms"])
    node = {}
    for x in rows:
        if x["method"] == "nodelet_callback_cpu" and x["median_ms"]:
            node[x["encoding"].split(" (")[1].rstrip(")")] = float(x["median_ms"])

    def core_of(case):  # the core row of the same encoding (image_publisher sends bgr8)
        return core.get("bgr8" if case.startswith("image_publisher") else case[len("pub_"):], float("nan"))
    cases = [c for c in node]
    labels_b = [c.replace("pub_", "").replace("image_publisher_", "image_publisher ") for c in cases]
    import numpy as np
    xs = np.arange(len(cases))
    bx.bar(xs - 0.2, [core_of(c) for c in cases], 0.4, label="snake core alone (tracking_eval frames, wall time)")
    bx.bar(xs + 0.2, [node[c] for c in cases], 0.4, label="image callback through the nodelet (thread CPU)")
    bx.axhline(0.5, color="grey", ls="--", lw=0.8, label="goal 0.5 ms CPU per frame")
    bx.set_xticks(xs)
    bx.set_xticklabels(labels_b, rotation=35, ha="right", fontsize=8)
    bx.set_ylabel("median ms per 640x480 frame")
    bx.set_title("Every encoding read in place (30 Hz, ~100 px plate)")
    bx.grid(True, axis="y", alpha=0.3)
    bx.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(PNG, dpi=110)
    print("wrote %s" % PNG)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
