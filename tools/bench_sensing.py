#!/usr/bin/env python3
"""bench_sensing.py [--seeds 1,2,3] [--jobs J] [--scenario FILE] [--no-cost] [--markdown]

`./convoy bench sensing` (docs/sensing.md): the breadcrumb-scatter table of issue 12.
For the clean camera, the thesis_hardware profile and each of thesis_hardware's effects switched on
alone (on the clean camera), runs `tracking_eval sensing` (the simulated camera device, the snake,
the contour rectification, the interface's maths; the stationary target 1.5 m ahead and the 0->80 deg
yaw study) over the seeds, and prints per configuration the mean over the seeds of the 1 Hz breadcrumb
std (sqrt(var x + var y)), the worst seed, the robust std (1.4826 MAD) and the lost frames; then the
thesis's numbers. Then (unless --no-cost) the render cost of each effect: render_frame's sensing bench.
"""
import argparse
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BUILD = os.environ.get("CONVOY_BUILD_DIR", os.path.join(ROOT, ".build"))
EVAL = os.path.join(BUILD, "devel", "lib", "convoy_eval", "tracking_eval")
RENDER = os.path.join(BUILD, "devel", "lib", "convoy_sim", "render_frame")
# the order of convoy_sim::sensingEffects() (scenario.h)
EFFECTS = ["motion_blur", "mount_jitter", "vibration", "latency", "distortion", "sensor_noise", "auto_exposure",
           "white_balance", "defocus", "analog_bandwidth", "jpeg", "plate_tilt", "glare"]
THESIS = {"stationary": 1.7, "yaw": 2.5}  # cm: Sec 4.2 (3 sigma = 5 cm) and Fig 3.10


def run(scenario, config, seed):
    cmd = [EVAL, "sensing", "--scenario", scenario, "--seed", str(seed), "--csv"]
    if config == "clean":
        cmd += ["--realism", "clean"]
    elif config == "thesis_hardware":
        cmd += ["--realism", "thesis_hardware"]
    else:
        cmd += ["--realism", "thesis_hardware", "--only", config]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    rows = {}
    for line in out.strip().splitlines():
        f = line.split(",")
        rows[f[0]] = {"std": float(f[3]), "lost": int(f[7]), "robust": float(f[10])}
    return config, seed, rows


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", default="1,2,3")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--scenario", default=os.path.join(ROOT, "scenarios", "fixed_target.yaml"))
    ap.add_argument("--no-cost", action="store_true", help="skip the render-cost part")
    ap.add_argument("--frames", type=int, default=100, help="frames of the render-cost part")
    a = ap.parse_args(argv)
    for exe in (EVAL, RENDER):
        if not os.access(exe, os.X_OK):
            sys.exit("bench sensing: %s was not built (run ./convoy setup)" % exe)
    seeds = [int(s) for s in a.seeds.split(",") if s]
    configs = ["clean", "thesis_hardware"] + EFFECTS
    with ThreadPoolExecutor(max_workers=max(1, a.jobs)) as pool:
        results = list(pool.map(lambda cs: run(a.scenario, *cs), [(c, s) for c in configs for s in seeds]))
    table = {}
    for config, seed, rows in results:
        table.setdefault(config, []).append(rows)

    def cell(config, study):
        rs = [r[study] for r in table[config]]
        mean = sum(r["std"] for r in rs) / len(rs)
        worst = max(r["std"] for r in rs)
        robust = sum(r["robust"] for r in rs) / len(rs)
        lost = sum(r["lost"] for r in rs)
        return "%6.2f %6.2f %6.2f %5d" % (mean, worst, robust, lost)

    print("breadcrumb scatter, cm (docs/sensing.md): %s, seeds %s; per study: mean std over the seeds, worst seed,"
          % (os.path.relpath(a.scenario, ROOT), a.seeds))
    print("robust std (1.4826 MAD), lost frames (all seeds); std = sqrt(var x + var y) of the 1 Hz breadcrumbs")
    print("| %-26s | %-27s | %-27s |" % ("camera", "stationary 1.5 m", "yaw 0-80 deg"))
    print("| %-26s | %-27s | %-27s |" % ("", "  mean  worst robust  lost", "  mean  worst robust  lost"))
    print("|%s|%s|%s|" % ("-" * 28, "-" * 29, "-" * 29))
    for c in configs:
        name = c if c in ("clean", "thesis_hardware") else "clean + " + c
        print("| %-26s | %s | %s |" % (name, cell(c, "stationary"), cell(c, "yaw")))
    print("| %-26s | %6.2f %20s | %6.2f %20s |" % ("thesis (real hardware)", THESIS["stationary"], "", THESIS["yaw"], ""))
    sys.stdout.flush()
    if not a.no_cost:
        print("\nrender cost per effect (render_frame --bench %d, corner_obstacle.yaml; its second table):" % a.frames)
        sys.stdout.flush()
        return subprocess.call([RENDER, "--scenario", os.path.join(ROOT, "scenarios", "corner_obstacle.yaml"),
                                "--bench", str(a.frames)])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
