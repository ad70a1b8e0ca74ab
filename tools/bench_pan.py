#!/usr/bin/env python3
"""bench_pan.py [--radii 0.5,0.6,...] [--speed 0.15] [--out DIR] [--yaw-only | --closed-loop-only]

`./convoy bench pan` (docs/pan.md), the pan unit's two tables of issue 11:
1. closed loop: the half circle (scenarios/half_circle_0p8*.yaml: 1 m straight, a half circle, 1.5 m
   straight, 1 m follow distance) at --speed for every radius of --radii, with the fixed camera and with
   the pan unit (camera.pan, follower.launch pan:=sim), each run by tools/run_scenario.py (lock-step: the
   same numbers on any machine). Per run: target lost time, max path deviation, max desired error
   while the leader moves; then the smallest radius followed without loss, each camera.
2. breadcrumb accuracy, pan moving vs still: `tracking_eval sensing` (the simulated camera, the snake,
   the interface's maths) on the standing target 1.5 m ahead and the 0->80 deg yaw study, clean and
   thesis_hardware, with the camera still and panning +-10 deg (period 4 s, peak 15.7 deg/s); the rms
   error against the true position, and what a fixed-mount assumption would make of the same frames.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
sys.dont_write_bytecode = True
import trace_metrics  # noqa: E402

BUILD = os.environ.get("CONVOY_BUILD_DIR", os.path.join(ROOT, ".build"))
EVAL = os.path.join(BUILD, "devel", "lib", "convoy_eval", "tracking_eval")
TEMPLATE = os.path.join(ROOT, "scenarios", "half_circle_0p8_pan.yaml")


def scenario_text(radius, speed, pan):
    """The half-circle scenario at this radius, speed and camera (the template's other keys unchanged)."""
    with open(TEMPLATE) as f:
        s = f.read()
    s = re.sub(r"^name: .*$", "name: half_circle_r%g_%s" % (radius, "pan" if pan else "fixed"), s, flags=re.M)
    s = re.sub(r"radius: [0-9.]+, speed: [0-9.]+", "radius: %g, speed: %g" % (radius, speed), s)
    s = re.sub(r"\{straight: ([0-9.]+), speed: [0-9.]+\}", lambda m: "{straight: %s, speed: %g}" % (m.group(1), speed), s)
    s = re.sub(r"pan: \{enabled: \w+", "pan: {enabled: %s" % ("true" if pan else "false"), s)
    # long enough for the slower runs: 5 s stop + the path at this speed + 10 s
    length = 1.0 + 3.14159 * radius + 1.5
    s = re.sub(r"^duration_s: .*$", "duration_s: %d" % int(5 + length / speed + 10), s, flags=re.M)
    return s


def closed_loop(radii, speed, out):
    rows = []
    for radius in radii:
        for pan in (False, True):
            name = "r%g_%s" % (radius, "pan" if pan else "fixed")
            d = os.path.join(out, name)
            os.makedirs(d, exist_ok=True)
            yaml = os.path.join(d, "scenario.yaml")
            with open(yaml, "w") as f:
                f.write(scenario_text(radius, speed, pan))
            cmd = ["/usr/bin/python3", os.path.join(HERE, "run_scenario.py"), yaml, "--out", d, "--no-plot"]
            r = subprocess.run(cmd, capture_output=True, text=True)
            if r.returncode != 0:
                print("  %s failed: %s" % (name, (r.stderr or r.stdout).strip().splitlines()[-1:]), file=sys.stderr)
                rows.append((radius, pan, None, None, None))
                continue
            m = json.load(open(os.path.join(d, "metrics.json")))["followers"][0]
            mov, _ = trace_metrics.moving_desired_error(trace_metrics.load(os.path.join(d, "trace.csv")), "follower0")
            rows.append((radius, pan, m.get("target_lost_s"), m.get("max_path_deviation_m"), mov))
            print("  radius %.2f m %-5s lost %6.2f s  max path deviation %6.3f m  moving desired error max %s" % (
                radius, "pan" if pan else "fixed", m.get("target_lost_s") or 0.0, m.get("max_path_deviation_m") or float("nan"),
                "%.3f m" % mov if mov is not None else "-"), flush=True)
    print("\n| radius m | camera | target lost s | max path deviation cm | max desired error (moving) cm |")
    print("|---|---|---|---|---|")
    for radius, pan, lost, dev, mov in rows:
        f = lambda v, k=1.0: "failed" if v is None else "%.2f" % (k * v)
        print("| %.2f | %s | %s | %s | %s |" % (radius, "pan unit" if pan else "fixed", f(lost), f(dev, 100), f(mov, 100)))
    for pan in (False, True):
        ok = [r for r, p, lost, _, _ in rows if p == pan and lost is not None and lost == 0.0]
        print("smallest radius followed without loss at %.2f m/s, %s: %s" % (
            speed, "pan unit" if pan else "fixed camera", "%.2f m" % min(ok) if ok else "none of %s" % radii))


def accuracy():
    if not os.access(EVAL, os.X_OK):
        sys.exit("bench pan: %s was not built (run ./convoy setup)" % EVAL)
    scen = os.path.join(ROOT, "scenarios", "fixed_target.yaml")
    print("\n| study | camera | pan | crumb std cm | lost frames | rms error cm | through a fixed mount cm |")
    print("|---|---|---|---|---|---|---|")
    for realism in ("clean", "thesis_hardware"):
        for amp in (0, 10):
            cmd = [EVAL, "sensing", "--scenario", scen, "--realism", realism, "--seed", "1", "--csv",
                   "--pan-amplitude-deg", str(amp), "--pan-period-s", "4"]
            out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
            for line in out.strip().splitlines():
                f = line.split(",")
                print("| %s | %s | %s | %s | %s | %s | %s |" % (f[0], realism, "still" if amp == 0 else "+-%d deg, 4 s" % amp,
                                                               f[3], f[7], f[12], f[13]), flush=True)


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--radii", default="0.5,0.6,0.8,1.0,1.5,2.0")
    ap.add_argument("--speed", type=float, default=0.15)
    ap.add_argument("--out", default=os.path.join(ROOT, ".runs", "pan"))
    ap.add_argument("--yaw-only", action="store_true", help="only the breadcrumb-accuracy table")
    ap.add_argument("--closed-loop-only", action="store_true", help="only the half-circle table")
    a = ap.parse_args(argv)
    radii = [float(r) for r in a.radii.split(",") if r]
    if not a.yaw_only:
        closed_loop(radii, a.speed, a.out)
    if not a.closed_loop_only:
        accuracy()


if __name__ == "__main__":
    main(sys.argv[1:])
