#!/usr/bin/env python3
"""bench.py [NAME] [ARGS...]: the stack's rerunnable benchmarks / evaluations (`./convoy bench NAME`).

A table of name -> command; each command is a built executable of the devel space
($CONVOY_BUILD_DIR, default .build) or a script in tools/. Without NAME: list them.
Add yours as one line in BENCHES.
"""
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BUILD = os.environ.get("CONVOY_BUILD_DIR", os.path.join(ROOT, ".build"))

# name: (description, command: ["devel:PKG/EXE" | "tool:SCRIPT.py", args...])
BENCHES = {
    "closed-loop": ("the Ch. 6 scenarios in the simulated closed loop, faithful vs improved control law "
                    "-> docs/generated/compare.md, shown in docs/closed_loop.md (takes minutes)",
                    ["tool:compare_laws.py", "--leader-position", "off"]),
    "crumb-rate": ("the Ch. 6 scenarios and the 0.5 m/s stop at 1, 2 and 5 breadcrumbs/s, improved law "
                   "-> docs/generated/crumbrate.md, docs/images/crumbrate_*.png, shown in docs/closed_loop.md "
                   "(takes ~10 minutes)",
                   ["tool:compare_laws.py", "--laws", "path_frame_smc", "--scenarios",
                    "fixed_target.yaml,circle_2p75.yaml,circle_fast.yaml,circle_fast_stop.yaml", "--breadcrumb-rates", "1,2,5",
                    "--leader-position", "off", "--table", "crumbrate", "--bench-name", "crumb-rate",
                                       "--out", os.path.join(ROOT, ".runs", "crumbrate")]),
    "leader-position": ("the Ch. 6 scenarios and the 0.5 m/s stop with the planner's cap on the tracker's every-frame "
                        "relative position (leader_position:=true), 1 crumb/s -> docs/generated/leaderpos.md, shown in "
                        "docs/closed_loop.md (takes ~5 minutes)",
                        ["tool:compare_laws.py", "--laws", "path_frame_smc", "--scenarios",
                         "fixed_target.yaml,circle_2p75.yaml,circle_fast.yaml,circle_fast_stop.yaml", "--leader-position",
                         "on", "--table", "leaderpos", "--bench-name", "leader-position",
                         "--out", os.path.join(ROOT, ".runs", "leaderpos")]),
    "convoy": ("convoys of three and five (corner, stop-and-go, figure eight), every follower, the thesis's law, "
               "the improved law and the pursuit baseline -> docs/generated/convoy.md, shown in docs/closed_loop.md "
               "(takes ~11 minutes)",
               ["tool:compare_laws.py", "--convoy", "--laws", "sliding_mode,path_frame_smc,pursuit", "--scenarios",
                "convoy_3.yaml,convoy_5.yaml,convoy_5_stop_go.yaml,convoy_5_figure8.yaml", "--table", "convoy",
                "--bench-name", "convoy", "--out", os.path.join(ROOT, ".runs", "convoy")]),
    "stops": ("issue 16's stops (while catching up, from 0.5 m/s, dead): closest approach against the braking-physics "
              "limit, reverse; convoy mode (--mode lone: the thesis's lone follower) -> docs/generated/stops.md, "
              "shown in docs/spacing.md (~3 minutes)",
              ["tool:bench_stops.py"]),
    "spacing": ("issue 16's string stability: the five-vehicle stop-and-go and corner convoys under constant spacing "
                "and time headway, every follower's gap-error ratios -> docs/generated/convoy_spacing.md, shown in "
                "docs/spacing.md (~6 minutes)",
                ["tool:bench_spacing.py"]),
    "spacing-analysis": ("issue 16's linearised gap dynamics: the string-stability gain of one follower for each time "
                         "headway and the smallest stable one, from the config files (docs/spacing.md; instant)",
                         ["tool:spacing_analysis.py"]),
    "control": ("kinematic closed loop of both control laws, line and circle at 5 cm/s and 0.5 m/s (convoy_control)",
                ["devel:convoy_control/convoy_control_bench"]),
    "camera": ("simulated camera: CPU time per 640x480 frame, moving and still follower, the first renderer "
               "(ReferenceRenderer) and the new one side by side on the same frames, images compared (convoy_sim; "
               "other scenes: --scenario FILE [--follower NAME])",
               ["devel:convoy_sim/render_frame", "--scenario", os.path.join(ROOT, "scenarios", "corner_obstacle.yaml"),
                "--bench", "200"]),
    "sensing": ("breadcrumb std of the standing target and the 0-80 deg yaw study: clean vs thesis_hardware vs the "
                "thesis, and each effect alone; then each effect's render cost -> docs/sensing.md (~6 minutes)",
                ["tool:bench_sensing.py"]),
    "pan": ("the pan unit (issue 11): the half circle at 0.15 m/s over radii 0.5-2 m, fixed camera vs pan unit "
            "(lost time, path deviation, the smallest radius without loss), and breadcrumb accuracy with the pan "
            "moving vs still -> docs/pan.md (~15 minutes)", ["tool:bench_pan.py"]),
    "realism": ("the Ch. 6 scenarios, the corner and the convoy of three, clean vs thesis_hardware camera, 3 seeds "
                "each, median / worst, and the issue's goals -> docs/sensing.md (~25 minutes)",
                ["tool:bench_realism.py"]),
    "tracking": ("snake vs OpenCV inRange+findContours+moments vs hue mask+vpDot2 at 320x240..1920x1080, the snake "
                 "in every encoding, and the tracker's CPU per frame through the nodelet (each encoding, image_publisher) "
                 "-> docs/generated/tracking_bench.csv, docs/generated/tracking_bench_nodelet.csv, "
                 "docs/images/tracking_bench.png (convoy_tracking; ~5 minutes)",
                 ["tool:bench_tracking.py"]),
    "tracking-accuracy": ("snake accuracy and robustness on rendered sequences vs ground truth "
                          "-> docs/generated/tracking_accuracy.csv (convoy_tracking)",
                          ["tool:bench_tracking_accuracy.py"]),
    "planner": ("planner core: per-crumb / per-cycle time at 50, 200, 1000 crumbs; quadrature vs 1e-6 stepping "
                "-> docs/planner_bench.md, docs/images/planner_bench.png (convoy_planner)",
                ["/usr/bin/python3", os.path.join(ROOT, "convoy_planner", "tools", "planner_bench.py")]),
}


def resolve(cmd):
    head, rest = cmd[0], cmd[1:]
    if head.startswith("devel:"):
        path = os.path.join(BUILD, "devel", "lib", head[len("devel:"):])
        if not os.access(path, os.X_OK):
            sys.exit("bench: %s was not built (run ./convoy setup)" % path)
        return [path] + rest
    if head.startswith("tool:"):
        return ["/usr/bin/python3", os.path.join(ROOT, "tools", head[len("tool:"):])] + rest
    return cmd


def main(argv):
    if not argv or argv[0] in ("-h", "--help", "list"):
        print("benchmarks (./convoy bench NAME [ARGS]):")
        for name, (desc, _) in sorted(BENCHES.items()):
            print("  %-12s %s" % (name, desc))
        return 0
    name = argv[0]
    if name not in BENCHES:
        print("bench: unknown benchmark '%s' (known: %s)" % (name, ", ".join(sorted(BENCHES))), file=sys.stderr)
        return 2
    return subprocess.call(resolve(BENCHES[name][1]) + argv[1:])


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
