#!/usr/bin/env python3
"""rostest checker of a closed-loop scenario run: waits for the recorder's metrics.json, then
asserts the thresholds given as private parameters against it and against trace.csv.

Parameters (all optional but out_dir; a threshold that is absent is not checked):
  ~out_dir                 where the recorder writes (same as the recorder's)
  ~max_desired_error_m     metrics: max desired error (after the 5 cm settle rule)
  ~max_moving_error_m      trace: max desired error while the leader moves, after settling
  ~rms_moving_error_m      trace: RMS of the same
  ~rms_desired_error_m     metrics: RMS desired error
  ~max_path_deviation_m    metrics: max distance of the follower from the leader's true path
  ~final_gap_max_m         |arc-length gap - follow distance| at the end, from ground truth
  ~creep_window_s          the last this many seconds of the run, in which the leader stands still ...
  ~creep_max_m             ... the follower's ground-truth displacement must stay under this
  ~max_target_lost_s       metrics: time the tracker reported the target lost
  ~min_breadcrumbs         metrics: breadcrumbs accepted
  ~min_lost_episodes       trace: intervals without a target (lost or acquiring) the run must have (issue 11)
  ~max_lost_deviation_m    trace: the follower's path deviation while lost, first interval
  ~min_behind_last_seen_m  trace: arc from the farthest the follower got while lost to the leader's last seen
                           position, first interval (no extrapolation: about the follow distance)
  ~max_past_stop_m         trace: how far beyond (last seen - follow distance) it got, first interval
  ~max_resume_s            trace: every interval re-acquired, and driving again within this after it
  ~max_resume_dv_dt        trace: the commanded speed changes at most this fast (m/s^2) in 3 s after each
                           re-acquisition (no jump)
  ~timeout_s               wall time to wait for metrics.json (default 600)
  ~followers               the followers to check, each against the same thresholds (default [follower0])
  ~min_cmd_v_mps           trace: the least speed commanded (>= 0 or a hair below: no reverse)
Every measured value is printed, so the test log holds the numbers.
"""
import json
import math
import os
import sys
import time
import unittest

import rospy
import rostest

import rospkg  # noqa: E402
sys.path.insert(0, rospkg.RosPack().get_path("convoy_tools"))  # tools/ (devel) or share/convoy_tools (install)
import trace_metrics  # noqa: E402  (tools/trace_metrics.py: metrics of the trace beyond metrics.json)
from trace_metrics import load as load_trace, num  # noqa: E402  (one reader of trace.csv)



class ClosedLoop(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("check_closed_loop")
        cls.out_dir = rospy.get_param("~out_dir")
        timeout = rospy.get_param("~timeout_s", 600.0)
        path = os.path.join(cls.out_dir, "metrics.json")
        start = time.time()
        deadline = start + timeout

        def fresh():  # a metrics.json of this run, not one left by an earlier run
            return os.path.exists(path) and os.path.getmtime(path) >= start - 1.0
        while not fresh() and time.time() < deadline and not rospy.is_shutdown():
            time.sleep(0.5)
        if not fresh():
            raise AssertionError("no %s after %.0f s of wall time" % (path, timeout))
        time.sleep(0.5)  # the recorder writes the trace before the metrics; let the file settle
        with open(path) as f:
            cls.metrics = json.load(f)
        cls.names = rospy.get_param("~followers", ["follower0"])
        cls.followers = {f["name"]: f for f in cls.metrics["followers"]}
        cls.trace = load_trace(os.path.join(cls.out_dir, "trace.csv"))
        for name in cls.names:
            print("[closed loop] %s: %s" % (cls.metrics.get("scenario"), json.dumps(cls.followers.get(name), sort_keys=True)))
        sys.stdout.flush()

    def each(self, check, names=None):
        """check(name) for every follower asked for (or of names), each failure reported with its follower."""
        for name in self.names if names is None else names:
            with self.subTest(follower=name):
                self.assertIn(name, self.followers, "no %s in metrics.json" % name)
                check(name)

    def threshold(self, key):
        return rospy.get_param("~" + key, None)

    def check_metric(self, param, key, minimum=False, at_most=False, names=None):
        limit = self.threshold(param)
        if limit is None:
            self.skipTest("%s not asked for" % param)

        def check(name):
            value = self.followers[name].get(key)
            print("[closed loop] %s %s = %s (limit %s %s)" % (name, key, value,
                                                              ">=" if minimum else "<=" if at_most else "<", limit))
            self.assertIsNotNone(value, "%s could not be computed (null in metrics.json)" % key)
            if at_most:  # counts: "max_X: 0" means none
                self.assertLessEqual(value, limit, "%s = %s, expected <= %s" % (key, value, limit))
            elif minimum:
                self.assertGreaterEqual(value, limit, "%s = %.4f, expected >= %.4f" % (key, value, limit))
            else:
                self.assertLess(value, limit, "%s = %.4f m, expected < %.4f" % (key, value, limit))
        self.each(check, names)

    def test_max_desired_error(self):
        self.check_metric("max_desired_error_m", "max_desired_error_m")

    def check_moving(self, param, index):
        limit = self.threshold(param)
        if limit is None:
            self.skipTest("%s not asked for" % param)

        def check(name):
            value = trace_metrics.moving_desired_error(self.trace, name)[index]
            print("[closed loop] %s %s = %s (limit < %s)" % (name, param[:-2] + "_m", value, limit))
            self.assertIsNotNone(value, "the leader never moved after the follower settled")
            self.assertLess(value, limit, "%s = %.4f m, expected < %.4f" % (param, value, limit))
        self.each(check)

    def test_max_moving_error(self):
        self.check_moving("max_moving_error_m", 0)

    def test_rms_moving_error(self):
        self.check_moving("rms_moving_error_m", 1)

    def test_rms_desired_error(self):
        self.check_metric("rms_desired_error_m", "rms_desired_error_m")

    def test_path_deviation(self):
        self.check_metric("max_path_deviation_m", "max_path_deviation_m")

    def test_target_lost(self):
        self.check_metric("max_target_lost_s", "target_lost_s")

    # convoys (docs/metrics.md): identity, contacts between vehicles, string stability
    def test_identity_swaps(self):
        self.check_metric("max_identity_swaps", "identity_swaps", at_most=True)

    def test_vehicle_collisions(self):
        self.check_metric("max_vehicle_collisions", "vehicle_collisions", at_most=True)

    def test_collisions(self):
        self.check_metric("max_collisions", "collisions", at_most=True)

    def test_min_vehicle_gap(self):
        self.check_metric("min_vehicle_gap_m", "min_vehicle_gap_m", minimum=True)

    def test_leader_path_deviation(self):
        self.check_metric("max_leader_path_deviation_m", "max_leader_path_deviation_m")

    def test_other_plate_in_view(self):
        """The identity test only tests something if another plate of the same colour was in view
        beside the one tracked (~other_plate_followers: whose; default every follower)."""
        self.check_metric("min_other_plate_in_view_s", "other_plate_in_view_s", minimum=True,
                          names=rospy.get_param("~other_plate_followers", self.names))

    def check_ratio(self, param, key):
        """String stability: only a follower behind another follower has a ratio (the leader has no
        gap error), so nulls are skipped, but at least one follower must have one."""
        if self.threshold(param) is None:
            self.skipTest("%s not asked for" % param)
        have = [n for n in self.names if self.followers.get(n, {}).get(key) is not None]
        self.assertTrue(have, "no follower has %s (a convoy of one?)" % key)
        self.check_metric(param, key, names=have)

    def test_gap_ratio_l2(self):
        self.check_ratio("max_gap_error_ratio_l2", "gap_error_ratio_l2")

    def test_gap_ratio_peak(self):
        self.check_ratio("max_gap_error_ratio_peak", "gap_error_ratio_peak")

    def test_breadcrumbs(self):
        self.check_metric("min_breadcrumbs", "breadcrumbs_accepted", minimum=True)

    def test_final_gap(self):
        limit = self.threshold("final_gap_max_m")
        if limit is None:
            self.skipTest("final_gap_max_m not asked for")

        def check(name):
            gaps = [num(r, name + "_gap_error") for r in self.trace[-20:]]
            gaps = [g for g in gaps if math.isfinite(g)]
            self.assertTrue(gaps, "no gap error in the trace")
            gap = sum(gaps) / len(gaps)
            print("[closed loop] %s final gap error (mean of the last second) = %.4f m (limit |.| < %.3f)"
                  % (name, gap, limit))
            self.assertLess(abs(gap), limit, "follower at %.3f m from the follow distance at the end" % gap)
        self.each(check)

    # path memory on loss (issue 11; trace_metrics.loss_episodes)
    def episodes(self, name):
        return trace_metrics.loss_episodes(self.trace, name, rospy.get_param("~follow_distance_m", 1.0))

    def check_episodes(self, param, check_one, first_only):
        limit = self.threshold(param)
        if limit is None:
            self.skipTest("%s not asked for" % param)

        def check(name):
            eps = self.episodes(name)
            self.assertTrue(eps, "%s: the target was never lost: nothing to check" % name)
            for i, e in enumerate(eps[:1] if first_only else eps):
                print("[closed loop] %s loss %d: %s (%s %s)" % (name, i, json.dumps(e, sort_keys=True), param, limit))
                check_one(e, limit)
        self.each(check)

    def test_lost_episodes(self):
        limit = self.threshold("min_lost_episodes")
        if limit is None:
            self.skipTest("min_lost_episodes not asked for")
        self.each(lambda name: self.assertGreaterEqual(len(self.episodes(name)), limit,
                                                       "the target must be lost here (the scenario's point)"))

    def test_lost_deviation(self):
        self.check_episodes("max_lost_deviation_m", lambda e, lim: self.assertLess(
            e["max_deviation_m"], lim, "off the leader's path by %.3f m while lost" % e["max_deviation_m"]), True)

    def test_lost_no_extrapolation(self):
        self.check_episodes("min_behind_last_seen_m", lambda e, lim: self.assertGreaterEqual(
            e["behind_last_seen_m"], lim, "got within %.3f m of the last seen position" % e["behind_last_seen_m"]),
            True)

    def test_lost_stop(self):
        self.check_episodes("max_past_stop_m", lambda e, lim: self.assertLess(
            e["past_stop_m"], lim, "%.3f m past the stop point" % e["past_stop_m"]), True)

    def test_lost_resume(self):
        def one(e, lim):
            self.assertIsNotNone(e["t_back"], "never re-acquired after the loss at %.2f s" % e["t_lost"])
            self.assertIsNotNone(e["resume_s"], "re-acquired at %.2f s but never drove again" % e["t_back"])
            self.assertLess(e["resume_s"], lim)
        self.check_episodes("max_resume_s", one, False)

    def test_lost_resume_smooth(self):
        self.check_episodes("max_resume_dv_dt", lambda e, lim: self.assertLessEqual(
            e["max_dv_dt"], lim, "the command jumped: %.3f m/s^2 after re-acquisition" % e["max_dv_dt"]), False)

    def test_no_reverse(self):
        """~min_cmd_v_mps: the least speed any follower was commanded (a convoy never reverses, issue 16)."""
        limit = self.threshold("min_cmd_v_mps")
        if limit is None:
            self.skipTest("min_cmd_v_mps not asked for")

        def check(name):
            cmds = [num(r, name + "_cmd_v") for r in self.trace]
            cmds = [c for c in cmds if math.isfinite(c)]
            self.assertTrue(cmds, "no cmd_v in the trace")
            print("[closed loop] %s least commanded speed = %.4f m/s (limit >= %.4f)" % (name, min(cmds), limit))
            self.assertGreaterEqual(min(cmds), limit, "commanded %.4f m/s: reversing" % min(cmds))
        self.each(check)

    def test_no_creep(self):
        window = self.threshold("creep_window_s")
        limit = self.threshold("creep_max_m")
        if window is None or limit is None:
            self.skipTest("creep not asked for")
        t_end = num(self.trace[-1], "t")
        rows = [r for r in self.trace if num(r, "t") >= t_end - window]
        lx = [num(r, "leader_x") for r in rows]
        ly = [num(r, "leader_y") for r in rows]
        leader_moved = math.hypot(lx[-1] - lx[0], ly[-1] - ly[0])
        self.assertLess(leader_moved, 1e-3, "the leader must stand still in the creep window")

        def check(name):
            fx = [num(r, name + "_x") for r in rows]
            fy = [num(r, name + "_y") for r in rows]
            creep = max(math.hypot(x - fx[0], y - fy[0]) for x, y in zip(fx, fy))
            print("[closed loop] %s displacement over the last %.0f s (leader still) = %.4f m (limit %.3f)"
                  % (name, window, creep, limit))
            self.assertLess(creep, limit, "the follower crept %.3f m towards a stationary leader" % creep)
        self.each(check)


if __name__ == "__main__":
    rostest.rosrun("convoy", "closed_loop", ClosedLoop, sys.argv)
