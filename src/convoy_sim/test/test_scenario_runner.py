#!/usr/bin/env python3
"""End-to-end test of tools/run_scenario.py with the simulated world and bases (no pipeline): it must
validate, run to the end on its own master, and leave trace.csv and metrics.json with nulls where no
planner ran. A bad scenario must exit 2 before anything starts."""
import csv
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import rospkg

HERE = os.path.dirname(os.path.abspath(__file__))
RUNNER = os.path.join(rospkg.RosPack().get_path("convoy_tools"), "run_scenario.py")  # tools/ (devel)


class RunnerTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.out = tempfile.mkdtemp(prefix="convoy_runner_test_")
        cls.proc = subprocess.run(["/usr/bin/python3", RUNNER, os.path.join(HERE, "scenario_runner_tiny.yaml"),
                                   "--out", cls.out, "--summary", "--no-plot", "--timeout", "90"],
                                  capture_output=True, text=True, timeout=120)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.out, ignore_errors=True)

    def test_run_completes(self):
        self.assertEqual(self.proc.returncode, 0, self.proc.stdout + self.proc.stderr)
        self.assertIn("100 %", self.proc.stdout)
        self.assertIn("rms_gap_error_m", self.proc.stdout)

    def test_metrics(self):
        with open(os.path.join(self.out, "metrics.json")) as f:
            m = json.load(f)
        self.assertEqual(m["scenario"], "runner_tiny")
        self.assertAlmostEqual(m["sim_duration_s"], 4.0, places=1)
        f0 = m["followers"][0]
        self.assertEqual(f0["name"], "follower0")
        # null without the follower pipeline (no planner), numbers with it
        for key in ("rms_desired_error_m", "breadcrumbs_accepted"):
            self.assertTrue(f0[key] is None or f0[key] >= 0, "%s: null or a number, got %r" % (key, f0[key]))
        self.assertIsNotNone(f0["rms_gap_error_m"], "the bases publish ground truth")
        self.assertGreater(f0["min_clearance_m"], 1.0)
        self.assertEqual(f0["collisions"], 0)

    def test_trace(self):
        with open(os.path.join(self.out, "trace.csv")) as f:
            rows = list(csv.reader(f))
        self.assertEqual(rows[0][:5], ["t", "leader_x", "leader_y", "leader_yaw", "leader_v"])
        self.assertIn("follower0_ctrl_wl", rows[0])
        lx = [float(r[1]) for r in rows[1:]]
        self.assertGreater(len(lx), 60)
        finite = [v for v in lx if math.isfinite(v)]
        self.assertTrue(finite, "leader truth recorded")
        self.assertGreater(finite[-1], 1.5 + 0.5, "the leader drove forward")

    def test_bad_scenario_exits_2_first(self):
        out = tempfile.mkdtemp(prefix="convoy_runner_bad_")
        try:
            p = subprocess.run(["/usr/bin/python3", RUNNER, os.path.join(HERE, "scenario_bad_radius.yaml"),
                                "--out", out], capture_output=True, text=True, timeout=60)
            self.assertEqual(p.returncode, 2)
            self.assertIn("leader.path[0].radius", p.stderr)
            self.assertFalse(os.path.exists(os.path.join(out, "run.launch")), "nothing started")
        finally:
            shutil.rmtree(out, ignore_errors=True)


if __name__ == "__main__":
    import rostest
    rostest.rosrun("convoy_sim", "test_scenario_runner", RunnerTest)
