#!/usr/bin/env python3
"""Bag record and replay end to end (issue 5 "Bags"): a short scenario is run with
`tools/run_scenario.py --record --record-images --compress`, then `replay_metrics.launch` (convoy's replay.launch and the
recorder) runs the pipeline again on that bag (use_sim_time, rosbag play --clock) with the recorder. The replay must see the
same breadcrumbs (the same images give the same snake), plan the same desired point and command
the base the same way, and the bag's own pipeline outputs must not leak into the replay.

Both runs start their own master on a free port (this test's rostest master is not used)."""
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
TOOLS = rospkg.RosPack().get_path("convoy_tools")  # tools/ (devel) or share/convoy_tools (install)
sys.path.insert(0, TOOLS)
import trace_metrics as tm  # noqa: E402
from run_scenario import free_port  # noqa: E402

SCENARIO = os.path.join(HERE, "replay_short.yaml")
F = "follower0"


class ReplayTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="convoy_replay_test_")
        cls.rec = os.path.join(cls.tmp, "recorded")
        cls.rep = os.path.join(cls.tmp, "replayed")
        cls.record = subprocess.run(
            ["/usr/bin/python3", os.path.join(TOOLS, "run_scenario.py"), SCENARIO, "--out", cls.rec, "--record",
             "--record-images", "--compress", "--no-plot", "--timeout", "120"],
            capture_output=True, text=True, timeout=180)
        cls.bag = os.path.join(cls.rec, "run.bag")
        env = dict(os.environ)
        port = free_port()
        env["ROS_MASTER_URI"] = "http://127.0.0.1:%d" % port
        env["ROS_HOME"] = os.path.join(cls.tmp, "ros_home")
        env["ROS_LOG_DIR"] = os.path.join(cls.tmp, "ros_home", "log")
        env["PATH"] = "/usr/bin:" + env.get("PATH", "")
        cls.replay = None
        if cls.record.returncode == 0:
            # rosbag play runs free against the wall clock (not lock-step): at a quarter of real time the
            # pipeline keeps up with the bag even on a loaded 2-core machine (at rate 1 and a load of ~13 the
            # plan differed by up to 0.6 m: tf, odometry and breadcrumbs arrived in another order)
            cls.replay = subprocess.run(
                ["roslaunch", "-p", str(port), "convoy_eval", "replay_metrics.launch", "bag:=" + cls.bag, "quiet:=true",
                 "scenario:=" + SCENARIO, "out_dir:=" + cls.rep, "rate:=0.25"],
                capture_output=True, text=True, timeout=180, env=env)

    @classmethod
    def tearDownClass(cls):
        # CONVOY_KEEP_TEST_ARTIFACTS=1 keeps both runs' directories (bag, traces, ROS logs) to read a failure
        if os.environ.get("CONVOY_KEEP_TEST_ARTIFACTS"):
            print("[replay] artifacts kept in %s" % cls.tmp)
        else:
            shutil.rmtree(cls.tmp, ignore_errors=True)

    def rows(self, out):
        return tm.load(os.path.join(out, "trace.csv"))

    def test_0_both_runs_complete(self):
        self.assertEqual(self.record.returncode, 0, self.record.stdout[-3000:] + self.record.stderr[-3000:])
        self.assertTrue(os.path.getsize(self.bag) > 1e6, "the bag holds the images")
        self.assertIsNotNone(self.replay)
        self.assertEqual(self.replay.returncode, 0, self.replay.stdout[-3000:] + self.replay.stderr[-3000:])
        self.assertTrue(os.path.exists(os.path.join(self.rep, "metrics.json")))

    def crumbs(self, out):
        return [(r["t"], tm.num(r, F + "_crumb_x"), tm.num(r, F + "_crumb_y"))
                for r in self.rows(out) if r[F + "_crumb_new"] == "1" and r[F + "_crumb_valid"] == "1"]

    def test_same_breadcrumbs(self):
        a, b = self.crumbs(self.rec), self.crumbs(self.rep)
        print("[replay] breadcrumbs recorded %d, replayed %d" % (len(a), len(b)))
        if len(b) < len(a) - 1:  # what a failure needs to be understood (it flaked so once: 0 replayed)
            lines = self.replay.stdout.splitlines() + self.replay.stderr.splitlines()
            print("[replay] the replay's warnings and errors:\n" +
                  "\n".join([l for l in lines if "WARN" in l or "ERROR" in l or "FATAL" in l][:40]))
            rows = self.rows(self.rep)
            print("[replay] replayed snake status by row (first 60): " +
                  " ".join(r[F + "_snake_status"] for r in rows[:60]))
        self.assertGreaterEqual(len(a), 6)
        self.assertGreaterEqual(len(b), len(a) - 1, "the replay sees (nearly) every crumb")
        by_t = {t: (x, y) for t, x, y in b}
        common = [(x, y, by_t[t]) for t, x, y in a if t in by_t]
        self.assertGreaterEqual(len(common), len(a) - 2)
        worst = max(math.hypot(x - q[0], y - q[1]) for x, y, q in common)
        print("[replay] largest breadcrumb difference %.6f m over %d crumbs" % (worst, len(common)))
        self.assertLess(worst, 0.005, "the same images give the same crumbs")

    def test_same_plan_and_commands(self):
        a = self.rows(self.rec)
        b = {r["t"]: r for r in self.rows(self.rep)}
        des, cmd, n_cmd, idle_one = [], [], 0, 0
        for r in a:
            s = b.get(r["t"])
            if s is None:
                continue
            # Idle (status 0: no crumb yet) has no plan, only "hold still at the follower": the row the
            # first crumb lands in is cycle timing (the first desired point lies 0.5 m ahead of the
            # follower here), so a row where exactly one run is still Idle is counted, not compared
            st = [tm.num(r, F + "_des_status"), tm.num(s, F + "_des_status")]
            if all(map(math.isfinite, st)) and (st[0] == 0) != (st[1] == 0):
                idle_one += 1
                continue
            p = [tm.num(r, F + "_des_x"), tm.num(r, F + "_des_y"), tm.num(s, F + "_des_x"), tm.num(s, F + "_des_y")]
            if all(map(math.isfinite, p)):
                des.append(math.hypot(p[0] - p[2], p[1] - p[3]))
            v = [tm.num(r, F + "_cmd_v"), tm.num(s, F + "_cmd_v")]
            if all(map(math.isfinite, v)):
                cmd.append(abs(v[0] - v[1]))
                n_cmd += 1
        print("[replay] desired point difference max %.4f m over %d rows; cmd_v difference max %.4f m/s over %d rows; "
              "%d row(s) where only one run was still Idle" % (max(des), len(des), max(cmd), len(cmd), idle_one))
        if max(des) >= 0.02 or max(cmd) >= 0.05:  # what a failure needs to be understood
            for r in a[:]:
                s = b.get(r["t"])
                if s is not None and any(r[F + k] != s[F + k] for k in ("_des_x", "_des_status", "_ctrl_status")):
                    print("[replay] t %s recorded des (%s, %s) status %s ctrl %s | replayed des (%s, %s) status %s ctrl %s"
                          % (r["t"], r[F + "_des_x"], r[F + "_des_y"], r[F + "_des_status"], r[F + "_ctrl_status"],
                             s[F + "_des_x"], s[F + "_des_y"], s[F + "_des_status"], s[F + "_ctrl_status"]))
                    break
            warnings = [l for l in self.replay.stdout.splitlines() + self.replay.stderr.splitlines() if "WARN" in l]
            print("[replay] the replay's warnings:\n" + "\n".join(warnings[:30]))
        self.assertGreater(len(des), 0.7 * len(a))
        self.assertLessEqual(idle_one, 3, "the first crumb lands within a few cycles (0.05 s rows) in both runs")
        self.assertLess(max(des), 0.02, "the same plan, up to the cycle timing")
        self.assertGreater(n_cmd, 0.7 * len(a), "the controller commands in the replay")
        self.assertLess(max(cmd), 0.05)

    def test_metrics_agree(self):
        with open(os.path.join(self.rec, "metrics.json")) as f:
            m1 = json.load(f)["followers"][0]
        with open(os.path.join(self.rep, "metrics.json")) as f:
            m2 = json.load(f)["followers"][0]
        print("[replay] recorded %s\n[replay] replayed %s" % (json.dumps(m1, sort_keys=True), json.dumps(m2, sort_keys=True)))
        self.assertEqual(m2["target_lost_s"], 0.0)
        self.assertLessEqual(abs(m1["breadcrumbs_accepted"] - m2["breadcrumbs_accepted"]), 1)
        self.assertLess(abs(m1["rms_desired_error_m"] - m2["rms_desired_error_m"]), 0.005)


if __name__ == "__main__":
    import rostest
    rostest.rosrun("convoy", "replay", ReplayTest)
