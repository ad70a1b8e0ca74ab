#!/usr/bin/env python3
"""One default per parameter, launch side (docs/parameters.md): a launch argument that ends up as a
component's parameter (directly in a <param>, or through <include> arguments) must not restate the
parameter's default: its default is empty, and the <param> is set only when the argument is given
(if="$(eval X != '')"). A literal default is reported, whether it equals the component's
config/default.yaml value (a second copy) or not (a drift). The YAML values are in turn the params
structs' defaults (each package's params_consistency_test, a gtest)."""
import os
import re
import unittest
import xml.etree.ElementTree as ET

import yaml

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
PACKAGES = {"convoy": "launch", "convoy_planner": "convoy_planner", "convoy_control": "convoy_control",
            "convoy_tracking": "convoy_tracking", "convoy_sim": "src/convoy_sim"}
# the product's launch files (the simulator's sim_follower.launch forwards the pipeline's arguments)
LAUNCH_FILES = ["launch/follower.launch", "convoy_planner/launch/planner.launch",
                "convoy_control/launch/control.launch", "convoy_tracking/launch/tracking.launch",
                "src/convoy_sim/launch/sim_follower.launch"]
ARG_REF = re.compile(r"^\$\(arg ([A-Za-z0-9_]+)\)$")


def load_yaml(rel):
    with open(os.path.join(ROOT, rel)) as f:
        return yaml.safe_load(f)


def component_defaults():
    tracking = load_yaml("convoy_tracking/config/default.yaml")
    return {"planner": load_yaml("convoy_planner/config/default.yaml"),
            "controller": load_yaml("convoy_control/config/default.yaml"),
            "snake_tracker": tracking["snake_tracker"], "interface": tracking["interface"]}


def resolve(path):
    m = re.match(r"^\$\(find ([A-Za-z0-9_]+)\)/(.*)$", path)
    if not m or m.group(1) not in PACKAGES:
        return None
    return os.path.normpath(os.path.join(PACKAGES[m.group(1)], m.group(2)))


def walk(element, node=None):
    """(element, name of the enclosing <node> or None) for every element below."""
    for child in element:
        yield child, node
        yield from walk(child, child.get("name") if child.tag == "node" else node)


class LaunchFile:
    def __init__(self, rel):
        self.rel = rel
        self.root = ET.parse(os.path.join(ROOT, rel)).getroot()
        self.args = {a.get("name"): a.get("default") for a in self.root.iter("arg") if a.get("value") is None}
        self.params = []    # (arg, component, key)
        self.includes = []  # (arg here, included file, arg there)
        for el, node in walk(self.root):
            if el.tag == "param":
                m = ARG_REF.match(el.get("value", ""))
                if not m:
                    continue
                parts = el.get("name").split("/")
                component = node if node and len(parts) == 1 else (parts[-2] if len(parts) > 1 else None)
                self.params.append((m.group(1), component, parts[-1]))
            elif el.tag == "include":
                target = resolve(el.get("file"))
                for a in el.findall("arg"):
                    m = ARG_REF.match(a.get("value", ""))
                    if target and m:
                        self.includes.append((m.group(1), target, a.get("name")))


FILES = {}


def launch(rel):
    if rel not in FILES:
        FILES[rel] = LaunchFile(rel)
    return FILES[rel]


def reached(rel, arg):
    """Every (component, key) the argument `arg` of launch file `rel` sets."""
    if not os.path.exists(os.path.join(ROOT, rel)):
        return []  # rviz.launch and the like: no component parameters
    f = launch(rel)
    out = [(c, k) for a, c, k in f.params if a == arg]
    for a, target, there in f.includes:
        if a == arg:
            out += reached(target, there)
    return out


def same(literal, value):
    if isinstance(value, bool):
        return literal.lower() == str(value).lower()
    if isinstance(value, (int, float)):
        try:
            return float(literal) == float(value)
        except ValueError:
            return False
    return literal == str(value)


def restatements(defaults):
    """'file: arg X default D ...' for every literal argument default of an argument that sets a parameter."""
    problems = []
    for rel in LAUNCH_FILES:
        for arg, default in launch(rel).args.items():
            if not default or "$(" in default:
                continue  # empty: the config's value; computed: not a restated number
            for component, key in reached(rel, arg):
                if component not in defaults or key not in defaults[component]:
                    continue
                if not same(default, defaults[component][key]):
                    problems.append("%s: arg %s default %r, but %s/%s's default is %r (config/default.yaml)"
                                    % (rel, arg, default, component, key, defaults[component][key]))
                else:
                    problems.append("%s: arg %s default %r restates %s/%s's default: make it empty"
                                    % (rel, arg, default, component, key))
    return problems


class ParamDefaults(unittest.TestCase):
    def test_no_launch_argument_restates_a_parameter_default(self):
        problems = restatements(component_defaults())
        self.assertEqual(problems, [], "\n" + "\n".join(problems))

    def test_the_follow_distance_reaches_the_planner_from_every_launch_file(self):
        # the walk of docs/parameters.md: the argument is wired through, it only has no default of its own
        for rel in ("launch/follower.launch", "src/convoy_sim/launch/sim_follower.launch"):
            self.assertIn(("planner", "follow_distance_m"), reached(rel, "follow_distance"), rel)
            self.assertEqual(launch(rel).args["follow_distance"], "", rel)

    def test_a_restated_default_is_caught(self):
        # the check itself can fail: a launch default that drifted from the YAML is reported
        defaults = component_defaults()
        f = launch("convoy_planner/launch/planner.launch")
        saved = f.args["follow_distance"]
        try:
            f.args["follow_distance"] = "1.5"
            self.assertTrue(any("follow_distance" in p and "planner.launch" in p for p in restatements(defaults)))
        finally:
            f.args["follow_distance"] = saved


if __name__ == "__main__":
    import rostest
    rostest.rosrun("convoy_tools", "param_defaults", ParamDefaults)
