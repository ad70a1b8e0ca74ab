#!/usr/bin/env python3
"""The leader's open-loop path driver: its schedule (leader_path_core, ROS-free) and the node
(leader_path.py, started by leader_path.test), whose commands this test integrates."""
import math
import os
import sys
import threading
import unittest

import rospkg
import rospy
import rostest
from geometry_msgs.msg import Twist

sys.path.insert(0, os.path.join(rospkg.RosPack().get_path("convoy"), "scripts"))
import leader_path_core as core  # noqa: E402

TOL = 1e-9


class LeaderPath(unittest.TestCase):
    # --- the schedule (ROS-free) ---
    def test_segments(self):
        s = core.schedule([{"straight": 1.0, "speed": 0.25}, {"arc": math.pi / 2, "radius": 2.0, "speed": 0.5},
                           {"stop": 3}, {"straight": -0.5, "speed": 0.1}, {"arc": -1.0, "radius": 1.0, "speed": 0.2}])
        expected = [(4.0, 0.25, 0.0), (math.pi * 2.0 / 2 / 0.5, 0.5, 0.25), (3.0, 0.0, 0.0), (5.0, -0.1, 0.0),
                    (5.0, 0.2, -0.2)]
        self.assertEqual(len(s), len(expected))
        for got, want in zip(s, expected):
            for g, w in zip(got, want):
                self.assertAlmostEqual(g, w, delta=TOL, msg="segment %s, expected %s" % (got, want))

    def test_command_at(self):
        s = core.schedule([{"straight": 1.0, "speed": 0.5}, {"stop": 1.0}, {"arc": 1.0, "radius": 1.0, "speed": 1.0}])
        self.assertEqual(core.command_at(s, -0.1), (0.0, 0.0, False))
        self.assertEqual(core.command_at(s, 0.0), (0.5, 0.0, False))
        self.assertEqual(core.command_at(s, 1.999), (0.5, 0.0, False))
        self.assertEqual(core.command_at(s, 2.5), (0.0, 0.0, False))
        self.assertEqual(core.command_at(s, 3.5), (1.0, 1.0, False))
        self.assertEqual(core.command_at(s, 4.0), (0.0, 0.0, True))
        self.assertAlmostEqual(core.duration(s), 4.0, delta=TOL)

    def test_slew(self):
        self.assertEqual(core.slew(0.0, 0.3, 0.0125), 0.0125)
        self.assertEqual(core.slew(0.3, 0.0, 0.0125), 0.3 - 0.0125)
        self.assertEqual(core.slew(0.1, 0.105, 0.0125), 0.105)
        self.assertEqual(core.slew(0.1, -0.2, 0.0), -0.2, "max_step 0: at once")

    def test_errors_name_the_segment(self):
        cases = [([{"straight": 1.0}], "path[0].speed: required"),
                 ([{"stop": 1}, {"arc": 1.0, "radius": -1, "speed": 1}], "path[1].radius: must be > 0, got -1"),
                 ([{"straight": 0, "speed": 1}], "path[0].straight: must be != 0"),
                 ([{"straight": 1, "arc": 1, "speed": 1}], "path[0]: must have exactly one of straight, arc, stop"),
                 ([{"stop": 1, "speed": 2}], "path[0].speed: unknown key for a stop segment"),
                 ([{"straight": float("nan"), "speed": 1}], "path[0].straight: must be a finite number"),
                 ([{"stop": True}], "path[0].stop: must be a finite number"),
                 ({"straight": 1}, "path: must be a list")]
        for path, msg in cases:
            with self.assertRaises(core.PathError) as ctx:
                core.schedule(path)
            self.assertIn(msg, str(ctx.exception), "path %r" % (path,))

    # --- the node ---
    def test_integrated_commands_reach_the_end_of_the_path(self):
        """leader_path.test's node drives [straight 0.3 m at 0.3 m/s, arc pi/2 on r = 0.5 m at 0.5 m/s]
        after a 1 s delay: its commands integrated as a unicycle end near the path's end pose."""
        lock = threading.Lock()
        state = {"x": 0.0, "y": 0.0, "th": 0.0, "last": None, "moved": False, "zeros_after": 0}

        def cb(msg):
            now = rospy.get_time()
            with lock:
                if state["last"] is not None:
                    dt = now - state["last"][0]
                    v, w = state["last"][1], state["last"][2]
                    state["x"] += v * dt * math.cos(state["th"])
                    state["y"] += v * dt * math.sin(state["th"])
                    state["th"] += w * dt
                state["last"] = (now, msg.linear.x, msg.angular.z)
                if msg.linear.x != 0.0:
                    state["moved"] = True
                elif state["moved"]:
                    state["zeros_after"] += 1

        rospy.init_node("test_leader_path")
        rospy.Subscriber("/leader/cmd_vel", Twist, cb, queue_size=100)
        deadline = rospy.get_time() + 30.0
        while not rospy.is_shutdown() and rospy.get_time() < deadline:
            with lock:
                if state["zeros_after"] >= 10:
                    break
            rospy.sleep(0.05)
        with lock:
            self.assertTrue(state["moved"], "the node never commanded a speed")
            self.assertGreaterEqual(state["zeros_after"], 10, "the node did not hold zero after the path")
            # end of the path: (0.3 + r, r), heading pi/2; one 20 Hz command period of timing error
            # on each segment boundary is at most 0.05 s * 0.5 m/s = 2.5 cm
            tol = 0.04
            self.assertAlmostEqual(state["x"], 0.8, delta=tol, msg="x %.3f, expected 0.8" % state["x"])
            self.assertAlmostEqual(state["y"], 0.5, delta=tol, msg="y %.3f, expected 0.5" % state["y"])
            self.assertAlmostEqual(state["th"], math.pi / 2, delta=0.1, msg="heading %.3f" % state["th"])


if __name__ == "__main__":
    rostest.rosrun("convoy", "leader_path", LeaderPath, sys.argv)
