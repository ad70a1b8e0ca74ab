#!/usr/bin/env python3
"""Lock-step end to end (docs/simulation.md "Lock-step"):

1. lockstep_short.yaml three times at rate factor max, the second time with two busy-loop
   processes beside it (the 2-core machine then has no core to spare): metrics.json identical but
   for the host's timing (tools/same_metrics.py), trace.csv identical byte for byte;
2. a run whose planner is unloaded from the follower's manager mid-run: the world stops the run
   within its lock-step timeout and names /follower0/planner as the stage that did not answer.

Every run starts its own master on a free port (this test's rostest master is not used)."""
import os
import shutil
import subprocess
import sys
import tempfile
import time
import unittest

import rospkg

HERE = os.path.dirname(os.path.abspath(__file__))
TOOLS = rospkg.RosPack().get_path("convoy_tools")  # tools/ (devel) or share/convoy_tools (install)
sys.path.insert(0, TOOLS)
import same_metrics  # noqa: E402

SCENARIO = os.path.join(HERE, "lockstep_short.yaml")
RUNNER = os.path.join(TOOLS, "run_scenario.py")


def run(out, extra=(), timeout=240):
    return subprocess.run(["/usr/bin/python3", RUNNER, SCENARIO, "--out", out, "--no-plot"] + list(extra),
                          capture_output=True, text=True, timeout=timeout)


class LockStep(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="convoy_lockstep_test_")
        cls.outs = [os.path.join(cls.tmp, "run%d" % i) for i in range(3)]
        cls.results = []
        for i, out in enumerate(cls.outs):
            busy = []
            if i == 1:  # two processes that want a whole core each
                busy = [subprocess.Popen(["/usr/bin/python3", "-c", "while True: pass"]) for _ in range(2)]
            try:
                cls.results.append(run(out))
            finally:
                for p in busy:
                    p.kill()
                    p.wait()

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_0_runs_complete(self):
        for out, r in zip(self.outs, self.results):
            self.assertEqual(r.returncode, 0, "%s: %s" % (out, r.stdout[-2000:] + r.stderr[-2000:]))

    def test_1_same_metrics(self):
        paths = [os.path.join(o, "metrics.json") for o in self.outs]
        self.assertEqual(same_metrics.main(paths), 0, "metrics.json differ between runs (printed above)")

    def test_2_same_trace(self):
        traces = []
        for o in self.outs:
            with open(os.path.join(o, "trace.csv"), "rb") as f:
                traces.append(f.read())
        self.assertGreater(len(traces[0]), 1000)
        for i, t in enumerate(traces[1:], 1):
            self.assertEqual(t, traces[0], "trace.csv of run %d differs from run 0" % i)

    def test_3_a_silent_stage_fails_the_run_naming_it(self):
        out = os.path.join(self.tmp, "silent")
        proc = subprocess.Popen(["/usr/bin/python3", RUNNER, SCENARIO, "--out", out, "--no-plot", "--rate-factor",
                                 "2", "--lockstep-timeout", "3"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                text=True)
        # once sim time runs, unload the planner from follower0's manager (its own master's port)
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and proc.poll() is None:
            try:
                with open(os.path.join(out, "progress")) as f:
                    if '"sim_t"' in f.read():
                        break
            except OSError:
                pass
            time.sleep(0.2)
        env = dict(os.environ, ROS_HOME=os.path.join(out, "ros_home"), ROS_LOG_DIR=os.path.join(out, "ros_home", "log"))
        with open(os.path.join(out, "ros_master_uri")) as f:
            env["ROS_MASTER_URI"] = f.read().strip()
        unload = subprocess.run(["rosrun", "nodelet", "nodelet", "unload", "/follower0/planner", "/follower0/manager"],
                                capture_output=True, text=True, env=env, timeout=60)
        self.assertEqual(unload.returncode, 0, unload.stdout + unload.stderr)
        output, _ = proc.communicate(timeout=120)
        print(output[-1500:])
        self.assertNotEqual(proc.returncode, 0, "the run went on without the planner")
        with open(os.path.join(out, "world_error.txt")) as f:
            why = f.read()
        print("[lockstep] world: " + why)
        self.assertIn("/follower0/planner did not answer", why)


if __name__ == "__main__":
    import rostest
    rostest.rosrun("convoy", "lockstep", LockStep)
