#!/usr/bin/env python3
"""Script test of tools/plot_run.py on synthetic trace.csv files (a circle run, two followers;
one trace with all-nan and missing columns; bad inputs)."""
import csv
import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
TOOL = os.path.normpath(os.path.join(HERE, "..", "plot_run.py"))
FIGS = ["fig_path", "fig_position", "fig_velocity", "fig_heading", "fig_phi", "fig_sliding"]
FIELDS = [
    "x", "y", "yaw", "odom_x", "odom_y", "odom_yaw", "odom_v", "odom_omega", "des_status", "des_x", "des_y",
    "des_path_angle", "des_speed", "des_path_angle_rate", "desired_error", "path_deviation", "gap_error",
    "clearance", "snake_status", "snake_phi", "snake_area", "crumb_new", "crumb_valid", "crumb_x", "crumb_y",
    "crumb_odom_x", "crumb_odom_y", "cmd_v", "cmd_omega", "ctrl_status", "ctrl_err_x", "ctrl_err_y",
    "ctrl_err_th", "ctrl_s_x", "ctrl_s_y", "ctrl_s_th", "ctrl_ueq_r", "ctrl_ueq_l", "ctrl_wr", "ctrl_wl",
    "snake_x", "snake_y", "tracked_ahead", "vehicle_gap", "leader_path_deviation",
]


def synthetic(path, followers=("follower0",), nan_fields=(), drop_fields=(), rows=300):
    """A 2.75 m circle at 5 cm/s, 10 Hz, deterministic."""
    r, v = 2.75, 0.05
    header = ["t", "leader_x", "leader_y", "leader_yaw", "leader_v"]
    for f in followers:
        header += ["%s_%s" % (f, k) for k in FIELDS if k not in drop_fields]
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(header)
        for i in range(rows):
            t = 0.1 * i
            a = v * t / r
            row = [t, r * math.sin(a + 0.5), r * (1 - math.cos(a + 0.5)), a + 0.5, v]
            for j, f in enumerate(followers):
                lag = 1.0 * (j + 1) / r
                b = a + 0.5 - lag
                e = 0.01 * math.sin(0.3 * t)
                vals = dict(x=r * math.sin(b), y=r * (1 - math.cos(b)), yaw=b, odom_x=r * math.sin(b) + e,
                            odom_y=r * (1 - math.cos(b)), odom_yaw=b, odom_v=v, odom_omega=v / r, des_status=2,
                            des_x=r * math.sin(b), des_y=r * (1 - math.cos(b)), des_path_angle=b, des_speed=v,
                            des_path_angle_rate=v / r, desired_error=abs(e), path_deviation=0.005,
                            gap_error=0.01, clearance=1.0, snake_status=1, snake_phi=0.01 * math.sin(t),
                            snake_area=900.0, crumb_new=1 if i % 10 == 0 else 0, crumb_valid=1,
                            crumb_x=1.0, crumb_y=0.0, crumb_odom_x=r * math.sin(a + 0.5),
                            crumb_odom_y=r * (1 - math.cos(a + 0.5)), cmd_v=v, cmd_omega=v / r, ctrl_status=0,
                            ctrl_err_x=e, ctrl_err_y=0.0, ctrl_err_th=0.0, ctrl_s_x=e, ctrl_s_y=0.0,
                            ctrl_s_th=0.0, ctrl_ueq_r=0.6, ctrl_ueq_l=0.5, ctrl_wr=0.6, ctrl_wl=0.5,
                            snake_x=320.0, snake_y=240.0, tracked_ahead=1, vehicle_gap=0.49,
                            leader_path_deviation=0.005)
                for k in FIELDS:
                    if k in drop_fields:
                        continue
                    row.append("nan" if k in nan_fields else vals[k])
            w.writerow(row)


def run_tool(d):
    return subprocess.run([sys.executable, TOOL, d], capture_output=True, text=True, timeout=120)


class PlotRunTest(unittest.TestCase):
    def test_full_trace_two_followers(self):
        with tempfile.TemporaryDirectory() as d:
            synthetic(os.path.join(d, "trace.csv"), followers=("follower0", "follower1"))
            with open(os.path.join(d, "metrics.json"), "w") as f:
                json.dump({"follower0": {"desired_error_max_m": 0.01, "path_deviation_rms_m": 0.005}}, f)
            p = run_tool(d)
            self.assertEqual(p.returncode, 0, p.stderr)
            for fig in FIGS:
                for suffix in ("", "_follower1"):
                    png = os.path.join(d, fig + suffix + ".png")
                    self.assertTrue(os.path.isfile(png), "%s not written; stdout:\n%s" % (png, p.stdout))
                    self.assertGreater(os.path.getsize(png), 5000, png)
                    with open(png, "rb") as fh:
                        self.assertEqual(fh.read(8), b"\x89PNG\r\n\x1a\n")
            self.assertNotIn("missing", p.stdout, "a complete trace reports nothing missing")
            convoy = os.path.join(d, "fig_convoy.png")  # several followers: the convoy figure too
            self.assertTrue(os.path.isfile(convoy) and os.path.getsize(convoy) > 5000, p.stdout)

    def test_all_nan_and_missing_columns(self):
        with tempfile.TemporaryDirectory() as d:
            synthetic(os.path.join(d, "trace.csv"), nan_fields=("snake_phi", "ctrl_s_x", "ctrl_s_y", "ctrl_s_th",
                                                                 "crumb_odom_x", "crumb_odom_y"),
                      drop_fields=("ctrl_wr", "ctrl_wl", "odom_omega"))
            p = run_tool(d)
            self.assertEqual(p.returncode, 0, p.stderr)
            for fig in FIGS:
                self.assertTrue(os.path.isfile(os.path.join(d, fig + ".png")), fig)
            self.assertIn("snake_phi", p.stdout, "says the principal angle is missing")
            self.assertIn("ctrl_s_x", p.stdout)
            self.assertIn("ctrl_wr", p.stdout)
            self.assertIn("crumb_odom_x", p.stdout)

    def test_bad_inputs(self):
        with tempfile.TemporaryDirectory() as d:
            self.assertEqual(run_tool(d).returncode, 2, "no trace.csv")
            open(os.path.join(d, "trace.csv"), "w").close()
            self.assertEqual(run_tool(d).returncode, 2, "empty trace.csv")
            with open(os.path.join(d, "trace.csv"), "w") as f:
                f.write("t,leader_x\n0,0\n")
            self.assertEqual(run_tool(d).returncode, 2, "no follower columns")


if __name__ == "__main__":
    import rostest

    rostest.rosrun("convoy_tools", "plot_run", PlotRunTest)
