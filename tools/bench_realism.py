#!/usr/bin/python3
"""bench_realism.py [--seeds N] [--first-seed S] [--jobs J] [--out DIR] [--scenarios A.yaml,B.yaml]

`./convoy bench realism` (docs/sensing.md): the closed loop with the clean camera and with the
thesis_hardware camera side by side (issue 12). Every scenario (default: the Ch. 6 scenarios
fixed_target, circle_2p75, circle_fast, circle_fast_stop, the corner and the convoy of three) is copied
twice into DIR with its top-level `realism:` set to clean and to thesis_hardware, and the copies run
over N seeds through tools/sweep.py (lock-step, so every run is the same on any machine). Prints per
scenario, follower and metric the median / worst over the seeds for each camera, then the issue's goals
under thesis_hardware (worst seed). Every run's values: DIR/sweep_runs.csv. Exit 1 when a run failed.
"""
import argparse
import csv
import math
import os
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
PROFILES = ["clean", "thesis_hardware"]
SCENARIOS = ["fixed_target.yaml", "circle_2p75.yaml", "circle_fast.yaml", "circle_fast_stop.yaml",
             "corner_obstacle.yaml", "convoy_3.yaml"]
# metric -> (label, unit scale, which way is worse: +1 the largest, -1 the smallest); sweep.py's names
METRICS = [
    ("max_moving_error_m", "max err, leader moving [cm]", 100.0, +1),
    ("rms_moving_error_m", "RMS err, leader moving [cm]", 100.0, +1),
    ("max_desired_error_m", "max desired err [cm]", 100.0, +1),
    ("max_path_deviation_m", "max path dev [cm]", 100.0, +1),
    ("min_clearance_m", "min clearance [cm]", 100.0, -1),
    ("collisions", "collisions", 1.0, +1),
    ("vehicle_collisions", "vehicle contacts", 1.0, +1),
    ("identity_swaps", "identity swaps", 1.0, +1),
    ("target_lost_s", "target lost [s]", 1.0, +1),
    ("breadcrumbs_accepted", "crumbs accepted", 1.0, -1),
]
# the goals under thesis_hardware: (scenario, metric, limit, text); the worst seed must be below
GOALS = [
    ("circle_2p75", "max_moving_error_m", 0.02, "circle at 5 cm/s: max error while the leader moves < 2 cm (thesis 4 cm)"),
    ("circle_fast", "max_moving_error_m", 0.05, "fast circle: max error while the leader moves < 5 cm"),
    ("corner_obstacle", "collisions", 0.5, "corner: 0 collisions"),
]


def with_realism(src, profile, dst):
    """A copy of scenario src whose top-level realism key is profile (any realism line of src replaced)."""
    with open(src) as f:
        lines = [l for l in f.read().splitlines() if not l.startswith("realism:")]
    lines.append("realism: %s   # bench_realism.py" % profile)
    with open(dst, "w") as f:
        f.write("\n".join(lines) + "\n")


def num(s):
    try:
        v = float(s)
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=3, help="seeds per scenario and camera (default 3)")
    ap.add_argument("--first-seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=1, help="runs at a time (default 1: the machine is shared)")
    ap.add_argument("--out", default=os.path.join(ROOT, ".runs", "realism"))
    ap.add_argument("--scenarios", default=",".join(SCENARIOS), help="comma-separated files of scenarios/")
    a = ap.parse_args(argv)
    if a.seeds < 1 or a.jobs < 1:
        sys.exit("bench realism: --seeds and --jobs must be >= 1")
    out = os.path.abspath(a.out)
    os.makedirs(out, exist_ok=True)
    names, copies = [], []
    for s in [x for x in a.scenarios.split(",") if x]:
        src = s if os.path.isabs(s) else os.path.join(ROOT, "scenarios", s)
        if not os.path.isfile(src):
            sys.exit("bench realism: %s: no such file" % src)
        name = os.path.splitext(os.path.basename(src))[0]
        names.append(name)
        for p in PROFILES:
            dst = os.path.join(out, "%s__%s.yaml" % (name, p))
            with_realism(src, p, dst)
            copies.append(dst)
    cmd = ["/usr/bin/python3", os.path.join(HERE, "sweep.py")] + copies + [
        "--seeds", str(a.seeds), "--first-seed", str(a.first_seed), "--jobs", str(a.jobs), "--out", out]
    print("[realism] " + " ".join(cmd), flush=True)
    rc = subprocess.call(cmd)

    # (scenario, profile, follower, metric) -> [values over the seeds]
    vals = {}
    with open(os.path.join(out, "sweep_runs.csv")) as f:
        for row in csv.DictReader(f):
            name, profile = os.path.splitext(row["scenario"])[0].rsplit("__", 1)
            for m, _, _, _ in METRICS:
                v = num(row.get(m))
                if v is not None:
                    vals.setdefault((name, profile, row["follower"], m), []).append(v)

    def cell(key, scale, worse):
        xs = vals.get(key)
        if not xs:
            return "-"
        w = max(xs) if worse > 0 else min(xs)
        fmt = "%.2f" if scale != 1.0 or any(x != int(x) for x in xs) else "%d"
        return (fmt + " / " + fmt) % (statistics.median(xs) * scale, w * scale)

    print("\nclosed loop, clean vs thesis_hardware camera (docs/sensing.md): seeds %d..%d, median / worst over the seeds"
          % (a.first_seed, a.first_seed + a.seeds - 1))
    print("| scenario | follower | metric | clean | thesis_hardware |")
    print("|---|---|---|---|---|")
    for name in names:
        followers = sorted({k[2] for k in vals if k[0] == name})
        for fo in followers:
            for m, label, scale, worse in METRICS:
                c = [cell((name, p, fo, m), scale, worse) for p in PROFILES]
                if any(x != "-" for x in c):
                    print("| %s | %s | %s | %s | %s |" % (name, fo, label, c[0], c[1]))
    print("\ngoals under thesis_hardware (worst seed):")
    for name, m, limit, text in GOALS:
        if name not in names:
            continue
        xs = vals.get((name, "thesis_hardware", "follower0", m))
        if not xs:
            print("  %-72s no runs" % text)
            continue
        print("  %-72s %-6s (worst %.4g)" % (text, "met" if max(xs) < limit else "MISSED", max(xs)))
    for name in names:
        for fo in sorted({k[2] for k in vals if k[0] == name}):
            c = vals.get((name, "clean", fo, "target_lost_s"), [])
            t = vals.get((name, "thesis_hardware", fo, "target_lost_s"), [])
            if c and t:
                more = max(t) - max(c)
                print("  %-72s %-6s (worst %.2f s, clean %.2f s)" % (
                    "%s %s: no target loss beyond the clean camera's" % (name, fo), "met" if more <= 0.5 else "MISSED",
                    max(t), max(c)))
    return 1 if rc != 0 else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
