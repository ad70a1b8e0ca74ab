#!/usr/bin/env python3
"""rostest of the recorder (docs/metrics.md): a fake /world/state with the leader and follower0
(follower1 is in no state and publishes nothing), sim time driven by this test, then trace.csv columns
and rows and metrics.json fields (null where no planner ran) are checked. Bad input too: a
non-finite pose and a state going backwards are ignored."""
import csv
import json
import math
import os
import shutil
import subprocess
import tempfile
import time
import unittest

import rospy
import rostest
from convoy_msgs.msg import Breadcrumb
from convoy_sim.msg import VehicleState, WorldState
from rosgraph_msgs.msg import Clock

FOLLOWER_COLUMNS = [
    "x", "y", "yaw", "odom_x", "odom_y", "odom_yaw", "odom_v", "odom_omega", "des_status", "des_x", "des_y",
    "des_path_angle", "des_speed", "des_path_angle_rate", "desired_error", "path_deviation", "gap_error",
    "clearance", "snake_status", "snake_phi", "snake_area", "crumb_new", "crumb_valid", "crumb_x", "crumb_y",
    "crumb_odom_x", "crumb_odom_y", "cmd_v", "cmd_omega", "ctrl_status", "ctrl_err_x", "ctrl_err_y",
    "ctrl_err_th", "ctrl_s_x", "ctrl_s_y", "ctrl_s_th", "ctrl_ueq_r", "ctrl_ueq_l", "ctrl_wr", "ctrl_wl",
    "snake_x", "snake_y", "tracked_ahead", "vehicle_gap", "leader_path_deviation"]
FOLLOWER_KEYS = ["name", "rms_desired_error_m", "max_desired_error_m", "rms_path_deviation_m",
                 "max_path_deviation_m", "rms_gap_error_m", "min_clearance_m", "collisions", "target_lost_s",
                 "breadcrumbs_accepted"]
DURATION = 3.0
SPEED = 0.5  # m/s, leader and follower0
TOL = 0.02   # m: sample-and-hold of 10 ms clock steps


def vehicle(name, x, y, v):
    m = VehicleState()
    m.name = name
    m.truth.x, m.truth.y, m.truth_v = x, y, v
    m.odom.x, m.odom.y, m.odom_v = x, y, v  # starts at the world origin: odometry = truth
    return m


def state(t, vehicles):
    m = WorldState()
    m.header.stamp = rospy.Time.from_sec(t)
    m.header.frame_id = "world"
    m.vehicles = vehicles
    return m


def subscribed_topics():
    """Topics with a subscriber, from the master."""
    import rosgraph
    state = rosgraph.Master("/test_scenario_recorder").getSystemState()
    return [t for t, _ in state[1]]


def wait_for(cond, timeout, what):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if cond():
            return
        time.sleep(0.02)
    raise AssertionError("timed out waiting for " + what)


class RecorderTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_scenario_recorder")
        cls.out = tempfile.mkdtemp(prefix="convoy_recorder_test_")
        scenario = rospy.get_param("~scenario_file")
        # no pipeline here: the gate waits for /world/state only (a list cannot be a command-line parameter)
        rospy.set_param("/recorder_under_test/gate_topics", [])
        cls.proc = subprocess.Popen(["rosrun", "convoy_sim", "recorder", "_scenario_file:=" + scenario,
                                     "_out_dir:=" + cls.out, "_rate_hz:=20", "__name:=recorder_under_test"])
        clock = rospy.Publisher("/clock", Clock, queue_size=100)
        world = rospy.Publisher("/world/state", WorldState, queue_size=100)
        crumb = rospy.Publisher("/follower0/breadcrumb", Breadcrumb, queue_size=10)
        for p in (world, crumb):
            wait_for(lambda p=p: p.get_num_connections() > 0, 20.0, "the recorder to subscribe to " + p.name)
        # the recorder opens its gate once its inputs are connected (the world would wait for this)
        wait_for(lambda: "/recorder_under_test/start_gate" in subscribed_topics(), 20.0, "the recorder's start gate")
        t = 0.0
        step = 0.01
        sent_crumb = sent_nan = sent_backwards = False
        # past the end by the recorder's lag (0.5 s), so it writes every row and the metrics
        while t <= DURATION + 1.0 and cls.proc.poll() is None:
            clock.publish(Clock(clock=rospy.Time.from_sec(t)))
            follower = vehicle("follower0", SPEED * t, 0.0, SPEED)
            if t >= 1.0 and not sent_nan:
                sent_nan = True   # bad input: a non-finite pose must be ignored, not recorded
                follower = vehicle("follower0", float("nan"), 0.0, SPEED)
            world.publish(state(t, [vehicle("leader", 1.5 + SPEED * t, 0.0, SPEED), follower]))
            if t >= 1.5 and not sent_crumb:
                sent_crumb = True
                b = Breadcrumb()
                b.header.stamp = rospy.Time.from_sec(t)
                b.header.frame_id = "follower0/base_link"
                b.valid = True
                b.position.x, b.position.y = 1.5, 0.2
                crumb.publish(b)
            if t >= 2.0 and not sent_backwards:
                sent_backwards = True  # bad input: a state going backwards is ignored
                world.publish(state(0.5, [vehicle("leader", 99.0, 0.0, 0.0), vehicle("follower0", 99.0, 0.0, 0.0)]))
            time.sleep(0.004)
            t = round(t + step, 6)
        try:
            cls.rc = cls.proc.wait(timeout=20.0)
        except subprocess.TimeoutExpired:
            cls.proc.kill()
            cls.rc = None
        with open(os.path.join(cls.out, "trace.csv")) as f:
            cls.rows = list(csv.reader(f))
        metrics_path = os.path.join(cls.out, "metrics.json")
        cls.metrics = json.load(open(metrics_path)) if os.path.exists(metrics_path) else None

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.out, ignore_errors=True)

    def col(self, name):
        i = self.rows[0].index(name)
        return [float(r[i]) for r in self.rows[1:]]

    def test_exits_zero_when_done(self):
        self.assertEqual(self.rc, 0, "the recorder must exit 0 after writing metrics.json")

    def test_header_is_the_schema(self):
        expected = ["t", "leader_x", "leader_y", "leader_yaw", "leader_v"]
        for f in ("follower0", "follower1"):
            expected += [f + "_" + c for c in FOLLOWER_COLUMNS]
        self.assertEqual(self.rows[0], expected)

    def test_rows_on_the_fixed_grid(self):
        t = self.col("t")
        self.assertAlmostEqual(t[0], 0.0, places=6)
        self.assertAlmostEqual(t[-1], DURATION, places=6)
        self.assertEqual(len(t), int(round(DURATION * 20)) + 1)
        for a, b in zip(t, t[1:]):
            self.assertAlmostEqual(b - a, 0.05, places=6)
        for r in self.rows[1:]:
            self.assertEqual(len(r), len(self.rows[0]))

    def test_values(self):
        t = self.col("t")
        x = self.col("follower0_x")
        lx = self.col("leader_x")
        for ti, xi, li in zip(t[2:], x[2:], lx[2:]):
            self.assertLess(abs(xi - SPEED * ti), TOL, "follower0_x at t=%.2f" % ti)
            self.assertLess(abs(li - 1.5 - SPEED * ti), TOL, "leader_x at t=%.2f" % ti)
        self.assertTrue(all(math.isfinite(v) for v in x[2:]), "the NaN pose must be ignored")
        gap = self.col("follower0_gap_error")
        for ti, g in zip(t[2:], gap[2:]):
            self.assertLess(abs(g - 0.5), TOL, "gap error at t=%.2f" % ti)
        clearance = self.col("follower0_clearance")
        self.assertLess(abs(clearance[-1] - 1.25), 1e-6)
        self.assertTrue(all(math.isnan(v) for v in self.col("follower0_desired_error")), "no planner: nan")
        self.assertTrue(all(math.isnan(v) for v in self.col("follower0_des_x")))

    def test_crumb_columns(self):
        new = self.col("follower0_crumb_new")
        self.assertEqual(sum(new), 1.0, "exactly one row flags the one breadcrumb")
        i = new.index(1.0)
        self.assertAlmostEqual(self.col("follower0_crumb_x")[i], 1.5)
        self.assertAlmostEqual(self.col("follower0_crumb_y")[i], 0.2)
        # put into odom with the odometry pose at its stamp (x = 0.5 * 1.5, yaw 0)
        self.assertLess(abs(self.col("follower0_crumb_odom_x")[i] - (0.75 + 1.5)), TOL)
        self.assertLess(abs(self.col("follower0_crumb_odom_y")[i] - 0.2), 1e-6)

    def test_silent_follower_is_all_nan(self):
        for c in FOLLOWER_COLUMNS:
            if c == "crumb_new":
                continue
            self.assertTrue(all(math.isnan(v) for v in self.col("follower1_" + c)), "follower1_" + c)

    def test_metrics_json(self):
        m = self.metrics
        self.assertIsNotNone(m, "metrics.json was not written")
        for k in ("scenario", "sim_duration_s", "wall_duration_s", "real_time_factor", "followers"):
            self.assertIn(k, m)
        self.assertEqual(m["scenario"], "recorder_tiny")
        self.assertAlmostEqual(m["sim_duration_s"], DURATION, places=2)
        self.assertGreater(m["real_time_factor"], 0.0)
        self.assertEqual([f["name"] for f in m["followers"]], ["follower0", "follower1"])
        f0, f1 = m["followers"]
        for f in (f0, f1):
            for k in FOLLOWER_KEYS:
                self.assertIn(k, f)
        # no planner, no tracker: null, never made up
        for k in ("rms_desired_error_m", "max_desired_error_m", "rms_path_deviation_m", "max_path_deviation_m",
                  "target_lost_s", "breadcrumbs_accepted"):
            self.assertIsNone(f0[k], k)
        self.assertLess(abs(f0["rms_gap_error_m"] - 0.5), TOL)
        self.assertLess(abs(f0["min_clearance_m"] - 1.25), 1e-6)
        self.assertEqual(f0["collisions"], 0)
        for k in FOLLOWER_KEYS[1:]:
            if k != "collisions":
                self.assertIsNone(f1[k], "follower1 " + k)


if __name__ == "__main__":
    rostest.rosrun("convoy_sim", "test_scenario_recorder", RecorderTest)
