#!/usr/bin/env python3
"""Unit test of tools/braking_limit.py (issue 16's braking-physics limit of a stop) against the
stopping-distance algebra: where the follower is faster throughout, the closest approach is where
both stand: e0 + v_L^2 / (2 b_L) - v_F tau - v_F^2 / (2 a_F)."""
import math
import os
import sys
import unittest

sys.path.insert(0, os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")))
from braking_limit import closest_approach  # noqa: E402


def both_stand(e0, vf, vl, af, bl, tau):
    return e0 + (0.0 if math.isinf(bl) else vl * vl / (2.0 * bl)) - vf * tau - vf * vf / (2.0 * af)


class BrakingLimit(unittest.TestCase):
    def test_issue_case_is_the_stopping_distance_algebra(self):
        # the issue's stop while catching up: follower 0.41 m/s, leader 0.30 braking at 0.25, gap +7 cm
        got = closest_approach(0.07, 0.41, 0.30, 0.3, 0.25, 0.1)
        self.assertAlmostEqual(got, both_stand(0.07, 0.41, 0.30, 0.3, 0.25, 0.1), places=12)
        self.assertAlmostEqual(got, -0.0712, places=3)  # "about 6 cm" in the issue (-7.1 cm)

    def test_dead_stop(self):
        got = closest_approach(0.0, 0.3, 0.3, 0.3, float("inf"), 0.1)
        self.assertAlmostEqual(got, -(0.03 + 0.15), places=12)

    def test_equal_speeds_gentle_braking_leader(self):
        # same speed, the leader brakes more gently than the follower can: the follower is faster only
        # until its braking catches up with the leader's (t = 0.6 s: 0.5 - 0.3 (t - 0.1) = 0.5 - 0.25 t),
        # the gap then grows back: leader 0.255 m, follower 0.05 + 0.25 - 0.0375 = 0.2625 m
        got = closest_approach(0.0, 0.5, 0.5, 0.3, 0.25, 0.1)
        self.assertAlmostEqual(got, -0.0075, places=12)

    def test_minimum_before_both_stand(self):
        # a slow follower behind a leader that brakes gently: the gap shrinks only while the follower is
        # faster; afterwards it grows back, so the minimum is at the crossing, not at the end
        e0, vf, vl, af, bl, tau = 0.0, 0.5, 0.3, 3.0, 0.05, 0.1
        got = closest_approach(e0, vf, vl, af, bl, tau)
        t_cross = (vf + af * tau - vl) / (af - bl)
        d_l = vl * t_cross - 0.5 * bl * t_cross ** 2
        d_f = vf * tau + vf * (t_cross - tau) - 0.5 * af * (t_cross - tau) ** 2
        self.assertAlmostEqual(got, e0 + d_l - d_f, places=12)
        self.assertLess(got, both_stand(e0, vf, vl, af, bl, tau) + 1.0)

    def test_a_slower_follower_never_closes_in(self):
        self.assertEqual(closest_approach(0.05, 0.1, 0.5, 0.3, 0.25, 0.1), 0.05)

    def test_bad_input_is_refused(self):
        for args in ((0.0, 0.3, 0.3, 0.0, 0.25, 0.1), (0.0, 0.3, 0.3, 0.3, -1.0, 0.1), (0.0, -0.1, 0.3, 0.3, 0.25, 0.1),
                     (0.0, 0.3, 0.3, 0.3, 0.25, -0.1), (0.0, 0.3, 0.3, float("nan"), 0.25, 0.1)):
            with self.assertRaises(ValueError, msg=str(args)):
                closest_approach(*args)


if __name__ == "__main__":
    import rostest
    rostest.rosrun("convoy_tools", "braking_limit", BrakingLimit)
