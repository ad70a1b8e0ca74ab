#!/usr/bin/env python3
"""Script test of `./convoy calibrate --noise` (tools/calibrate.py, docs/sensing.md).

- Bags of breadcrumbs with a known Gaussian noise (fixed seed): the written sigma and
  uniqueness_radius_m (3 sigma) match the noise; a follower that drives while the target stands
  (body-frame crumbs move, odom ones do not) is not noise; invalid crumbs are skipped; too few
  crumbs, a missing bag and a moving target are clear errors.
- A short simulated recording (the standing target of fixed_target.yaml, the simulated camera, the
  tracker, the interface): thesis_hardware's sigma is the noise `./convoy bench sensing` measures
  for that camera (1.71 cm, seeds 1.56-1.89 cm over 60 s), the clean camera's < 0.2 cm.
"""
import math
import os
import random
import re
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
TOOL = os.path.normpath(os.path.join(HERE, "..", "calibrate.py"))
SCENARIO = os.path.normpath(os.path.join(HERE, "..", "..", "scenarios", "fixed_target.yaml"))
# the std of n normal samples is within +-3 of its standard error 1/sqrt(2 n) of the truth
N_CRUMBS = 120
REL_TOL = 3.0 / math.sqrt(2.0 * N_CRUMBS)  # 0.19
# thesis_hardware's standing-target sigma (./convoy bench sensing: 1.71 cm mean, 1.56-1.89 cm per seed over
# 60 s); a 30 s recording has half the crumbs, so its std is within +-40 % of that
THESIS_HARDWARE_SIGMA_M = 0.0171
SIM_REL_TOL = 0.4
CLEAN_MAX_SIGMA_M = 0.002   # the clean camera: 0.03 cm in the bench


def write_bag(path, crumbs, odom, ns="follower0", invalid_every=0):
    """crumbs [(t, x, y)] body frame, odom [(t, x, y, yaw)]."""
    import rosbag
    import rospy
    from convoy_msgs.msg import Breadcrumb
    from nav_msgs.msg import Odometry
    with rosbag.Bag(path, "w") as bag:
        for i, (t, x, y) in enumerate(crumbs):
            m = Breadcrumb()
            m.header.stamp = rospy.Time.from_sec(t)
            m.header.frame_id = ns + "/base_link"
            m.valid = not (invalid_every and i % invalid_every == 0)
            m.position.x, m.position.y = (x, y) if m.valid else (float("nan"), float("nan"))
            bag.write("/%s/breadcrumb" % ns, m, m.header.stamp)
        for t, x, y, yaw in odom:
            o = Odometry()
            o.header.stamp = rospy.Time.from_sec(t)
            o.pose.pose.position.x, o.pose.pose.position.y = x, y
            o.pose.pose.orientation.z, o.pose.pose.orientation.w = math.sin(yaw / 2.0), math.cos(yaw / 2.0)
            bag.write("/%s/odom" % ns, o, o.header.stamp)


def run_tool(*args, timeout=900):
    return subprocess.run(["/usr/bin/python3", TOOL, "--noise"] + list(args), capture_output=True, text=True,
                          timeout=timeout)


def read_yaml(path):
    import yaml
    with open(path) as f:
        return yaml.safe_load(f)


class CalibrateNoiseBag(unittest.TestCase):  # (run as CalibrateNoiseTest)
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="test_calibrate_noise_")
        self.rng = random.Random(12)

    def calibrate(self, crumbs, odom, **kw):
        bag = os.path.join(self.dir, "rec.bag")
        out = os.path.join(self.dir, "noise.yaml")
        write_bag(bag, crumbs, odom, **kw)
        r = run_tool("--bag", bag, "--out", out)
        self.assertEqual(r.returncode, 0, "calibrate --noise failed: %s %s" % (r.stdout, r.stderr))
        return read_yaml(out), r.stdout

    def test_standing_follower_sigma_is_the_noise(self):
        sx, sy = 0.006, 0.016
        truth = math.hypot(sx, sy)
        crumbs = [(10.0 + i, 1.5 + self.rng.gauss(0, sx), self.rng.gauss(0, sy)) for i in range(N_CRUMBS)]
        odom = [(10.0 + 0.1 * k, 0.0, 0.0, 0.0) for k in range(10 * N_CRUMBS)]
        y, out = self.calibrate(crumbs, odom)
        self.assertLess(abs(y["breadcrumb_sigma_m"] - truth), REL_TOL * truth,
                        "sigma %.4f m, the noise is %.4f m" % (y["breadcrumb_sigma_m"], truth))
        self.assertAlmostEqual(y["uniqueness_radius_m"], 3.0 * y["breadcrumb_sigma_m"], delta=1e-4)
        self.assertIn("breadcrumb sigma", out)

    def test_driving_follower_is_not_noise_and_invalid_crumbs_are_skipped(self):
        # the follower drives a quarter circle while the target stands at (3, 1) in odom; its crumbs move by
        # metres in the body frame, in odom only by the noise
        s = 0.01
        crumbs, odom = [], []
        for k in range(10 * N_CRUMBS):
            t = 10.0 + 0.1 * k
            yaw = 0.5 * math.pi * k / (10 * N_CRUMBS)
            odom.append((t, 0.8 * math.sin(yaw), 0.8 * (1 - math.cos(yaw)), yaw))
        for i in range(N_CRUMBS):
            t, ox, oy, oyaw = odom[10 * i]
            gx, gy = 3.0 + self.rng.gauss(0, s), 1.0 + self.rng.gauss(0, s)
            c, sn = math.cos(oyaw), math.sin(oyaw)
            crumbs.append((t, c * (gx - ox) + sn * (gy - oy), -sn * (gx - ox) + c * (gy - oy)))
        y, out = self.calibrate(crumbs, odom, invalid_every=7)
        truth = math.sqrt(2.0) * s
        self.assertLess(abs(y["breadcrumb_sigma_m"] - truth), REL_TOL * truth,
                        "sigma %.4f m, the noise is %.4f m (the follower's motion counted?)" % (y["breadcrumb_sigma_m"], truth))
        self.assertRegex(out, r"\(%d invalid\)" % len(range(0, N_CRUMBS, 7)))

    def test_bad_input_is_a_clear_error(self):
        bag = os.path.join(self.dir, "few.bag")
        write_bag(bag, [(float(i), 1.5, 0.0) for i in range(5)], [])
        r = run_tool("--bag", bag, "--out", os.path.join(self.dir, "x.yaml"))
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("5 valid breadcrumbs", r.stderr)
        r = run_tool("--bag", os.path.join(self.dir, "missing.bag"), "--out", os.path.join(self.dir, "x.yaml"))
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("cannot read the bag", r.stderr)
        # a target carried away: metres of scatter, not a noise
        write_bag(bag, [(float(i), 1.5 + 0.5 * i, 0.0) for i in range(40)], [])
        r = run_tool("--bag", bag, "--out", os.path.join(self.dir, "x.yaml"))
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("outside the planner's", r.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.dir, "x.yaml")))


class CalibrateNoiseSimulated(unittest.TestCase):
    def measure(self, realism):
        d = tempfile.mkdtemp(prefix="test_calibrate_noise_sim_")
        out = os.path.join(d, "noise.yaml")
        r = run_tool("--scenario", SCENARIO, "--realism", realism, "--seconds", "30", "--seed", "1", "--out", out)
        self.assertEqual(r.returncode, 0, "calibrate --noise --scenario failed: %s %s" % (r.stdout, r.stderr))
        y = read_yaml(out)
        m = re.search(r"(\d+) valid breadcrumbs", open(out).read())
        self.assertGreaterEqual(int(m.group(1)), 25, "a 30 s recording at 1 crumb/s")
        return y["breadcrumb_sigma_m"]

    def test_thesis_hardware_sigma_is_the_benchs(self):
        sigma = self.measure("thesis_hardware")
        self.assertLess(abs(sigma - THESIS_HARDWARE_SIGMA_M), SIM_REL_TOL * THESIS_HARDWARE_SIGMA_M,
                        "sigma %.4f m, ./convoy bench sensing measures %.4f m for this camera" % (sigma, THESIS_HARDWARE_SIGMA_M))

    def test_clean_camera_sigma_is_small(self):
        sigma = self.measure("clean")
        self.assertLess(sigma, CLEAN_MAX_SIGMA_M, "the clean camera's sigma %.5f m" % sigma)


class CalibrateNoiseTest(CalibrateNoiseBag, CalibrateNoiseSimulated):
    """Both in one rostest."""


if __name__ == "__main__":
    import rostest
    rostest.rosrun("convoy_tools", "calibrate_noise", CalibrateNoiseTest, sys.argv)
