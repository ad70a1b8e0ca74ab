#!/usr/bin/env python3
"""bench_tracking_accuracy.py: `./convoy bench tracking-accuracy`.

Runs convoy_eval's tracking_eval accuracy on rendered sequences with ground truth (moving,
rotating, yawing plate over distractors with noise; plate at 1.0 m; yaw 0-80-0; hue-only under a
brightness ramp; 30 % occlusion; leaving and re-entering the image) and writes
docs/generated/tracking_accuracy.csv. Exit status 1 when a metric misses its goal.
"""
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BUILD = os.environ.get("CONVOY_BUILD_DIR", os.path.join(ROOT, ".build"))
EXE = os.path.join(BUILD, "devel", "lib", "convoy_eval", "tracking_eval")
CSV = os.path.join(ROOT, "docs", "generated", "tracking_accuracy.csv")

if __name__ == "__main__":
    if not os.access(EXE, os.X_OK):
        sys.exit("bench_tracking_accuracy: %s was not built (needs convoy_sim in the build)" % EXE)
    os.makedirs(os.path.dirname(CSV), exist_ok=True)
    sys.exit(subprocess.call([EXE, "accuracy", "--out", CSV] + sys.argv[1:]))
