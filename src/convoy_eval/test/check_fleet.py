#!/usr/bin/env python3
"""A fleet of three brought up by `convoy fleet` (tools/fleet.py) on machines addressed as localhost
(fleet_sim_3.yaml: the simulated world, the leader driven by leader_path.py on its machine,
follower0 following the leader and follower1 following follower0, each on its own machine):

1. the launch file it writes has one <machine> per robot and puts every node of a robot on it;
2. the running fleet: the leader drives its path, each follower's camera sees the vehicle it
   follows (breadcrumbs), and each ends up behind that vehicle at about its follow distance.

The fleet runs on its own master on a free port (this test's rostest master is not used)."""
import math
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
import unittest

import rospkg

TOOLS = rospkg.RosPack().get_path("convoy_tools")  # tools/ (devel) or share/convoy_tools (install)
sys.path.insert(0, TOOLS)
from run_scenario import free_port  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
FLEET = os.path.join(HERE, "fleet_sim_3.yaml")
ROBOTS = {"follower0": ("127.0.0.1", "leader"), "follower1": ("127.0.0.2", "follower0")}
END_SIM_S = 32.0      # the leader's path ends at ~6 + 3 + 13.75 = 22.75 s of sim time; then 9 s to settle
WALL_LIMIT_S = 300.0  # free-running at real time; a loaded machine slows the world down


class Fleet(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="convoy_fleet_test_")
        cls.launch = os.path.join(cls.tmp, "fleet.launch")
        cls.dry = subprocess.run(["/usr/bin/python3", os.path.join(TOOLS, "fleet.py"), FLEET, "--dry-run",
                                  "--out", cls.launch], capture_output=True, text=True, timeout=60)
        cls.states, cls.crumbs, cls.params = [], {n: 0 for n in ROBOTS}, {}
        cls.run_fleet()

    @classmethod
    def run_fleet(cls):
        port = free_port()
        home = os.path.join(cls.tmp, "ros_home")
        os.makedirs(os.path.join(home, "log"))
        env = dict(os.environ, ROS_MASTER_URI="http://127.0.0.1:%d" % port, ROS_IP="127.0.0.1", ROS_HOME=home,
                   ROS_LOG_DIR=os.path.join(home, "log"))
        log = open(os.path.join(cls.tmp, "fleet.log"), "w")
        proc = subprocess.Popen(["/usr/bin/python3", os.path.join(TOOLS, "fleet.py"), FLEET, "--port", str(port),
                                 "--out", os.path.join(cls.tmp, "run.launch")],
                                env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
        try:
            os.environ.update(ROS_MASTER_URI=env["ROS_MASTER_URI"], ROS_IP="127.0.0.1")
            import rospy
            from convoy_msgs.msg import Breadcrumb
            from convoy_sim.msg import WorldState
            lock = threading.Lock()

            def on_state(msg):
                with lock:
                    cls.states.append((msg.header.stamp.to_sec(), {v.name: (v.truth.x, v.truth.y) for v in msg.vehicles}))

            def on_crumb(name):
                def cb(msg):
                    if msg.valid:
                        with lock:
                            cls.crumbs[name] += 1
                return cb

            start = time.monotonic()
            # the fleet's master is roslaunch's: rospy registers once it is up
            rospy.init_node("check_fleet", anonymous=True, disable_signals=True)
            rospy.Subscriber("/world/state", WorldState, on_state, queue_size=50)
            for n in ROBOTS:
                rospy.Subscriber("/%s/breadcrumb" % n, Breadcrumb, on_crumb(n), queue_size=50)
            while time.monotonic() - start < WALL_LIMIT_S and proc.poll() is None:
                with lock:
                    t = cls.states[-1][0] if cls.states else 0.0
                if t >= END_SIM_S:
                    break
                time.sleep(0.5)
            cls.wall_s = time.monotonic() - start
            for n in ROBOTS:
                cls.params[n] = rospy.get_param("/%s/vehicle_sim/target" % n, None)
        finally:
            cls.exit_before_stop = proc.poll()
            if proc.poll() is None:
                os.killpg(proc.pid, signal.SIGINT)
                try:
                    proc.wait(timeout=30)
                except subprocess.TimeoutExpired:
                    os.killpg(proc.pid, signal.SIGKILL)
                    proc.wait()
            log.close()

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def log_tail(self):
        with open(os.path.join(self.tmp, "fleet.log")) as f:
            return "".join(f.readlines()[-30:])

    def test_launch_file_puts_every_robots_nodes_on_its_machine(self):
        self.assertEqual(self.dry.returncode, 0, self.dry.stderr)
        from roslaunch.config import ROSLaunchConfig
        from roslaunch.xmlloader import XmlLoader
        config = ROSLaunchConfig()
        XmlLoader().load(self.launch, config, verbose=False)
        hosts = {name: m.address for name, m in config.machines.items()}
        print("machines: %s" % hosts)
        self.assertEqual(hosts.get("leader"), "localhost")
        for n, (host, _) in ROBOTS.items():
            self.assertEqual(hosts.get(n), host)
            nodes = [x for x in config.nodes if x.namespace.startswith("/%s/" % n)]
            self.assertGreaterEqual(len(nodes), 6, "%s: manager, vehicle_sim, tracker, interface, planner, controller" % n)
            self.assertEqual({x.machine_name for x in nodes}, {n}, [(x.name, x.machine_name) for x in nodes])
        world = [x for x in config.nodes if x.name == "world"][0]
        self.assertIsNone(world.machine_name, "the world runs on the station")
        path = [x for x in config.nodes if x.name == "leader_path"][0]
        self.assertEqual(path.machine_name, "leader")

    def test_fleet_follows(self):
        self.assertIsNone(self.exit_before_stop, "convoy fleet ended by itself:\n" + self.log_tail())
        self.assertTrue(self.states, "no /world/state from the fleet:\n" + self.log_tail())
        t_end, end = self.states[-1]
        first = self.states[0][1]
        print("fleet: %.1f s of sim time in %.1f s wall; breadcrumbs %s; targets %s" % (
            t_end, self.wall_s, self.crumbs, self.params))
        self.assertGreaterEqual(t_end, END_SIM_S, "the run did not reach %.0f s of sim time:\n%s" % (END_SIM_S, self.log_tail()))
        moved = math.hypot(end["leader"][0] - first["leader"][0], end["leader"][1] - first["leader"][1])
        print("leader moved %.2f m" % moved)
        # 0.6 m straight, then 1 rad of a 2.75 m circle: the chord is 2 * 2.75 * sin(0.5) = 2.64 m
        self.assertGreater(moved, 2.5, "the leader did not drive its path")
        next_t = 0.0
        for t, poses in self.states:  # the gaps over time, for the log
            if t >= next_t:
                print("t %5.1f s: " % t + ", ".join("%s %.2f m behind %s" % (n, math.hypot(
                    poses[a][0] - poses[n][0], poses[a][1] - poses[n][1]), a) for n, (_, a) in ROBOTS.items()))
                next_t += 4.0
        for n, (_, ahead) in ROBOTS.items():
            self.assertEqual(self.params[n], ahead, "%s's camera must see %s's plate" % (n, ahead))
            self.assertGreater(self.crumbs[n], 10, "%s: too few valid breadcrumbs" % n)
            gone = math.hypot(end[n][0] - first[n][0], end[n][1] - first[n][1])
            gap = math.hypot(end[ahead][0] - end[n][0], end[ahead][1] - end[n][1])
            print("%s: moved %.2f m, %.2f m behind %s" % (n, gone, gap, ahead))
            self.assertGreater(gone, 1.5, "%s did not follow %s" % (n, ahead))
            # at rest one follow distance (1 m, along the path) behind the vehicle's plate
            self.assertGreater(gap, 0.8, "%s is too close to %s" % (n, ahead))
            self.assertLess(gap, 1.6, "%s is too far behind %s" % (n, ahead))


if __name__ == "__main__":
    import rostest
    rostest.rosrun("convoy_eval", "fleet", Fleet)
