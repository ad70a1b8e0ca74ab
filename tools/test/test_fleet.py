#!/usr/bin/env python3
"""convoy fleet FLEET.yaml --dry-run (tools/fleet.py): the launch file it writes for the example
fleet of three Pioneers (fleets/pioneer_3.yaml), read back by roslaunch's own loader: one machine per
robot, every node of a robot on its machine (the camera nodelet and the whole follower included), the
teleop on the station, per-robot frames, drivers and follows; and the errors of bad fleet files."""
import copy
import os
import subprocess
import sys
import tempfile
import unittest

import rostest
import yaml
from roslaunch.config import ROSLaunchConfig
from roslaunch.xmlloader import XmlLoader

HERE = os.path.dirname(os.path.abspath(__file__))
TOOLS = os.path.normpath(os.path.join(HERE, ".."))
EXAMPLE = os.path.join(TOOLS, "fleets", "pioneer_3.yaml")
sys.path.insert(0, TOOLS)
import fleet  # noqa: E402


def dry_run(path):
    out = tempfile.NamedTemporaryFile(suffix=".launch", delete=False).name
    p = subprocess.run(["/usr/bin/python3", os.path.join(TOOLS, "fleet.py"), path, "--dry-run", "--out", out],
                       capture_output=True, text=True, timeout=60)
    return p, out


def load_launch(path):
    config = ROSLaunchConfig()
    XmlLoader().load(path, config, verbose=False)
    return config


def fake_scenario(ref):
    return {"path": "/tmp/%s.yaml" % ref, "leader_mode": "path",
            "followers": [{"name": "follower0"}, {"name": "follower1"}]}


class Fleet(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        with open(EXAMPLE) as f:
            cls.doc = yaml.safe_load(f)
        cls.proc, cls.out = dry_run(EXAMPLE)
        cls.config = load_launch(cls.out) if cls.proc.returncode == 0 else None

    def error(self, doc, lookup=fake_scenario):
        with self.assertRaises(fleet.FleetError) as ctx:
            fleet.parse(doc, scenario_lookup=lookup)
        return str(ctx.exception)

    def test_dry_run_prints_the_written_file(self):
        self.assertEqual(self.proc.returncode, 0, self.proc.stderr)
        with open(self.out) as f:
            self.assertEqual(self.proc.stdout, f.read())
        self.assertIn("follower1 on p3dx-2 follows follower0", self.proc.stderr)

    def test_one_machine_per_robot(self):
        m = self.config.machines
        for name, host in (("leader", "p3dx-lead"), ("follower0", "p3dx-1"), ("follower1", "p3dx-2")):
            self.assertIn(name, m)
            self.assertEqual(m[name].address, host)
            self.assertEqual(m[name].user, "pioneer")
            self.assertEqual(m[name].env_loader, "/home/pioneer/convoy/install/lib/convoy_tools/fleet_env.sh")
            self.assertEqual(m[name].timeout, 20.0)

    def test_every_node_of_a_robot_runs_on_its_machine(self):
        by_ns = {}
        for n in self.config.nodes:
            by_ns.setdefault(n.namespace.strip("/").split("/")[0], set()).add(n.machine_name)
        self.assertEqual(by_ns["follower0"], {"follower0"})
        self.assertEqual(by_ns["follower1"], {"follower1"})
        self.assertEqual(by_ns["leader"], {"leader"})
        names = {(n.namespace, n.name): n for n in self.config.nodes}
        # the follower's whole chain, the camera nodelet in its manager, the mount tf and the driver
        for node in ("manager", "camera", "snake_tracker", "interface", "planner", "controller", "camera_mount_tf",
                     "camera_optical_tf"):
            self.assertIn(("/follower1/", node), names)
        self.assertEqual(names[("/follower1/", "camera")].args, "load image_publisher/image_publisher /follower1/manager")
        self.assertEqual(names[("/follower1/", "RosAria")].machine_name, "follower1")
        self.assertEqual(names[("/follower0/", "p2os_driver")].machine_name, "follower0")
        teleop = names[("/", "teleop")]
        self.assertIsNone(teleop.machine_name, "the teleop reads the station's keyboard")
        self.assertIn(["cmd_vel", "/leader/cmd_vel"], [list(r) for r in teleop.remap_args])

    def test_frames_drivers_and_follows(self):
        p = {k: v.value for k, v in self.config.params.items()}
        self.assertEqual(p["/follower1/planner/odom_frame"], "follower1/odom")
        self.assertEqual(p["/follower1/interface/base_frame"], "follower1/base_link")
        self.assertEqual(p["/follower1/camera/frame_id"], "follower1/camera_optical_frame")
        self.assertEqual(p["/follower1/RosAria/odom_frame"], "follower1/odom")
        self.assertEqual(p["/follower0/p2os_driver/base_link_frame_id"], "follower0/base_link")
        self.assertEqual(p["/follower0/p2os_driver/port"], "/dev/ttyUSB0")
        self.assertEqual(p["/follower0/follows"], "leader")
        self.assertEqual(p["/follower1/follows"], "follower0")
        self.assertEqual(p["/follower1/planner/follow_distance_m"], 1.2)
        self.assertEqual(p["/follower0/camera/camera_info_url"], "file:///home/pioneer/.ros/camera_info/p3dx-1.yaml")

    def test_leader_path_on_the_leaders_machine(self):
        doc = copy.deepcopy(self.doc)
        doc["leader"].update(drive="path", path=[{"stop": 2}, {"straight": 1.0, "speed": 0.2}])
        with tempfile.NamedTemporaryFile("w", suffix=".launch", delete=False) as f:
            f.write(fleet.write_launch(fleet.parse(doc), "test"))
        config = load_launch(f.name)
        node = [n for n in config.nodes if n.name == "leader_path"][0]
        self.assertEqual(node.machine_name, "leader")
        self.assertIn(["cmd_vel", "/leader/cmd_vel"], [list(r) for r in node.remap_args])
        self.assertEqual(config.params["/leader/leader_path/path"].value, [{"stop": 2}, {"straight": 1.0, "speed": 0.2}])

    def test_simulated_fleet_on_local_machines(self):
        doc = {"simulation": {"scenario": "convoy_3"}, "leader": {},
               "robots": [{"name": "follower0"}, {"name": "follower1", "machine": {"host": "127.0.0.1"}}]}
        f = fleet.parse(doc, scenario_lookup=fake_scenario)
        text = fleet.write_launch(f, "test")
        self.assertIn('<machine name="follower0" address="localhost"', text)
        self.assertIn('<arg name="target" value="follower0"/>', text)
        self.assertIn('$(find convoy_sim)/launch/world.launch', text)

    def test_errors_name_the_key(self):
        def with_robot(i, **kv):
            doc = copy.deepcopy(self.doc)
            doc["robots"][i].update(kv)
            return doc
        cases = [
            (with_robot(0, base="husky"), "robots[0].base: must be one of sim | p2os | rosaria, got 'husky'"),
            (with_robot(0, follows="follower1"), "robots[0].follows: must be 'leader', got 'follower1'"),
            (with_robot(1, name="follower0"), "robots[1].name: 'follower0' is already taken"),
            (with_robot(0, camera={"source": "device"}), "robots[0].camera.camera_info_url: required for a device"),
            (with_robot(0, camera={"source": "video", "camera_info_url": "file:///c.yaml"}), "robots[0].camera.video: required"),
            (with_robot(0, camera={"source": "sim"}), "robots[0].camera.source: sim needs a simulation"),
            (with_robot(0, base="sim"), "robots[0].base: sim needs a simulation"),
            (with_robot(0, colour="red"), "robots[0].colour: unknown key"),
            (with_robot(0, camera={"source": "topic", "mount": "1 2 3"}), "robots[0].camera.mount: must be"),
            (with_robot(0, frames={"odom": "/odom"}), "robots[0].frames.odom: must not start with '/'"),
            (dict(self.doc, robots=[]), "robots: must list at least one robot"),
            (dict(self.doc, leader=dict(self.doc["leader"], drive="path", path=[{"arc": 1, "speed": 1}])),
             "leader.path[0].radius: required"),
            (dict(self.doc, leader=dict(self.doc["leader"], drive="scenario")), "leader.drive: scenario: only in a simulation"),
            ({"simulation": {"scenario": "x"}, "leader": {}, "robots": [{"name": "follower7"}]},
             "robots[0].name: 'follower7' is not a follower of the scenario (it has follower0, follower1)"),
            ({"simulation": {"scenario": "x"}, "leader": {"drive": "teleop"}, "robots": [{"name": "follower0"}]},
             "leader.drive: teleop needs the scenario's leader.mode: cmd_vel (it has path)"),
        ]
        for doc, msg in cases:
            self.assertIn(msg, self.error(doc))
        # a robot reached over ssh needs an env-loader
        doc = copy.deepcopy(self.doc)
        del doc["machine_defaults"]["env_loader"]
        self.assertIn("leader.machine.env_loader: required for p3dx-lead", self.error(doc))

    def test_remote_robots_need_a_reachable_master(self):
        f = fleet.parse(self.doc)
        os.environ["ROS_MASTER_URI"] = "http://localhost:11311"
        self.assertIn("ROS_MASTER_URI is http://localhost:11311, which follower0, follower1, leader cannot reach",
                      fleet.check_master(f))
        os.environ["ROS_MASTER_URI"] = "http://192.0.2.10:11311"
        self.assertIsNone(fleet.check_master(f))

    def test_bad_file_exits_2_with_one_line(self):
        with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
            f.write("leader: {base: p2os}\nrobots: [{name: a, base: p2os}]\n")
        p, _ = dry_run(f.name)
        self.assertEqual(p.returncode, 2)
        self.assertEqual(len(p.stderr.strip().splitlines()), 1, p.stderr)
        self.assertIn("robots[0].machine: required", p.stderr)


if __name__ == "__main__":
    rostest.rosrun("convoy_tools", "fleet", Fleet)
