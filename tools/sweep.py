#!/usr/bin/python3
"""Run scenarios over many seeds and tabulate every metric (./convoy sweep, docs/scenarios.md).

    ./convoy sweep SCENARIO.yaml... --seeds N [--jobs J] [--out DIR] [--first-seed S] [--repeat R]
                   [-- RUNNER OPTIONS...]

Each scenario runs once per seed S, S+1, ... S+N-1 (tools/run_scenario.py --seed, lock-step as the
scenario says, each run on its own master and port), J runs at a time. Then, per scenario and
follower, every metric of metrics.json plus the trace's max/RMS error while the leader moves and the
closest approach: its median and its worst value over the seeds (worst = the largest error, the
smallest clearance, the most target loss...), printed as a table and written to
DIR/sweep_summary.csv; every run's values are in DIR/sweep_runs.csv. --repeat R runs each seed R
times and checks that the R runs gave the same metrics (tools/same_metrics.py). Exit 1 when a run
failed or repeats differed.

How the project shows a "never" claim (no swap, no contact, no loss): the worst over many seeds.
"""
import argparse
import csv
import json
import math
import os
import socket
import statistics
import subprocess
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
# default output: the repository's .runs/ (source tree), else ./convoy-runs (an install's share is read-only)
# the source tree (./convoy is a file there; in an install lib/convoy is a directory): .runs/ in it;
# an install: ./convoy-runs/ where the user is, never into the install
RUNS = os.path.join(ROOT, ".runs") if os.path.isfile(os.path.join(ROOT, "convoy")) else os.path.abspath("convoy-runs")
sys.path.insert(0, HERE)
sys.dont_write_bytecode = True  # an install's lib/convoy_tools stays as installed
import same_metrics  # noqa: E402
import trace_metrics  # noqa: E402

RUNNER = os.path.join(HERE, "run_scenario.py")

# metric -> which way is worse: +1 the largest, -1 the smallest; absent: not tabulated
WORSE = {
    "rms_desired_error_m": +1, "max_desired_error_m": +1, "max_moving_error_m": +1, "rms_moving_error_m": +1,
    "rms_path_deviation_m": +1, "max_path_deviation_m": +1, "rms_gap_error_m": +1, "min_gap_error_m": -1,
    "final_gap_error_m": +1, "min_clearance_m": -1, "collisions": +1, "target_lost_s": +1,
    "breadcrumbs_accepted": -1, "settle_time_s": +1,
    # convoys (docs/metrics.md)
    "vehicle_collisions": +1, "min_vehicle_gap_m": -1, "identity_swaps": +1, "other_plate_in_view_s": -1,
    "max_leader_path_deviation_m": +1, "gap_error_ratio_l2": +1, "gap_error_ratio_peak": +1,
    "breadcrumbs_rejected": +1,
}
LOG_LOCK = threading.Lock()


def log(msg):
    with LOG_LOCK:
        print("[sweep] " + msg, flush=True)


def free_ports(n):
    """n distinct free ports (held open until all are chosen, so two jobs never get the same one)."""
    socks, ports = [], []
    for _ in range(n):
        s = socket.socket()
        s.bind(("127.0.0.1", 0))
        socks.append(s)
        ports.append(s.getsockname()[1])
    for s in socks:
        s.close()
    return ports


def values_of(out_dir):
    """{follower: {metric: value}} of one run, with the trace's metrics; None if the run wrote none."""
    path = os.path.join(out_dir, "metrics.json")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        metrics = json.load(f)
    rows = trace_metrics.load(os.path.join(out_dir, "trace.csv"))
    out = {}
    for f in metrics["followers"]:
        v = {k: f.get(k) for k in WORSE if k in f}
        v["max_moving_error_m"], v["rms_moving_error_m"] = trace_metrics.moving_desired_error(rows, f["name"])
        v["min_gap_error_m"] = trace_metrics.min_gap_error(rows, f["name"])
        if isinstance(f.get("final_gap_error_m"), (int, float)):
            v["final_gap_error_m"] = abs(f["final_gap_error_m"])
        out[f["name"]] = v
    out["_real_time_factor"] = metrics.get("real_time_factor")
    return out


def run_one(job):
    scenario, seed, rep, out, port, extra = job
    start = time.monotonic()
    cmd = ["/usr/bin/python3", RUNNER, scenario, "--out", out, "--seed", str(seed), "--no-plot", "--port", str(port)]
    proc = subprocess.run(cmd + extra, capture_output=True, text=True)
    wall = time.monotonic() - start
    vals = values_of(out) if proc.returncode == 0 else None
    if vals is None:
        tail = (proc.stdout + proc.stderr).strip().splitlines()[-3:]
        log("FAILED %s seed %d%s (%.0f s): %s" % (os.path.basename(scenario), seed,
                                                  " repeat %d" % rep if rep else "", wall, " | ".join(tail)))
    return job, vals, wall


def fmt(v):
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "-"
    if isinstance(v, float):
        return "%.4g" % v
    return str(v)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenarios", nargs="+", help="scenario YAML files")
    ap.add_argument("--seeds", type=int, required=True, help="seeds per scenario")
    ap.add_argument("--first-seed", type=int, default=1, help="the first seed (default 1)")
    ap.add_argument("--jobs", type=int, default=max(1, (os.cpu_count() or 2) // 2),
                    help="runs at a time (default: half the CPUs; every run renders a camera per follower)")
    ap.add_argument("--repeat", type=int, default=1, help="runs of each seed, which must give the same metrics")
    ap.add_argument("--out", default=None, help="output directory (default .runs/sweep-<time>)")
    argv = sys.argv[1:]
    extra = []
    if "--" in argv:  # after --: options for every run (tools/run_scenario.py)
        extra = argv[argv.index("--") + 1:]
        argv = argv[:argv.index("--")]
    opts = ap.parse_args(argv)
    if opts.seeds < 1 or opts.jobs < 1 or opts.repeat < 1:
        sys.exit("sweep: --seeds, --jobs and --repeat must be >= 1")
    out_root = os.path.abspath(opts.out or os.path.join(RUNS, "sweep-" + time.strftime("%Y%m%d-%H%M%S")))
    os.makedirs(out_root, exist_ok=True)
    scenarios = [os.path.abspath(s) for s in opts.scenarios]
    for s in scenarios:
        if not os.path.isfile(s):
            sys.exit("sweep: %s: no such file" % s)

    jobs = []
    for sc in scenarios:
        name = os.path.splitext(os.path.basename(sc))[0]
        for seed in range(opts.first_seed, opts.first_seed + opts.seeds):
            for rep in range(opts.repeat):
                out = os.path.join(out_root, name, "seed%d" % seed + ("-r%d" % rep if opts.repeat > 1 else ""))
                jobs.append([sc, seed, rep, out, 0, extra])
    for job, port in zip(jobs, free_ports(len(jobs))):
        job[4] = port
    log("%d run(s): %d scenario(s) x %d seed(s)%s, %d at a time -> %s" % (
        len(jobs), len(scenarios), opts.seeds, " x %d repeats" % opts.repeat if opts.repeat > 1 else "", opts.jobs,
        out_root))

    results = {}
    done = 0
    start = time.monotonic()
    with ThreadPoolExecutor(max_workers=opts.jobs) as pool:
        for job, vals, wall in pool.map(run_one, [tuple(j) for j in jobs]):
            done += 1
            results[(job[0], job[1], job[2])] = (vals, job[3])
            if vals is not None:
                rtf = vals.get("_real_time_factor")
                log("%d/%d %s seed %d%s: ok in %.0f s (real-time factor %s)" % (
                    done, len(jobs), os.path.basename(job[0]), job[1], " repeat %d" % job[2] if opts.repeat > 1 else "",
                    wall, "%.1f" % rtf if rtf else "-"))
    failed = [k for k, (v, _) in results.items() if v is None]

    bad_repeats = 0
    if opts.repeat > 1:
        for sc in scenarios:
            for seed in range(opts.first_seed, opts.first_seed + opts.seeds):
                paths = [os.path.join(results[(sc, seed, r)][1], "metrics.json") for r in range(opts.repeat)
                         if results[(sc, seed, r)][0] is not None]
                if len(paths) == opts.repeat and same_metrics.main(paths) != 0:
                    bad_repeats += 1
                    log("%s seed %d: the %d runs differ" % (os.path.basename(sc), seed, opts.repeat))

    # every run's values, then median and worst per scenario, follower and metric
    runs_csv = os.path.join(out_root, "sweep_runs.csv")
    summary_csv = os.path.join(out_root, "sweep_summary.csv")
    keys = list(WORSE)
    with open(runs_csv, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["scenario", "seed", "repeat", "follower"] + keys)
        for (sc, seed, rep), (vals, _) in sorted(results.items()):
            if vals is None:
                continue
            for name, v in vals.items():
                if not name.startswith("_"):
                    w.writerow([os.path.basename(sc), seed, rep, name] + [fmt(v.get(k)) for k in keys])
    summary = []
    for sc in scenarios:
        per_follower = {}
        for (s, seed, rep), (vals, _) in results.items():
            if s != sc or vals is None or rep > 0:
                continue
            for name, v in vals.items():
                if not name.startswith("_"):
                    per_follower.setdefault(name, []).append(v)
        for name, runs in sorted(per_follower.items()):
            for k in keys:
                xs = [r.get(k) for r in runs if isinstance(r.get(k), (int, float)) and math.isfinite(r.get(k))]
                if not xs:
                    continue
                worst = max(xs) if WORSE[k] > 0 else min(xs)
                summary.append((os.path.basename(sc), name, k, statistics.median(xs), worst, len(xs)))
    with open(summary_csv, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["scenario", "follower", "metric", "median", "worst", "runs"])
        for row in summary:
            w.writerow([row[0], row[1], row[2], fmt(row[3]), fmt(row[4]), row[5]])

    # the table: one block per scenario, metric rows, a median/worst column pair per follower
    for sc in scenarios:
        base = os.path.basename(sc)
        rows = [r for r in summary if r[0] == base]
        if not rows:
            continue
        names = sorted({r[1] for r in rows})
        print("\n%s: %d seed(s) from %d (median / worst)" % (base, opts.seeds, opts.first_seed))
        print("  " + "metric".ljust(22) + "".join(n.rjust(24) for n in names))
        for k in keys:
            cells = []
            for n in names:
                hit = [r for r in rows if r[1] == n and r[2] == k]
                cells.append(("%s / %s" % (fmt(hit[0][3]), fmt(hit[0][4]))) if hit else "-")
            if any(c != "-" for c in cells):
                print("  " + k.ljust(22) + "".join(c.rjust(24) for c in cells))
    log("%d run(s) in %.0f s; %d failed%s; %s, %s" % (
        len(jobs), time.monotonic() - start, len(failed),
        ", %d seed(s) whose repeats differ" % bad_repeats if opts.repeat > 1 else "", runs_csv, summary_csv))
    return 1 if failed or bad_repeats else 0


if __name__ == "__main__":
    sys.exit(main())
