#!/usr/bin/python3
"""Bring up a fleet: one launch file with a <machine> per robot and one follower per robot.

    convoy fleet FLEET.yaml [--dry-run] [--out FILE.launch] [--port N]

Reads FLEET.yaml (docs/fleet.md describes every key), checks it (one error line naming the key, exit
2), writes the launch file (--out, default $ROS_HOME/convoy/fleet/<name>.launch; --dry-run prints it
too and starts nothing) and runs it with roslaunch on this machine, the station: the master, the
simulated world or the leader's teleop run here, every robot's nodes on its machine (roslaunch starts
them over ssh through the machine's env-loader, tools/fleet_env.sh).
"""
import argparse
import ipaddress
import os
import re
import socket
import subprocess
import sys
from xml.sax.saxutils import escape as xml_escape, quoteattr

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # tools/ or <prefix>/lib/convoy_tools
sys.dont_write_bytecode = True  # an install's lib/convoy_tools (and lib/convoy) stay as installed
from run_scenario import find_in_prefixes, rospack_find  # noqa: E402  (beside this script)

NAME_RE = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")
BASES = ("sim", "p2os", "rosaria")
SOURCES = ("sim", "device", "video", "topic")
DRIVES = ("scenario", "path", "teleop", "none")
# the base's command topic in the vehicle's namespace (follower.launch maps the follower's the same way)
CMD_VEL = {"sim": "cmd_vel", "p2os": "cmd_vel", "rosaria": "RosAria/cmd_vel"}
# the driver parameters that name its frames (docs/bases.md)
DRIVER_FRAME_PARAMS = {"p2os": ("odom_frame_id", "base_link_frame_id"), "rosaria": ("odom_frame", "base_link_frame")}
# the driver's node name: RosAria advertises its topics in its private namespace (RosAria/cmd_vel)
DRIVER_NODE = {"p2os": "p2os_driver", "rosaria": "RosAria"}
DEFAULT_TELEOP = {"pkg": "teleop_twist_keyboard", "type": "teleop_twist_keyboard.py"}


class FleetError(ValueError):
    pass


def fail(key, msg):
    raise FleetError("%s: %s" % (key, msg))


def check_keys(d, key, allowed):
    if not isinstance(d, dict):
        fail(key, "must be a map, got %r" % (d,))
    for k in d:
        if k not in allowed:
            fail("%s.%s" % (key, k) if key else k, "unknown key (known: %s)" % ", ".join(sorted(allowed)))


def get_str(d, k, key, default=None, required=False, choices=None):
    if k not in d:
        if required:
            fail("%s.%s" % (key, k) if key else k, "required")
        return default
    v = d[k]
    if not isinstance(v, str) or not v:
        fail("%s.%s" % (key, k) if key else k, "must be a non-empty string, got %r" % (v,))
    if choices and v not in choices:
        fail("%s.%s" % (key, k), "must be one of %s, got '%s'" % (" | ".join(choices), v))
    return v


def get_num(d, k, key, default, positive=False, nonnegative=False):
    if k not in d:
        return default
    v = d[k]
    if isinstance(v, bool) or not isinstance(v, (int, float)) or v != v or v in (float("inf"), float("-inf")):
        fail("%s.%s" % (key, k), "must be a finite number, got %r" % (v,))
    if positive and not v > 0:
        fail("%s.%s" % (key, k), "must be > 0, got %g" % v)
    if nonnegative and v < 0:
        fail("%s.%s" % (key, k), "must be >= 0, got %g" % v)
    return v


def get_bool(d, k, key, default):
    if k not in d:
        return default
    if not isinstance(d[k], bool):
        fail("%s.%s" % (key, k), "must be true or false, got %r" % (d[k],))
    return d[k]


def is_local_host(host):
    """What roslaunch runs without ssh: localhost, 127/8, ::1 (and this host's own names)."""
    if host in ("localhost", socket.gethostname(), socket.getfqdn()):
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def parse_machine(d, key, defaults, simulation):
    """{host, user, env_loader, ssh_port, timeout}: roslaunch's <machine> of one robot."""
    allowed = {"host", "user", "env_loader", "ssh_port", "timeout"}
    m = dict(defaults)
    if d is None:
        if not simulation:
            fail(key, "required (host, and env_loader for a robot reached over ssh)")
        d = {"host": "localhost"}
    check_keys(d, key, allowed)
    m.update(d)
    host = get_str(m, "host", key, required=True)
    user = get_str(m, "user", key)
    env_loader = get_str(m, "env_loader", key)
    if not is_local_host(host) and not env_loader:
        fail(key + ".env_loader", "required for %s (roslaunch runs it over ssh before every node; "
             "the install's lib/convoy_tools/fleet_env.sh)" % host)
    if env_loader and not env_loader.startswith("/"):
        fail(key + ".env_loader", "must be an absolute path on that machine, got '%s'" % env_loader)
    return {"host": host, "user": user, "env_loader": env_loader,
            "ssh_port": int(get_num(m, "ssh_port", key, 22, positive=True)),
            "timeout": get_num(m, "timeout", key, 10.0, positive=True)}


def load_yaml(path):
    import yaml  # Debian's python3-yaml
    try:
        with open(path) as f:
            doc = yaml.safe_load(f)
    except OSError as e:
        raise FleetError("%s: %s" % (path, e.strerror))
    except yaml.YAMLError as e:
        raise FleetError("(yaml) %s" % str(e).replace("\n", " "))
    return doc


def scenario_info(ref, base_dir="."):
    """A scenario of the simulated world, by file (relative: to the fleet file) or convoy_sim name,
    checked by scenario_check."""
    import json
    rel = os.path.join(base_dir, ref)
    path = rel if os.path.isfile(rel) else None
    sim = rospack_find("convoy_sim") if path is None else None
    if sim:
        names = (os.path.join(sim, "scenarios", ref), os.path.join(sim, "scenarios", ref + ".yaml"))
        path = next((c for c in names if os.path.isfile(c)), None)
    if path is None:
        fail("simulation.scenario", "'%s': no such file, nor a scenario of convoy_sim" % ref)
    exe = find_in_prefixes("lib/convoy_sim/scenario_check")
    if not exe:
        fail("simulation", "convoy_sim's scenario_check is not in this workspace (the simulator is not installed)")
    out = subprocess.run([exe, path, "--json"], capture_output=True, text=True)
    if out.returncode != 0:
        fail("simulation.scenario", (out.stderr.strip() or out.stdout.strip()).splitlines()[0])
    info = json.loads(out.stdout)
    info["path"] = os.path.abspath(path)
    return info


def parse(doc, scenario_lookup=scenario_info):
    """The checked fleet: a dict every later step reads (never the raw YAML)."""
    if not isinstance(doc, dict):
        raise FleetError("the file must be a map with leader and robots, got %r" % (doc,))
    check_keys(doc, "", {"name", "simulation", "machine_defaults", "leader", "robots"})
    fleet = {"name": get_str(doc, "name", "", default="fleet")}
    if not NAME_RE.match(fleet["name"]):
        fail("name", "must match [A-Za-z][A-Za-z0-9_]*, got '%s'" % fleet["name"])

    sim = None
    if "simulation" in doc:
        s = doc["simulation"]
        check_keys(s, "simulation", {"scenario", "lockstep", "rate_factor"})
        info = scenario_lookup(get_str(s, "scenario", "simulation", required=True))
        sim = {"scenario": info["path"], "info": info, "lockstep": get_bool(s, "lockstep", "simulation", False),
               "rate_factor": get_num(s, "rate_factor", "simulation", 1.0, positive=True)}
    fleet["simulation"] = sim

    md = doc.get("machine_defaults", {})
    check_keys(md, "machine_defaults", {"user", "env_loader", "ssh_port", "timeout"})

    if "leader" not in doc:
        fail("leader", "required")
    ld = doc["leader"]
    check_keys(ld, "leader", {"name", "machine", "base", "drive", "path", "start_delay_s", "teleop", "driver"})
    leader = {"name": get_str(ld, "name", "leader", default="leader")}
    if not NAME_RE.match(leader["name"]):
        fail("leader.name", "must match [A-Za-z][A-Za-z0-9_]*, got '%s'" % leader["name"])
    if sim and leader["name"] != "leader":
        fail("leader.name", "the simulated world's leader is 'leader', got '%s'" % leader["name"])
    leader["base"] = get_str(ld, "base", "leader", default="sim" if sim else None, required=not sim, choices=BASES)
    check_base(leader["base"], "leader.base", sim)
    leader["drive"] = get_str(ld, "drive", "leader", default="scenario" if sim else "teleop", choices=DRIVES)
    if leader["drive"] == "scenario" and not sim:
        fail("leader.drive", "scenario: only in a simulation (the world drives the scenario's path)")
    if sim:
        mode = sim["info"].get("leader_mode", "path")
        if leader["drive"] == "scenario" and mode != "path":
            fail("leader.drive", "scenario, but the scenario's leader.mode is %s (it obeys /leader/cmd_vel)" % mode)
        if leader["drive"] in ("path", "teleop") and mode != "cmd_vel":
            fail("leader.drive", "%s needs the scenario's leader.mode: cmd_vel (it has %s)" % (leader["drive"], mode))
    leader["path"] = ld.get("path", [])
    if leader["drive"] == "path":
        sys.path.insert(0, convoy_scripts_dir())
        import leader_path_core
        try:
            if not leader_path_core.schedule(leader["path"]):
                fail("leader.path", "drive: path needs at least one segment")
        except leader_path_core.PathError as e:
            raise FleetError("leader." + str(e))
    elif "path" in ld:
        fail("leader.path", "only with drive: path")
    leader["start_delay_s"] = get_num(ld, "start_delay_s", "leader", 5.0, nonnegative=True)
    teleop = ld.get("teleop", DEFAULT_TELEOP)
    check_keys(teleop, "leader.teleop", {"pkg", "type", "args"})
    leader["teleop"] = {"pkg": get_str(teleop, "pkg", "leader.teleop", required=True),
                        "type": get_str(teleop, "type", "leader.teleop", required=True),
                        "args": teleop.get("args", "")}
    # the leader's own nodes (path driver, motor enable, driver) run on its machine; a teleop
    # node runs on the station, where the operator's keyboard is
    leader["machine"] = parse_machine(ld["machine"], "leader.machine", md, True) if "machine" in ld else None
    leader["driver"] = parse_driver(ld.get("driver"), "leader.driver", leader["base"], leader["name"])
    fleet["leader"] = leader

    robots_doc = doc.get("robots")
    if not isinstance(robots_doc, list) or not robots_doc:
        fail("robots", "must list at least one robot")
    robots, names = [], [leader["name"]]
    for i, rd in enumerate(robots_doc):
        key = "robots[%d]" % i
        check_keys(rd, key, {"name", "machine", "base", "camera", "follows", "follow_distance", "forget_distance",
                             "law", "frames", "driver", "rviz"})
        r = {"name": get_str(rd, "name", key, required=True)}
        if not NAME_RE.match(r["name"]) or r["name"] in ("world",):
            fail(key + ".name", "must match [A-Za-z][A-Za-z0-9_]* and not be 'world', got '%s'" % r["name"])
        if r["name"] in names:
            fail(key + ".name", "'%s' is already taken" % r["name"])
        r["machine"] = parse_machine(rd.get("machine"), key + ".machine", md, bool(sim))
        r["base"] = get_str(rd, "base", key, default="sim" if sim else None, required=not sim, choices=BASES)
        check_base(r["base"], key + ".base", sim)
        r["follows"] = get_str(rd, "follows", key, default=names[-1])
        if r["follows"] not in names:
            fail(key + ".follows", "must be %s, got '%s'" % (" or ".join("'%s'" % n for n in names), r["follows"]))
        # absent: None, and the planner's config/default.yaml value applies (one default, docs/parameters.md)
        r["follow_distance"] = get_num(rd, "follow_distance", key, None, positive=True)
        r["forget_distance"] = get_num(rd, "forget_distance", key, None, positive=True)
        r["law"] = get_str(rd, "law", key, choices=("path_frame_smc", "sliding_mode"))
        r["rviz"] = get_bool(rd, "rviz", key, False)
        r["camera"] = parse_camera(rd.get("camera", {"source": "sim"} if sim else None), key + ".camera", sim)
        r["frames"] = parse_frames(rd.get("frames"), key + ".frames", r["name"])
        r["driver"] = parse_driver(rd.get("driver"), key + ".driver", r["base"], r["name"], r["frames"])
        if sim:
            follower = [f for f in sim["info"]["followers"] if f["name"] == r["name"]]
            if not follower:
                fail(key + ".name", "'%s' is not a follower of the scenario (it has %s)" % (
                    r["name"], ", ".join(f["name"] for f in sim["info"]["followers"])))
        robots.append(r)
        names.append(r["name"])
    fleet["robots"] = robots
    return fleet


def check_base(base, key, sim):
    if sim and base != "sim":
        fail(key, "must be sim in a simulation, got '%s'" % base)
    if not sim and base == "sim":
        fail(key, "sim needs a simulation: key (the simulated world)")


def parse_camera(d, key, sim):
    if d is None:
        fail(key, "required: source device | video | topic, and camera_info_url")
    check_keys(d, key, {"source", "device", "video", "camera_info_url", "rate_hz", "mount", "image", "camera_info"})
    c = {"source": get_str(d, "source", key, required=True, choices=SOURCES)}
    if sim and c["source"] != "sim":
        fail(key + ".source", "must be sim in a simulation, got '%s'" % c["source"])
    if not sim and c["source"] == "sim":
        fail(key + ".source", "sim needs a simulation: key")
    c["device"] = get_str(d, "device", key, default="/dev/video0")
    c["video"] = get_str(d, "video", key, required=c["source"] == "video")
    c["camera_info_url"] = get_str(d, "camera_info_url", key, default="")
    if c["source"] in ("device", "video") and not c["camera_info_url"]:
        fail(key + ".camera_info_url", "required for a %s (the camera's calibration: docs/fleet.md)" % c["source"])
    c["rate_hz"] = get_num(d, "rate_hz", key, 30, positive=True)
    c["mount"] = d.get("mount", "")
    if c["mount"] != "":
        parts = str(c["mount"]).split()
        try:
            ok = len(parts) == 6 and all(float(p) == float(p) for p in parts)
        except ValueError:
            ok = False
        if not ok:
            fail(key + ".mount", "must be \"x y z yaw pitch roll\" (m, rad), got %r" % (c["mount"],))
    c["image"] = get_str(d, "image", key, default="camera/image_raw")
    c["camera_info"] = get_str(d, "camera_info", key, default="camera/camera_info")
    return c


def parse_frames(d, key, name):
    """Every robot's frames carry its name unless the file says otherwise: on one master, two
    robots publishing odom -> base_link would be one tf tree."""
    names = {"odom": name + "/odom", "base_link": name + "/base_link", "camera_link": name + "/camera_link",
             "camera_optical": name + "/camera_optical_frame"}
    if d is None:
        return names
    check_keys(d, key, set(names))
    for k in names:
        v = get_str(d, k, key, default=names[k])
        if v.startswith("/"):
            fail("%s.%s" % (key, k), "must not start with '/' (tf2), got '%s'" % v)
        names[k] = v
    return names


def parse_driver(d, key, base, name, frames=None):
    """An optional base driver node (p2os_driver, RosAria: built from source, docs/fleet.md) in the
    vehicle's namespace on its machine, its frame parameters set to the vehicle's frames."""
    if d is None:
        return None
    check_keys(d, key, {"pkg", "type", "params"})
    drv = {"pkg": get_str(d, "pkg", key, required=True), "type": get_str(d, "type", key, required=True),
           "params": d.get("params", {})}
    if not isinstance(drv["params"], dict):
        fail(key + ".params", "must be a map")
    frames = frames or parse_frames(None, key, name)
    if base in DRIVER_FRAME_PARAMS:
        odom_p, base_p = DRIVER_FRAME_PARAMS[base]
        drv["params"] = dict({odom_p: frames["odom"], base_p: frames["base_link"]}, **drv["params"])
    return drv


def convoy_scripts_dir():
    """launch/scripts (source tree) or lib/convoy (install): where leader_path_core.py is."""
    here = os.path.dirname(os.path.abspath(__file__))  # tools/ or <prefix>/lib/convoy_tools
    for cand in (os.path.join(here, "..", "launch", "scripts"), os.path.join(here, "..", "convoy")):
        if os.path.exists(os.path.join(cand, "leader_path_core.py")):
            return os.path.normpath(cand)
    for prefix in os.environ.get("CMAKE_PREFIX_PATH", "").split(":"):
        cand = os.path.join(prefix, "lib", "convoy")
        if prefix and os.path.exists(os.path.join(cand, "leader_path_core.py")):
            return cand
    raise FleetError("leader_path_core.py (package convoy) not found: build or install the workspace")


# ------------------------------------------------------------------------------------------------
# the launch file
# ------------------------------------------------------------------------------------------------
def q(v):
    return quoteattr(str(v).lower() if isinstance(v, bool) else str(v))


def arg(name, value):
    return "      <arg name=%s value=%s/>" % (q(name), q(value))


def distance_args(r):
    """The planner distances the fleet file gives; the others stay the planner config's."""
    return [arg(k, r[k]) for k in ("follow_distance", "forget_distance") if r[k] is not None]


def machine_tag(name, m):
    attrs = ["name=%s" % q(name), "address=%s" % q(m["host"])]
    if m["user"]:
        attrs.append("user=%s" % q(m["user"]))
    if m["env_loader"]:
        attrs.append("env-loader=%s" % q(m["env_loader"]))
    if m["ssh_port"] != 22:
        attrs.append("ssh-port=%s" % q(m["ssh_port"]))
    attrs.append("timeout=%s" % q(m["timeout"]))
    attrs.append('default="true"')
    return "    <machine %s/>" % " ".join(attrs)


def params_lines(params, indent):
    import yaml
    if not params:
        return []
    text = yaml.safe_dump(params, default_flow_style=True, width=10000).strip()
    return ["%s<rosparam>%s</rosparam>" % (indent, xml_escape(text))]


def driver_lines(drv, ns, base, indent="    "):
    if not drv:
        return []
    lines = ["%s<node ns=%s pkg=%s type=%s name=%s output=\"screen\">" % (
        indent, q(ns), q(drv["pkg"]), q(drv["type"]), q(DRIVER_NODE.get(base, "base_driver")))]
    lines += params_lines(drv["params"], indent + "  ")
    lines.append("%s</node>" % indent)
    return lines


def write_launch(fleet, source):
    sim, leader = fleet["simulation"], fleet["leader"]
    L = ["<?xml version=\"1.0\"?>",
         "<!-- generated by `convoy fleet` from %s: do not edit, edit the fleet file (docs/fleet.md) -->" % source,
         "<launch>"]
    # --- the station: the master's host (world, teleop) ---
    if sim:
        L += ["  <!-- the simulated world (every base, the clock), on the station -->",
              "  <include file=\"$(find convoy_sim)/launch/world.launch\">",
              arg("scenario", sim["scenario"]),
              arg("lockstep", 1 if sim["lockstep"] else 0),
              arg("rate_factor", sim["rate_factor"]),
              "  </include>"]
    lns = "/" + leader["name"]
    leader_cmd = "%s/%s" % (lns, CMD_VEL[leader["base"]])
    if leader["drive"] == "teleop":
        t = leader["teleop"]
        L += ["  <!-- the leader's operator, on the station (a teleop node reads this terminal's keyboard) -->",
              "  <node pkg=%s type=%s name=\"teleop\" output=\"screen\" args=%s>" % (q(t["pkg"]), q(t["type"]), q(t["args"])),
              "    <remap from=\"cmd_vel\" to=%s/>" % q(leader_cmd),
              "  </node>"]
    # --- the leader's machine ---
    leader_nodes = []
    if leader["drive"] == "path":
        leader_nodes += ["    <node ns=%s pkg=\"convoy\" type=\"leader_path.py\" name=\"leader_path\" output=\"screen\">" % q(lns),
                         "      <rosparam param=\"path\">%s</rosparam>" % xml_escape(yaml_flow(leader["path"])),
                         "      <param name=\"start_delay_s\" value=%s/>" % q(leader["start_delay_s"]),
                         "      <remap from=\"cmd_vel\" to=%s/>" % q(leader_cmd),
                         "    </node>"]
    if leader["base"] == "p2os":
        leader_nodes.append("    <node ns=%s pkg=\"convoy\" type=\"enable_motors.py\" name=\"enable_motors\"/>" % q(lns))
    leader_nodes += driver_lines(leader["driver"], lns, leader["base"])
    if leader_nodes:
        L.append("  <group>")
        if leader["machine"]:
            L.append(machine_tag(leader["name"], leader["machine"]))
        L += ["    <!-- the leader: %s base, driven by %s -->" % (leader["base"], leader["drive"])] + leader_nodes
        L.append("  </group>")
    # --- one follower per robot, on its machine (every node of its include runs there) ---
    for r in fleet["robots"]:
        L += ["  <group>", machine_tag(r["name"], r["machine"]),
              "    <!-- %s: %s base, camera %s, follows %s at %s -->" % (
                  r["name"], r["base"], r["camera"]["source"], r["follows"],
                  "the planner's default distance" if r["follow_distance"] is None else "%g m" % r["follow_distance"]),
              "    <param name=%s value=%s/>" % (q("/%s/follows" % r["name"]), q(r["follows"]))]
        if sim:
            L += ["    <include file=\"$(find convoy_sim)/launch/sim_follower.launch\">",
                  arg("scenario", sim["scenario"]), arg("name", r["name"]), arg("pipeline", True),
                  arg("lockstep", sim["lockstep"]), arg("target", r["follows"])] + distance_args(r)
            if r["law"]:
                L.append(arg("law", r["law"]))
            L.append("    </include>")
        else:
            c, fr = r["camera"], r["frames"]
            L += ["    <include file=\"$(find convoy)/follower.launch\">",
                  arg("name", r["name"]), arg("base", r["base"]), arg("camera", c["source"]),
                  arg("odom_frame", fr["odom"]), arg("base_frame", fr["base_link"]),
                  arg("camera_link_frame", fr["camera_link"]), arg("camera_frame", fr["camera_optical"])] + distance_args(r)
            if c["source"] == "device":
                L.append(arg("device", c["device"]))
            if c["source"] == "video":
                L.append(arg("video", c["video"]))
            if c["source"] in ("device", "video"):
                L += [arg("camera_info_url", c["camera_info_url"]), arg("camera_rate_hz", c["rate_hz"])]
            if c["source"] == "topic":
                L += [arg("image", c["image"]), arg("camera_info", c["camera_info"])]
            if c["mount"]:
                L.append(arg("camera_mount", c["mount"]))
            if r["law"]:
                L.append(arg("law", r["law"]))
            L.append("    </include>")
            L += driver_lines(r["driver"], "/" + r["name"], r["base"])
        L.append("  </group>")
    # rviz on the station: emitted last, so it needs a machine of its own that is local
    rviz = [r for r in fleet["robots"] if r["rviz"]]
    if rviz:
        L += ["  <group>", "    <machine name=\"station\" address=\"localhost\" default=\"true\"/>"]
        for r in rviz:
            L += ["    <include file=\"$(find convoy)/rviz.launch\">", arg("name", r["name"]),
                  arg("odom_frame", r["frames"]["odom"]), arg("base_frame", r["frames"]["base_link"]), "    </include>"]
        L.append("  </group>")
    L.append("</launch>")
    return "\n".join(L) + "\n"


def yaml_flow(value):
    import yaml
    return yaml.safe_dump(value, default_flow_style=True, width=10000).strip()


def check_master(fleet):
    """Robots reached over ssh must reach the master too: ROS_MASTER_URI must not be loopback."""
    remote = [r["name"] for r in fleet["robots"] if not is_local_host(r["machine"]["host"])]
    if fleet["leader"]["machine"] and not is_local_host(fleet["leader"]["machine"]["host"]):
        remote.append(fleet["leader"]["name"])
    if not remote:
        return None
    uri = os.environ.get("ROS_MASTER_URI", "http://localhost:11311")
    host = re.sub(r"^[a-z]+://", "", uri).split(":")[0].split("/")[0]
    if is_local_host(host):
        return ("ROS_MASTER_URI is %s, which %s cannot reach: set it to this station's address on the robots' "
                "network (and ROS_IP here), docs/fleet.md" % (uri, ", ".join(remote)))
    return None


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("fleet", help="FLEET.yaml (docs/fleet.md)")
    ap.add_argument("--dry-run", action="store_true", help="write and print the launch file, start nothing")
    ap.add_argument("--out", default=None, help="the launch file to write (default $ROS_HOME/convoy/fleet/NAME.launch)")
    ap.add_argument("--port", type=int, default=None, help="roslaunch -p: the master's port (default ROS_MASTER_URI's)")
    opts = ap.parse_args(argv)
    try:
        base_dir = os.path.dirname(os.path.abspath(opts.fleet))
        fleet = parse(load_yaml(opts.fleet), scenario_lookup=lambda ref: scenario_info(ref, base_dir))
    except FleetError as e:
        print("fleet: %s: %s" % (opts.fleet, e), file=sys.stderr)
        return 2
    text = write_launch(fleet, os.path.abspath(opts.fleet))
    out = opts.out or os.path.join(os.environ.get("ROS_HOME") or os.path.expanduser("~/.ros"), "convoy", "fleet",
                                   fleet["name"] + ".launch")
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    with open(out, "w") as f:
        f.write(text)
    summary = "fleet %s: leader %s (%s, %s), %s -> %s" % (
        fleet["name"], fleet["leader"]["name"], fleet["leader"]["base"], fleet["leader"]["drive"],
        ", ".join("%s on %s follows %s" % (r["name"], r["machine"]["host"], r["follows"]) for r in fleet["robots"]),
        out)
    if opts.dry_run:
        sys.stdout.write(text)
        print(summary, file=sys.stderr)
        return 0
    problem = check_master(fleet)
    if problem:
        print("fleet: %s" % problem, file=sys.stderr)
        return 2
    print(summary, file=sys.stderr, flush=True)
    cmd = ["roslaunch"] + (["-p", str(opts.port)] if opts.port else []) + [out]
    os.execvp(cmd[0], cmd)
    return 1


if __name__ == "__main__":
    sys.exit(main())
