#!/usr/bin/env python3
"""rostest of faults injected into a RUNNING closed loop (issue 14; faults.test, docs/robustness.md).

The lock-step world runs one follower behind a moving leader; mid-run:
  (a) the camera goes silent (vehicle_sim's fault_camera_silent_*: no image, no camera_info),
  (b) absurd desired states for a while (this node relays the planner's desired_state to the
      controller's input ~ns/fault/desired_state and replaces them: x = 1e6 m, speed 50 m/s,
      path angle 3 rad, as issue 14 measured),
  (c) odometry stamped 30 s in the past (vehicle_sim's fault_odom_old_*),
  (d) invalid reconfigures (planner follow_distance_m -1, controller k_x NaN), sent by this node.
Every assertion is on sim time, from the recorder's trace.csv (20 rows per sim s), the diagnostics
and the log messages, which this node records while the run goes; the generic closed-loop checks
(contacts, final gap) are check_closed_loop.py's, inherited.

Parameters (sim s): ~camera_silent_from_s, ~camera_silent_to_s, ~absurd_from_s, ~absurd_to_s,
~odom_old_from_s, ~odom_old_to_s, ~reconfigure_at_s; ~camera_timeout_s (the controller's, 0.3),
~watchdog_lag_s (how late after it the zero may be seen: one 30 Hz watchdog tick, one 20 Hz trace
row and the timer's scheduling), ~max_accel_mps2 (the controller's braking, 0.3), ~resume_s (back to
running after each fault), ~recover_s / ~recover_gap_m (the gap error within this, this long after
each fault ended, and until the next one), ~follower (follower0). Every measured value is printed.
"""
import math
import os
import sys
import threading
import time
import unittest

import rospy
import rostest
from convoy_msgs.msg import DesiredState
from diagnostic_msgs.msg import DiagnosticArray
from rosgraph_msgs.msg import Log

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_closed_loop import ClosedLoop  # noqa: E402  (the generic checker: its thresholds apply too)
from trace_metrics import num  # noqa: E402

# convoy_msgs/ControllerState STATUS_*
RUNNING, STOPPED_STALE, STOPPED_INVALID, STOPPED_CAMERA = 0, 1, 4, 5


class Injector(object):
    """Relays the planner's desired states to the controller, replacing those of the absurd window;
    sends the invalid reconfigures at their sim time; records diagnostics and log messages."""

    def __init__(self, ns, absurd, reconfigure_at_s):
        self.ns = ns
        self.absurd = absurd
        self.reconfigure_at_s = reconfigure_at_s
        self.lock = threading.Lock()
        self.injected = 0
        self.diagnostics = []  # (sim s, status name, level, message, {key: value})
        self.logs = []         # (sim s, node, level, message)
        self.reconfigure = {}  # what each server answered
        self.pub = rospy.Publisher(ns + "/fault/desired_state", DesiredState, queue_size=100)
        self.sub = rospy.Subscriber(ns + "/desired_state", DesiredState, self.relay, queue_size=100, tcp_nodelay=True)
        rospy.Subscriber("/diagnostics", DiagnosticArray, self.diag, queue_size=100)
        rospy.Subscriber("/rosout", Log, self.log, queue_size=1000)
        threading.Thread(target=self.send_reconfigures, daemon=True).start()
        # last, once the relay is connected on both sides (a frame's desired state lost before that would
        # stall the lock-step world): the world starts the clock once this gate has its subscriber
        deadline = time.time() + 300.0
        while not rospy.is_shutdown() and time.time() < deadline and not (
                self.sub.get_num_connections() > 0 and self.pub.get_num_connections() > 0):
            time.sleep(0.05)
        self.gate = rospy.Subscriber("/faults/start_gate", DesiredState, lambda m: None)

    def relay(self, msg):
        t = msg.header.stamp.to_sec()
        if self.absurd[0] <= t < self.absurd[1]:
            msg.x, msg.speed, msg.path_angle = 1e6, 50.0, 3.0
            with self.lock:
                self.injected += 1
        self.pub.publish(msg)

    def diag(self, msg):
        t = msg.header.stamp.to_sec()
        with self.lock:
            for s in msg.status:
                if self.ns.strip("/") in s.name or self.ns.strip("/") in s.hardware_id:
                    self.diagnostics.append((t, s.name, s.level, s.message, {kv.key: kv.value for kv in s.values}))

    def log(self, msg):
        if msg.level >= Log.WARN:
            with self.lock:
                self.logs.append((msg.header.stamp.to_sec(), msg.name, msg.level, msg.msg))

    def send_reconfigures(self):
        import dynamic_reconfigure.client
        while not rospy.is_shutdown() and rospy.get_time() < self.reconfigure_at_s:
            time.sleep(0.02)
        if rospy.is_shutdown():
            return
        for server, key, value in ((self.ns + "/planner", "follow_distance_m", -1.0),
                                   (self.ns + "/controller", "k_x", float("nan"))):
            try:
                client = dynamic_reconfigure.client.Client(server, timeout=60.0)
                before = client.get_configuration(timeout=60.0)[key]
                t = rospy.get_time()
                answer = client.update_configuration({key: value})[key]
                after = client.get_configuration(timeout=60.0)[key]
                result = {"t": t, "sent": value, "before": before, "answer": answer, "after": after}
            except Exception as e:  # noqa: BLE001 (reported by the test)
                result = {"error": "%s: %s" % (type(e).__name__, e)}
            print("[faults] reconfigure %s %s = %s: %s" % (server, key, value, result))
            sys.stdout.flush()
            with self.lock:
                self.reconfigure[server + "/" + key] = result


class Faults(ClosedLoop):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("check_closed_loop")  # the same name as ClosedLoop's, which then finds it done
        p = lambda k, d=None: rospy.get_param("~" + k, d)  # noqa: E731
        cls.f = p("follower", "follower0")
        cls.silent = (p("camera_silent_from_s"), p("camera_silent_to_s"))
        cls.absurd = (p("absurd_from_s"), p("absurd_to_s"))
        cls.odom_old = (p("odom_old_from_s"), p("odom_old_to_s"))
        cls.reconfigure_at = p("reconfigure_at_s")
        cls.camera_timeout = p("camera_timeout_s", 0.3)
        cls.lag = p("watchdog_lag_s", 0.15)
        cls.accel = p("max_accel_mps2", 0.3)
        cls.resume_s = p("resume_s", 1.0)
        cls.recover_s = p("recover_s", 10.0)
        cls.recover_gap = p("recover_gap_m", 0.1)
        cls.injector = Injector("/" + cls.f, cls.absurd, cls.reconfigure_at)
        ClosedLoop.setUpClass()  # waits for the run's metrics.json, loads it and trace.csv
        cls.names = [cls.f]
        cls.rows = [(num(r, "t"), r) for r in cls.trace]

    # --- helpers ---
    def col(self, r, c):
        return num(r, self.f + "_" + c)

    def window(self, a, b):
        return [(t, r) for t, r in self.rows if a <= t < b]

    def speed_before(self, t0):
        before = [abs(self.col(r, "cmd_v")) for t, r in self.window(t0 - 0.5, t0)]
        return max(before) if before else 0.0

    def check_resumes(self, what, t_end, t_next):
        """Back to RUNNING within resume_s of the fault's end; the gap error within recover_gap_m
        from recover_s after it until the next fault (or the end)."""
        back = [t for t, r in self.window(t_end, t_end + 30.0) if self.col(r, "ctrl_status") == RUNNING]
        self.assertTrue(back, "%s: never running again after %.2f s" % (what, t_end))
        print("[faults] %s: running again %.2f s after the fault ended (limit %.2f)" % (what, back[0] - t_end,
                                                                                    self.resume_s))
        self.assertLess(back[0] - t_end, self.resume_s, "%s: running again only at %.2f s" % (what, back[0]))
        worst_t, worst = None, 0.0
        peak = max(abs(self.col(r, "gap_error")) for t, r in self.window(t_end, t_end + self.recover_s))
        for t, r in self.window(t_end + self.recover_s, t_next):
            g = self.col(r, "gap_error")
            if math.isfinite(g) and abs(g) >= worst:
                worst_t, worst = t, abs(g)
        print("[faults] %s: gap error up to %.3f m in the %.0f s after the fault, then at most %.3f m (at %s s; "
              "limit %.3f)" % (what, peak, self.recover_s, worst, worst_t, self.recover_gap))
        self.assertLess(worst, self.recover_gap, "%s: gap error %.3f m at %.2f s" % (what, worst, worst_t or -1))

    def diagnostics_in(self, a, b):
        with self.injector.lock:
            return [d for d in self.injector.diagnostics if a <= d[0] <= b and "controller" in d[1]]

    def logs_in(self, a, b, text):
        with self.injector.lock:
            return [m for m in self.injector.logs if a <= m[0] <= b and text in m[3]]

    def check_stops(self, what, a, b, statuses, zero_after_s):
        """Inside [a, b): the command never grows (no acting on the fault), is zero from a + zero_after_s
        on, and the status is one of statuses from a + lag on."""
        rows = self.window(a, b)
        self.assertTrue(rows, "%s: no trace rows in [%.2f, %.2f)" % (what, a, b))
        prev = self.speed_before(a)
        v0 = prev
        for t, r in rows:
            v, w = abs(self.col(r, "cmd_v")), abs(self.col(r, "cmd_omega"))
            self.assertLessEqual(v, prev + 1e-6, "%s: the command grew to %.4f m/s at %.2f s" % (what, v, t))
            prev = v
            if t >= a + zero_after_s:
                self.assertLess(v + w, 1e-6, "%s: command (%.4f m/s, %.4f rad/s) at %.2f s, %.2f s into the fault"
                                % (what, v, w, t, t - a))
        stopped = [t for t, r in rows if self.col(r, "ctrl_status") in statuses]
        first_zero = next((t for t, r in rows if abs(self.col(r, "cmd_v")) + abs(self.col(r, "cmd_omega")) < 1e-6),
                          None)
        print("[faults] %s: speed before %.3f m/s; status %s first at %s s (%.3f s in); zero command from %s s "
              "(%.3f s in; limit %.3f)" % (what, v0, statuses, stopped[0] if stopped else None,
                                          (stopped[0] - a) if stopped else math.nan, first_zero,
                                          (first_zero - a) if first_zero is not None else math.nan, zero_after_s))
        self.assertTrue(stopped, "%s: never in status %s" % (what, statuses))
        late = [t for t, r in rows if t >= stopped[0] and self.col(r, "ctrl_status") not in statuses]
        self.assertFalse(late, "%s: left status %s at %s s while the fault lasted" % (what, statuses, late[:3]))
        return v0

    # --- (a) the camera goes silent ---
    def test_camera_silent(self):
        a, b = self.silent
        # the controller's watchdog: zero within its camera timeout (plus the lag of a timer tick and a row)
        self.check_stops("camera silent", a, b, (STOPPED_CAMERA,), self.camera_timeout + self.lag)
        errors = [d for d in self.diagnostics_in(a, b + 1.0) if d[2] == 2 and "snake_state" in d[3]]
        print("[faults] camera silent: ERROR diagnostics: %s" % [(round(d[0], 2), d[3]) for d in errors[:2]])
        self.assertTrue(errors, "camera silent: no ERROR diagnostic naming snake_state")
        self.check_resumes("camera silent", b, self.absurd[0])

    # --- (b) absurd desired states ---
    def test_absurd_desired_state(self):
        a, b = self.absurd
        with self.injector.lock:
            injected = self.injector.injected
        print("[faults] absurd desired states injected: %d" % injected)
        self.assertGreater(injected, 20, "the relay replaced too few desired states")
        v0 = self.check_stops("absurd desired state", a, b, (STOPPED_INVALID,), v0_brake(self, a) + self.lag)
        self.assertGreater(v0, 0.05, "the follower must be driving when the fault comes (else nothing is tested)")
        refused = [float(d[4].get("desired states refused (implausible)", "0")) for d in self.diagnostics_in(b, b + 2.0)]
        before = [float(d[4].get("desired states refused (implausible)", "0")) for d in self.diagnostics_in(0, a)]
        last = [d[4].get("last refusal") for d in self.diagnostics_in(a, b + 2.0)]
        print("[faults] absurd desired state: refused (implausible) %s -> %s; last refusal %s"
              % (before[-1:] or [0], refused[-1:], last[-1:]))
        self.assertTrue(refused and refused[-1] >= (before[-1] if before else 0) + injected // 2,
                        "absurd desired state: the refusals are not counted in the diagnostics")
        self.assertTrue(any(x and x.startswith("desired_state:") for x in last), "no last refusal naming desired_state")
        self.check_resumes("absurd desired state", b, self.odom_old[0])

    # --- (c) odometry 30 s old ---
    def test_old_odometry(self):
        a, b = self.odom_old
        v0 = self.check_stops("old odometry", a, b, (STOPPED_STALE, STOPPED_INVALID), v0_brake(self, a) + self.lag)
        self.assertGreater(v0, 0.05, "the follower must be driving when the fault comes")
        warned = [d for d in self.diagnostics_in(a, b + 1.0) if d[2] >= 1]
        print("[faults] old odometry: WARN diagnostics: %s" % [(round(d[0], 2), d[3]) for d in warned[:2]])
        self.assertTrue(warned, "old odometry: no WARN diagnostic")
        self.check_resumes("old odometry", b, self.reconfigure_at)

    # --- (d) invalid reconfigure ---
    def test_invalid_reconfigure(self):
        t0 = self.reconfigure_at
        with self.injector.lock:
            results = dict(self.injector.reconfigure)
        for key in ("/%s/planner/follow_distance_m" % self.f, "/%s/controller/k_x" % self.f):
            self.assertIn(key, results, "the reconfigure of %s was not sent" % key)
            r = results[key]
            self.assertNotIn("error", r, "%s: %s" % (key, r.get("error")))
            print("[faults] reconfigure %s: %s" % (key, r))
            self.assertEqual(r["answer"], r["before"], "%s: the server answered %s, not the last valid %s"
                             % (key, r["answer"], r["before"]))
            self.assertEqual(r["after"], r["before"], "%s: the server kept %s" % (key, r["after"]))
        refused = self.logs_in(t0 - 1.0, t0 + 30.0, "reconfigure refused")
        print("[faults] reconfigure: ERROR messages %s" % [m[3][:100] for m in refused])
        self.assertTrue(any("follow_distance_m" in m[3] for m in refused), "no ERROR naming follow_distance_m")
        self.assertTrue(any("k_x" in m[3] for m in refused), "no ERROR naming k_x")
        # the follower keeps following as before: running, the gap error within the bound
        t_sent = min(r["t"] for r in results.values())
        rows = self.window(t_sent, t_sent + 10.0)
        self.assertTrue(rows)
        not_running = [t for t, r in rows if self.col(r, "ctrl_status") != RUNNING]
        worst = max(abs(self.col(r, "gap_error")) for t, r in rows)
        print("[faults] reconfigure: in the 10 s after it: not running at %d rows, gap error at most %.3f m"
              % (len(not_running), worst))
        self.assertFalse(not_running, "stopped after an invalid reconfigure at %s" % not_running[:3])
        self.assertLess(worst, self.recover_gap)


def v0_brake(test, a):
    """Time the controller's braking needs from the speed commanded before a (max_accel_mps2)."""
    return test.speed_before(a) / test.accel


if __name__ == "__main__":
    rostest.rosrun("convoy", "faults", Faults, sys.argv)
