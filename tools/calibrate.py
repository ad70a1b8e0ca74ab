#!/usr/bin/env python3
"""calibrate.py: `./convoy calibrate`, focal length and depth gain of the interface (thesis Sec 3.2.1).

  ./convoy calibrate --depth D [--lateral X] [--frames N] [--ns follower0] [--out FILE.yaml]

With the tracker and interface running (ROS_MASTER_URI of that system) and the target held still at
depth D (m, along the optical axis) and lateral offset X (m, camera x: right of the optical axis is
positive), calls <ns>/calibrate (convoy_msgs/Calibrate): the interface averages N tracked frames,
computes gamma = D b (Eq 3.15) and, if X != 0, f = x_c / tan(theta) (Eq 3.10), writes the YAML and uses
the values at once. Default output: the interface's ~user_calibration_file, ${ROS_HOME}/convoy/<ns>/calibration.yaml
(ROS_HOME of the running system, default ~/.ros), which the interface loads at its next start; a path
inside the convoy_tracking package is refused. A relative --out is taken under ROS_HOME. The camera's own
intrinsics (fx, principal point) come from its CameraInfo: calibrate them with Debian's camera_calibration
(`cameracalibrator.py`) and give the driver that camera_info_url; this tool calibrates the depth gain.

  ./convoy calibrate --noise [--seconds S] [--ns follower0] [--out FILE.yaml] [--sigmas K]
                     [--bag FILE.bag | --scenario FILE.yaml [--realism clean|thesis_hardware] [--seed N] [--distance M]]

The planner's breadcrumb noise, measured (issue 12, docs/sensing.md): records the breadcrumbs of a standing
target (the follower standing too) for S s of ROS time from the live <ns>/breadcrumb topic (the real robot,
or any running system), from a bag (--bag; ./convoy scenario --record writes one), or from a simulated
recording (--scenario: a copy of that scenario with its first follower standing `distance` m behind the
target on a stand, run headless with --record). Every valid crumb is taken to the odometry frame with the
<ns>/odom pose at its stamp when odometry is there (so a follower that creeps does not count as noise),
else kept in the body frame. sigma = sqrt(var x + var y) of the crumbs (the radius the uniqueness test of
Eq 4.8 compares; the thesis's Sec 4.2: sigma ~1.7 cm, 3 sigma = 5 cm) and the planner's
uniqueness_radius_m = K sigma (K = 3) go into FILE.yaml, which the planner loads after its config
(follower.launch planner_noise_file:=FILE.yaml). Default FILE: ${ROS_HOME}/convoy/<ns>/noise.yaml.
"""
import argparse
import math
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
MIN_CRUMBS = 10           # fewer valid crumbs: no estimate (the std of 10 samples is already +-25 %)
WARMUP_S = 3.0            # crumbs of the first seconds of a simulated recording are left out (acquisition, auto-exposure)
MAX_RADIUS_M = 5.0        # the planner's range of uniqueness_radius_m (planner_params.cpp)


def scatter(points):
    """sqrt(var x + var y) of [(x, y)], the n - 1 variance, m; per axis (sx, sy)."""
    n = len(points)
    mx = sum(p[0] for p in points) / n
    my = sum(p[1] for p in points) / n
    vx = sum((p[0] - mx) ** 2 for p in points) / (n - 1)
    vy = sum((p[1] - my) ** 2 for p in points) / (n - 1)
    return math.sqrt(vx + vy), math.sqrt(vx), math.sqrt(vy)


def robust_scatter(points):
    """The same radius from 1.4826 MAD per axis (the std of normal data; one outlier does not dominate), m."""
    def median(v):
        v = sorted(v)
        n = len(v)
        return v[n // 2] if n % 2 else 0.5 * (v[n // 2 - 1] + v[n // 2])
    s2 = 0.0
    for axis in (0, 1):
        v = [p[axis] for p in points]
        m = median(v)
        s2 += (1.4826 * median([abs(x - m) for x in v])) ** 2
    return math.sqrt(s2)


def yaw_of(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def to_odom(crumbs, odom):
    """crumbs [(t, x, y)] in the body frame -> [(x, y)] in odom with the odometry pose [(t, x, y, yaw)] nearest
    in time (sorted by t); the odometry's travel over the recording, m."""
    import bisect
    ts = [o[0] for o in odom]
    out = []
    for t, x, y in crumbs:
        i = bisect.bisect_left(ts, t)
        if i > 0 and (i == len(ts) or t - ts[i - 1] < ts[i] - t):
            i -= 1
        _, ox, oy, oyaw = odom[i]
        c, s = math.cos(oyaw), math.sin(oyaw)
        out.append((ox + c * x - s * y, oy + s * x + c * y))
    travel = sum(math.hypot(b[1] - a[1], b[2] - a[2]) for a, b in zip(odom, odom[1:]))
    return out, travel


def crumb_of(msg):
    """(t, x, y) of a valid, finite breadcrumb message, else None."""
    p = msg.position
    if not msg.valid or not all(math.isfinite(v) for v in (p.x, p.y)):
        return None
    return (msg.header.stamp.to_sec(), p.x, p.y)


def odom_of(msg):
    p = msg.pose.pose
    return (msg.header.stamp.to_sec(), p.position.x, p.position.y, yaw_of(p.orientation))


def read_bag(path, ns):
    """Valid crumbs [(t, x, y)] and odometry [(t, x, y, yaw)] of namespace ns in the bag."""
    import rosbag
    crumb_topic, odom_topic = "/%s/breadcrumb" % ns, "/%s/odom" % ns
    crumbs, odom, invalid = [], [], 0
    try:
        bag = rosbag.Bag(path)
    except Exception as e:  # rosbag raises its own and OS errors
        sys.exit("calibrate --noise: cannot read the bag %s: %s" % (path, e))
    with bag:
        for topic, msg, _ in bag.read_messages(topics=[crumb_topic, odom_topic]):
            if topic == crumb_topic:
                c = crumb_of(msg)
                if c is None:
                    invalid += 1
                else:
                    crumbs.append(c)
            else:
                odom.append(odom_of(msg))
    odom.sort()
    return crumbs, odom, invalid, "bag %s (%s)" % (path, crumb_topic)


def record_live(ns, seconds, timeout_s):
    """Valid crumbs and odometry of the running system over `seconds` of ROS time."""
    import rospy
    from convoy_msgs.msg import Breadcrumb
    from nav_msgs.msg import Odometry
    rospy.init_node("calibrate_noise", anonymous=True, disable_signals=True)
    crumbs, odom, invalid = [], [], [0]

    def on_crumb(m):
        c = crumb_of(m)
        if c is None:
            invalid[0] += 1
        else:
            crumbs.append(c)
    topic = "/%s/breadcrumb" % ns
    rospy.Subscriber(topic, Breadcrumb, on_crumb, queue_size=100)
    rospy.Subscriber("/%s/odom" % ns, Odometry, lambda m: odom.append(odom_of(m)), queue_size=1000)
    start_wall = time.monotonic()
    while not rospy.is_shutdown() and rospy.get_time() == 0.0 and time.monotonic() - start_wall < timeout_s:
        time.sleep(0.05)  # a simulated /clock not started yet
    t0 = rospy.get_time()
    print("calibrate --noise: recording %s for %.0f s (ROS time); keep the target and the follower still" % (topic, seconds))
    while not rospy.is_shutdown() and rospy.get_time() - t0 < seconds:
        if time.monotonic() - start_wall > timeout_s + 10.0 * seconds and not crumbs:
            break  # nothing arrives (no clock, no tracker): report below
        time.sleep(0.05)
    rospy.signal_shutdown("done")
    odom.sort()
    return list(crumbs), odom, invalid[0], "live %s" % topic


def standing_scenario(src, dst, distance_m, seconds, realism, seed):
    """A copy of scenario src: its first follower only, standing distance_m behind the target on a stand
    (no hand-held jitter), which stands for the whole run."""
    import yaml
    with open(src) as f:
        s = yaml.safe_load(f)
    if not isinstance(s, dict) or not s.get("followers"):
        sys.exit("calibrate --noise: %s is not a scenario with followers" % src)
    f0 = dict(s["followers"][0])
    st = f0.get("start", {"x": 0.0, "y": 0.0, "yaw": 0.0})
    x, y, yaw = float(st.get("x", 0.0)), float(st.get("y", 0.0)), float(st.get("yaw", 0.0))
    f0["follow_distance"] = distance_m  # already where it should be: it stands
    s["followers"] = [f0]
    s["name"] = "%s_noise" % s.get("name", "scenario")
    s["duration_s"] = seconds + WARMUP_S
    s["leader"]["start"] = {"x": x + distance_m * math.cos(yaw), "y": y + distance_m * math.sin(yaw), "yaw": yaw}
    s["leader"]["path"] = [{"stop": seconds + WARMUP_S + 1.0}]
    s.pop("target_jitter", None)  # a stand, not a hand
    s.pop("obstacles", None)
    if realism:
        s["realism"] = realism
    if seed is not None:
        s["seed"] = seed
    with open(dst, "w") as f:
        yaml.safe_dump(s, f, default_flow_style=None)


def record_scenario(a):
    out = tempfile.mkdtemp(prefix="calibrate_noise_")
    scen = os.path.join(out, "standing.yaml")
    standing_scenario(a.scenario, scen, a.distance, a.seconds, a.realism, a.seed)
    runner = os.path.join(HERE, "run_scenario.py")
    print("calibrate --noise: simulated recording, %s (%s camera), %.0f s, in %s" % (
        os.path.basename(a.scenario), a.realism or "the file's", a.seconds, out), flush=True)
    rc = subprocess.call(["/usr/bin/python3", runner, scen, "--out", out, "--record", "--no-plot"],
                         stdout=subprocess.DEVNULL)
    if rc != 0:
        sys.exit("calibrate --noise: the simulated recording failed (%s)" % os.path.join(out, "roslaunch.log"))
    ns = a.ns.strip("/")
    crumbs, odom, invalid, _ = read_bag(os.path.join(out, "run.bag"), ns)
    crumbs = [c for c in crumbs if c[0] >= WARMUP_S]
    return crumbs, odom, invalid, "simulated recording of %s (%s)" % (os.path.basename(a.scenario), a.realism or "file's camera")


def noise_main(a):
    ns = a.ns.strip("/")
    if not a.seconds > 0 or not a.sigmas > 0 or not a.distance > 0.3:
        sys.exit("calibrate --noise: need --seconds > 0, --sigmas > 0 and --distance > 0.3 m")
    if a.bag and a.scenario:
        sys.exit("calibrate --noise: --bag or --scenario, not both")
    if a.bag:
        crumbs, odom, invalid, source = read_bag(a.bag, ns)
    elif a.scenario:
        crumbs, odom, invalid, source = record_scenario(a)
    else:
        crumbs, odom, invalid, source = record_live(ns, a.seconds, a.timeout)
    if len(crumbs) < MIN_CRUMBS:
        sys.exit("calibrate --noise: %d valid breadcrumbs from %s (%d invalid), need >= %d: is the target in view "
                 "and the tracker running?" % (len(crumbs), source, invalid, MIN_CRUMBS))
    if odom:
        points, travel = to_odom(crumbs, odom)
        frame = "odom"
    else:
        points, travel = [(c[1], c[2]) for c in crumbs], float("nan")
        frame = "body (no odometry)"
    sigma, sx, sy = scatter(points)
    robust = robust_scatter(points)
    radius = a.sigmas * sigma
    if not math.isfinite(radius) or radius > MAX_RADIUS_M:
        sys.exit("calibrate --noise: sigma %.4f m gives a uniqueness radius of %.3f m, outside the planner's [0, %g] m: "
                 "the target or the follower moved?" % (sigma, radius, MAX_RADIUS_M))
    span = crumbs[-1][0] - crumbs[0][0]
    lines = [
        "# ./convoy calibrate --noise (docs/sensing.md): the planner's breadcrumb noise, measured %s" % time.strftime(
            "%Y-%m-%d %H:%M:%S UTC", time.gmtime()),
        "# source: %s; %d valid breadcrumbs over %.1f s (%d invalid), in the %s frame" % (
            source, len(crumbs), span, invalid, frame),
        "# scatter sigma = sqrt(var x + var y) = %.4f m (x %.4f m, y %.4f m; robust 1.4826 MAD %.4f m)%s" % (
            sigma, sx, sy, robust, "" if not math.isfinite(travel) else "; the follower's odometry moved %.3f m" % travel),
        "breadcrumb_sigma_m: %.5f     # the measured sigma, m (for the record: the planner reads the radius)" % sigma,
        "uniqueness_radius_m: %.5f    # %g sigma: a crumb this close to the last accepted one is not unique, m (Eq 4.8)"
        % (radius, a.sigmas),
    ]
    out = a.out
    if not out:
        out = os.path.join(os.environ.get("ROS_HOME", os.path.expanduser("~/.ros")), "convoy", ns, "noise.yaml")
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(l.lstrip("# ") for l in lines[1:3]))
    print("breadcrumb sigma: %.2f cm -> uniqueness_radius_m %.4f m (%g sigma); written to %s" % (
        100.0 * sigma, radius, a.sigmas, out))
    print("load it with: follower.launch planner_noise_file:=%s" % os.path.abspath(out))
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--noise", action="store_true", help="measure the breadcrumb noise of a standing target instead "
                                                         "(the planner's uniqueness radius)")
    ap.add_argument("--seconds", type=float, default=60.0, help="--noise: recording length, s of ROS time")
    ap.add_argument("--sigmas", type=float, default=3.0, help="--noise: uniqueness_radius_m = this many sigma")
    ap.add_argument("--bag", default="", help="--noise: read the breadcrumbs from this bag instead")
    ap.add_argument("--scenario", default="", help="--noise: a simulated recording of this scenario's camera instead")
    ap.add_argument("--realism", default="", help="--noise --scenario: the camera profile (clean|thesis_hardware)")
    ap.add_argument("--seed", type=int, default=None, help="--noise --scenario: the scenario's seed")
    ap.add_argument("--distance", type=float, default=1.5, help="--noise --scenario: the target this far ahead, m")
    ap.add_argument("--depth", type=float, default=None, help="known depth D, m (> 0)")
    ap.add_argument("--lateral", type=float, default=0.0, help="known lateral offset X (camera x, right +), m")
    ap.add_argument("--frames", type=int, default=30, help="frames to average")
    ap.add_argument("--ns", default="follower0", help="the follower's namespace")
    ap.add_argument("--out", default="", help="YAML to write (default: the interface's user_calibration_file, "
                                              "under ROS_HOME)")
    ap.add_argument("--timeout", type=float, default=10.0, help="wait this long for the service, s")
    a = ap.parse_args()
    if a.noise:
        return noise_main(a)
    if a.depth is None or not a.depth > 0 or a.frames <= 0:
        sys.exit("calibrate: need --depth > 0 and --frames > 0")
    import rospy
    from convoy_msgs.srv import Calibrate
    name = "/%s/calibrate" % a.ns.strip("/")
    try:
        rospy.wait_for_service(name, timeout=a.timeout)
    except (rospy.ROSException, rospy.ROSInterruptException) as e:
        sys.exit("calibrate: service %s not available (%s); is the interface running?" % (name, e))
    res = rospy.ServiceProxy(name, Calibrate)(depth_m=a.depth, lateral_m=a.lateral, num_frames=a.frames,
                                              output_file=a.out)
    print("success: %s\nmessage: %s\nfocal_length_px: %.3f\ndepth_gain: %.4f\nframes_used: %d"
          % (res.success, res.message, res.focal_length_px, res.depth_gain, res.frames_used))
    return 0 if res.success else 1


if __name__ == "__main__":
    sys.exit(main())
