#!/usr/bin/env python3
"""bench_stops.py [--out DIR] [--mode convoy|lone] [--no-docs]: `./convoy bench stops` (issue 16).

Runs the three stop scenarios (a stop while catching up, a stop from 0.5 m/s, a dead stop) in the
lock-step simulation and judges each stop from its trace: the follower's state when the leader starts
to brake (gap error, both speeds), the closest approach (most negative gap error after it), the
braking-physics limit of that state (tools/braking_limit.py: both deceleration limits and the loop
latency) and their ratio (goal <= 2), when the follower reacts (its command 1 cm/s below the
onset's, s after the onset; trace rows at the recorder's rate), and whether the follower reversed (commanded or true speed
below -1 mm/s). --mode convoy (default): reverse off and the braking governor on, as every follower of
a convoy runs; lone: the thesis's lone follower (reverse allowed, no governor).
Writes DIR/stops_MODE.md; in convoy mode also the table to docs/generated/stops.md (docs/spacing.md
links to it).
"""
import argparse
import datetime
import json
import math
import os
import subprocess
import sys

import yaml  # Debian's python3-yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import braking_limit  # noqa: E402
import trace_metrics  # noqa: E402
from docs_table import write_generated  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENARIOS = ["stop_catch_up.yaml", "stop_from_0p5.yaml", "stop_dead.yaml"]
REVERSE_MPS = -1e-3      # a speed below this is reversing
REACTION_MPS = 0.01      # the follower has reacted once its command is this far below its value at the onset
FRAME_RATE_DEFAULT = 30.0


def read_yaml(path):
    with open(path) as f:
        return yaml.safe_load(f) or {}


def limits(scenario):
    """(follower decel, leader decel, latency) from the configs the run uses, m/s^2, m/s^2, s."""
    control = read_yaml(os.path.join(ROOT, "convoy_control", "config", "default.yaml"))
    base = read_yaml(os.path.join(ROOT, "src", "convoy_sim", "config", "base_follower.yaml"))
    world = read_yaml(os.path.join(ROOT, "src", "convoy_sim", "config", "world.yaml"))
    a_f = min(v for v in (control.get("max_accel_mps2"), base.get("max_accel_mps2")) if v)
    b_l = float((scenario.get("leader") or {}).get("accel") or world["leader_accel_mps2"])
    # a frame taken at t is answered by a command at the wheels pipeline_latency_s later, and the
    # braking can start anywhere within a frame: latency + one frame
    rate = float((scenario.get("camera") or {}).get("rate_hz", FRAME_RATE_DEFAULT))
    latency = float(scenario.get("pipeline_latency_s", 0.07)) + 1.0 / rate
    return float(a_f), b_l, latency


def judge(rows, name, a_f, b_l, latency):
    t = [trace_metrics.num(r, "t") for r in rows]
    vl = [trace_metrics.num(r, "leader_v") for r in rows]
    v_max = max(v for v in vl if math.isfinite(v))
    # braking onset: the last row at cruise speed before the leader's final stop
    onset = max(i for i, v in enumerate(vl) if math.isfinite(v) and v >= v_max - 0.005)
    gap = [trace_metrics.num(r, name + "_gap_error") for r in rows]
    vf = [trace_metrics.num(r, name + "_odom_v") for r in rows]
    cmd = [trace_metrics.num(r, name + "_cmd_v") for r in rows]
    after = [g for g in gap[onset:] if math.isfinite(g)]
    closest = min(after)
    limit = braking_limit.closest_approach(gap[onset], max(0.0, vf[onset]), vl[onset], a_f, b_l, latency)
    min_cmd = min(c for c in cmd if math.isfinite(c))
    # reaction: the first row after the onset whose command is REACTION_MPS below the onset's
    react = next((t[i] - t[onset] for i in range(onset, len(rows))
                  if math.isfinite(cmd[i]) and cmd[i] < cmd[onset] - REACTION_MPS), float("nan"))
    min_v = min(v for v in vf if math.isfinite(v))
    return {"onset_s": t[onset], "gap_error0_m": gap[onset], "v_follower_mps": vf[onset], "v_leader_mps": vl[onset],
            "closest_m": closest, "limit_m": limit, "ratio": closest / limit if limit < 0.0 else None,
            "final_gap_error_m": after[-1], "reaction_s": react, "min_cmd_v_mps": min_cmd, "min_v_mps": min_v,
            "reversed": min_cmd < REVERSE_MPS or min_v < REVERSE_MPS}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=os.path.join(ROOT, ".runs", "stops"))
    ap.add_argument("--mode", choices=["convoy", "lone"], default="convoy")
    ap.add_argument("--scenarios", default=",".join(SCENARIOS))
    ap.add_argument("--brake-for-leader", default="off,on",
                    help="comma-separated: the planner's brake_for_leader off (the cap alone) and / or on")
    ap.add_argument("--no-docs", action="store_true",
                    help="do not write docs/generated/stops.md (--mode lone never does: no page shows its table)")
    opts = ap.parse_args()
    results = []
    for sc, brake in [(sc, b) for sc in opts.scenarios.split(",") for b in opts.brake_for_leader.split(",")]:
        path = os.path.join(ROOT, "scenarios", sc)
        out = os.path.join(opts.out, opts.mode, os.path.splitext(sc)[0] + ("_brake" if brake == "on" else ""))
        cmd = ["/usr/bin/python3", os.path.join(ROOT, "tools", "run_scenario.py"), path, "--out", out, "--no-plot",
               "--brake-for-leader", brake]
        if opts.mode == "convoy":
            cmd += ["--reverse", "off", "--governor", "on"]
        print("[stops] " + " ".join(cmd), flush=True)
        if subprocess.call(cmd) != 0:
            sys.exit("bench_stops: %s failed (see %s)" % (sc, out))
        scenario = read_yaml(path)
        a_f, b_l, latency = limits(scenario)
        name = scenario["followers"][0].get("name", "follower0")
        r = judge(trace_metrics.load(os.path.join(out, "trace.csv")), name, a_f, b_l, latency)
        r.update({"scenario": os.path.splitext(sc)[0], "brake": brake, "a_f": a_f, "b_l": b_l, "latency_s": latency})
        results.append(r)
        print(json.dumps(r), flush=True)

    def cm(v):
        return "%.1f" % (100.0 * v)
    lines = ["Measured by `./convoy bench stops` (mode %s: %s), %s." % (
                 opts.mode, "reverse off, governor on" if opts.mode == "convoy" else "reverse on, no governor",
                 datetime.date.today().isoformat()), "",
             "| scenario | brake_for_leader | at braking: gap err [cm], follower / leader [m/s] | decel follower / leader [m/s^2], latency [s] "
             "| follower reacts [s] | closest approach [cm] | braking-physics limit [cm] | ratio (goal <= 2) "
             "| final gap err [cm] | min cmd_v / min speed [m/s] | reversed |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in results:
        lines.append("| %s | %s | %s, %.2f / %.2f | %.2f / %s, %.3f | %.2f | %s | %s | %s | %s | %.3f / %.3f | %s |" % (
            r["scenario"], r["brake"], cm(r["gap_error0_m"]), r["v_follower_mps"], r["v_leader_mps"], r["a_f"],
            "%.2f" % r["b_l"], r["latency_s"], r["reaction_s"], cm(r["closest_m"]), cm(r["limit_m"]),
            "%.2f" % r["ratio"] if r["ratio"] is not None else "—", cm(r["final_gap_error_m"]),
            r["min_cmd_v_mps"], r["min_v_mps"], "yes" if r["reversed"] else "no"))
    table = "\n".join(lines) + "\n"
    os.makedirs(opts.out, exist_ok=True)
    with open(os.path.join(opts.out, "stops_%s.md" % opts.mode), "w") as f:
        f.write(table)
    print(table)
    if not opts.no_docs and opts.mode == "convoy":
        print("[stops] table written to %s" % write_generated("stops", table, "./convoy bench stops"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
