#!/usr/bin/env python3
"""follower.launch's arguments, resolved by roslaunch's own loader (no process is started): every
base and camera source maps onto the expected topics, frames, nodelets and parameters, and an
unknown base or camera source stops roslaunch with a message that names it."""
import os
import subprocess
import tempfile
import unittest

import rospkg
import yaml
import rostest
from roslaunch.config import ROSLaunchConfig
from roslaunch.xmlloader import XmlLoader

LAUNCH = os.path.join(rospkg.RosPack().get_path("convoy"), "follower.launch")


def load(**args):
    """(nodes by namespace+name, params by key) of follower.launch with these args."""
    config = ROSLaunchConfig()
    XmlLoader().load(LAUNCH, config, argv=["follower.launch"] + ["%s:=%s" % kv for kv in args.items()], verbose=False)
    nodes = {n.namespace + n.name: n for n in config.nodes}
    params = {k: p.value for k, p in config.params.items()}
    return nodes, params


def load_error(**args):
    try:
        load(**args)
    except Exception as e:  # roslaunch raises its own exception types; the message is what counts
        return str(e)
    raise AssertionError("follower.launch accepted %s" % args)


class FollowerLaunch(unittest.TestCase):
    def assertRemap(self, node, src, dst):
        remaps = [tuple(r) for r in node.remap_args]
        self.assertIn((src, dst), remaps, "%s%s remaps %s" % (node.namespace, node.name, remaps))

    def test_sim_defaults(self):
        nodes, params = load()
        self.assertRemap(nodes["/follower0/controller"], "cmd_vel", "cmd_vel")
        self.assertRemap(nodes["/follower0/controller"], "odom", "odom")
        self.assertEqual(params["/follower0/planner/odom_frame"], "follower0/odom")
        self.assertEqual(params["/follower0/planner/base_frame"], "follower0/base_link")
        self.assertEqual(params["/follower0/interface/base_frame"], "follower0/base_link")
        self.assertNotIn("/follower0/camera", nodes, "camera:=sim: the simulator's vehicle_sim is the camera")
        self.assertNotIn("/follower0/enable_motors", nodes)

    def test_p2os_topics_frames_and_motors(self):
        nodes, params = load(base="p2os", name="r1")
        self.assertRemap(nodes["/r1/controller"], "cmd_vel", "cmd_vel")
        self.assertRemap(nodes["/r1/controller"], "odom", "pose")
        self.assertRemap(nodes["/r1/planner"], "/r1/odom", "/r1/pose")
        # p2os_driver's own defaults: odom_frame_id odom, base_link_frame_id base_link
        self.assertEqual(params["/r1/planner/odom_frame"], "odom")
        self.assertEqual(params["/r1/planner/base_frame"], "base_link")
        self.assertEqual(params["/r1/interface/base_frame"], "base_link")
        self.assertIn("/r1/enable_motors", nodes)

    def test_rosaria_topics(self):
        nodes, params = load(base="rosaria")
        self.assertRemap(nodes["/follower0/controller"], "cmd_vel", "RosAria/cmd_vel")
        self.assertRemap(nodes["/follower0/controller"], "odom", "RosAria/pose")
        self.assertEqual(params["/follower0/planner/odom_frame"], "odom")

    def test_frame_arguments_win(self):
        _, params = load(base="p2os", name="r2", odom_frame="r2/odom", base_frame="r2/base_link")
        self.assertEqual(params["/r2/planner/odom_frame"], "r2/odom")
        self.assertEqual(params["/r2/planner/base_frame"], "r2/base_link")
        self.assertEqual(params["/r2/interface/base_frame"], "r2/base_link")

    def test_override_arguments_win_over_the_configs(self):
        # each argument that overrides a config value, set to a value its config does not hold: the
        # launched parameter is the argument's (leader_position:=false was once set before the planner's
        # config was loaded, which then put its true back: the argument did nothing)
        cases = [
            ("leader_position", "false", "/follower0/planner/use_leader_position", False),
            ("leader_position", "true", "/follower0/planner/use_leader_position", True),
            ("brake_for_leader", "true", "/follower0/planner/brake_for_leader", True),
            ("follow_distance", "1.7", "/follower0/planner/follow_distance_m", 1.7),
            ("forget_distance", "0.9", "/follower0/planner/forget_distance_m", 0.9),
            ("spacing", "time_headway", "/follower0/planner/spacing", "time_headway"),
            ("time_headway", "2.5", "/follower0/planner/time_headway_s", 2.5),
            ("lost_memory", "false", "/follower0/planner/lost_max_time_s", 0.0),
            ("breadcrumb_rate_hz", "3.0", "/follower0/interface/breadcrumb_rate_hz", 3.0),
            ("law", "sliding_mode", "/follower0/controller/law", "sliding_mode"),
            ("governor", "true", "/follower0/controller/governor", True),
            ("cmd_vel_stamped", "true", "/follower0/controller/cmd_vel_stamped", True),
            ("reverse", "false", "/follower0/controller/max_reverse_speed_mps", 0.0),
            ("mode", "value", "/follower0/snake_tracker/mode", "value"),
            ("cycle", "frame", "/follower0/planner/cycle", "leader_position"),
        ]
        _, defaults = load()
        for arg, value, key, expected in cases:
            with self.subTest(arg=arg, value=value):
                self.assertIn(key, defaults, "%s is not a launched parameter" % key)
                _, params = load(**{arg: value})
                self.assertEqual(params[key], expected, "%s:=%s gave %s = %r" % (arg, value, key, params[key]))

    def test_thesis_preset_sets_every_switch_and_the_arguments_still_win(self):
        _, defaults = load()
        _, params = load(preset="thesis")
        changed = 0
        for pkg, node in (("convoy_planner", "planner"), ("convoy_control", "controller")):
            config = os.path.join(rospkg.RosPack().get_path(pkg), "config")
            with open(os.path.join(config, "thesis.yaml")) as f:
                preset = yaml.safe_load(f)
            with open(os.path.join(config, "default.yaml")) as f:
                known = yaml.safe_load(f)
            self.assertTrue(preset, "%s/config/thesis.yaml is empty" % pkg)
            for key, value in preset.items():
                self.assertIn(key, known, "%s/config/thesis.yaml: %s is not a parameter of default.yaml" % (pkg, key))
                name = "/follower0/%s/%s" % (node, key)
                self.assertEqual(params[name], value, name)
                changed += defaults[name] != value
        self.assertGreaterEqual(changed, 10, "the thesis preset changes %d parameters" % changed)
        self.assertEqual(params["/follower0/controller/law"], "sliding_mode")
        # an argument given beside the preset wins over it
        _, params = load(preset="thesis", law="path_frame_smc", spacing="time_headway", leader_position="true")
        self.assertEqual(params["/follower0/controller/law"], "path_frame_smc")
        self.assertEqual(params["/follower0/planner/spacing"], "time_headway")
        self.assertEqual(params["/follower0/planner/use_leader_position"], True)
        self.assertEqual(params["/follower0/planner/smooth_desired"], False)

    def test_unknown_preset_is_named(self):
        msg = load_error(preset="thesys")
        self.assertIn("preset:=thesys is not a known preset (improved | thesis)", msg)

    def test_unknown_base_is_named(self):
        msg = load_error(base="husky")
        self.assertIn("base:=husky is not a known base (sim | p2os | rosaria)", msg)
        self.assertNotIn("ignore_unset_args", msg)

    def test_device_camera_is_a_nodelet_in_the_manager(self):
        nodes, params = load(base="p2os", camera="device", camera_info_url="file:///tmp/ost.yaml", name="r1")
        cam = nodes["/r1/camera"]
        self.assertEqual((cam.package, cam.type), ("nodelet", "nodelet"))
        self.assertEqual(cam.args, "load image_publisher/image_publisher /r1/manager")
        self.assertEqual(params["/r1/camera/filename"], "/dev/video0")
        self.assertEqual(params["/r1/camera/camera_info_url"], "file:///tmp/ost.yaml")
        self.assertEqual(params["/r1/camera/frame_id"], "camera_optical_frame")
        self.assertEqual(params["/r1/camera/publish_rate"], 30)
        # the tracker reads the nodelet's own topics: no remap onto another driver
        self.assertFalse([r for r in nodes["/r1/snake_tracker"].remap_args if "camera" in r[0]])

    def test_video_camera(self):
        nodes, params = load(camera="video", video="/data/run.avi", camera_rate_hz="15")
        self.assertEqual(params["/follower0/camera/filename"], "/data/run.avi")
        self.assertEqual(params["/follower0/camera/publish_rate"], 15)
        self.assertEqual(params["/follower0/camera/frame_id"], "follower0/camera_optical_frame")
        self.assertIn("/follower0/camera", nodes)

    def test_video_needs_a_file(self):
        self.assertIn("camera:=video needs video:=FILE", load_error(camera="video"))

    def test_unknown_camera_is_named(self):
        self.assertIn("camera:=usb is not a known camera source (sim | device | video | topic)", load_error(camera="usb"))

    def test_topic_camera_remaps_onto_the_driver(self):
        nodes, _ = load(camera="topic", image="/cam/image_raw", camera_info="/cam/camera_info")
        self.assertRemap(nodes["/follower0/snake_tracker"], "/follower0/camera/image_raw", "/cam/image_raw")
        self.assertRemap(nodes["/follower0/interface"], "/follower0/camera/camera_info", "/cam/camera_info")
        self.assertNotIn("/follower0/camera", nodes)

    def test_camera_mount_tf(self):
        nodes, _ = load(base="rosaria", camera="device", camera_mount="0.12 0 0.35 0 0.05 0")
        mount = nodes["/follower0/camera_mount_tf"]
        self.assertEqual(mount.args, "0.12 0 0.35 0 0.05 0 base_link camera_link")
        optical = nodes["/follower0/camera_optical_tf"]
        self.assertTrue(optical.args.endswith(" camera_link camera_optical_frame"), optical.args)
        nodes, _ = load()
        self.assertNotIn("/follower0/camera_mount_tf", nodes, "no camera_mount: no tf (the sim publishes its own)")

    def test_rviz_takes_the_follower(self):
        nodes, _ = load(name="r3", base="p2os", rviz="true")
        rviz = nodes["/rviz_r3"]
        self.assertEqual(rviz.args, "--name r3 --odom-frame odom --base-frame base_link")
        # the config rviz then gets: follower0's topics and frames renamed
        with tempfile.TemporaryDirectory() as home:
            script = os.path.join(rospkg.RosPack().get_path("convoy"), "scripts", "rviz_follower.py")
            out = subprocess.run(["/usr/bin/python3", script, "--write-only"] + rviz.args.split(),
                                 capture_output=True, text=True, env=dict(os.environ, ROS_HOME=home), timeout=30)
            self.assertEqual(out.returncode, 0, out.stderr)
            with open(out.stdout.strip()) as f:
                text = f.read()
        self.assertNotIn("follower0", text)
        self.assertIn("Fixed Frame: odom", text)
        for topic in ("/r3/planned_path", "/r3/desired_pose", "/r3/breadcrumb_markers", "/r3/camera/image_overlay"):
            self.assertIn(topic, text)


if __name__ == "__main__":
    rostest.rosrun("convoy", "follower_launch", FollowerLaunch)
