#!/usr/bin/env python3
"""bench_tracking_nodelet.py [--frames N] [--out FILE.csv] [--cases a,b,...]: the snake tracker's cost
through the nodelet (part of `./convoy bench tracking`).

Each case runs one nodelet manager (2 worker threads) with an image source and convoy_tracking's
SnakeTrackerNodelet (default parameters, ~publish_timing on) on a private ROS master, 640x480 at 30 Hz:
  pub_<encoding>       convoy_tracking/TestImagePublisherNodelet: a plate ~100 px wide (0.75 m) swaying
                       +-0.1 m, noise 2, published by shared pointer in that encoding (rgba8, bgra8, rgb8,
                       bgr8, mono8, yuv422, yuv422_yuy2; bgr8_pad64 = bgr8 rows padded by 64 bytes);
                       mono8 runs in mode `value`, auto-acquiring the plate's grey level
  image_publisher_bgr8 Debian's image_publisher nodelet playing a 640x480 MJPG video (tracking_eval
                       video: the plate 100 px wide over the distractor room) as bgr8 (what the issue ran)
  image_publisher_bgr8_overlay  the same while another process subscribes to camera/image_overlay
Per case, after a 3 s warm-up, over N frames: the thread CPU time of the tracker's image callback
(~callback_cpu: CLOCK_THREAD_CPUTIME_ID from entry to exit), the snake core's own time
(snake_state.processing_time_ms), the whole manager process's CPU per frame (sum of its threads'
/proc schedstat run time: the callback plus the source's own work, (de)serialisation and ROS overhead)
and the tracked fraction.
"""
import argparse
import csv
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
import xmlrpc.client

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BUILD = os.environ.get("CONVOY_BUILD_DIR", os.path.join(ROOT, ".build"))
EVAL = os.environ.get("CONVOY_TRACKING_EVAL", os.path.join(BUILD, "devel", "lib", "convoy_eval", "tracking_eval"))
CSV = os.path.join(ROOT, "docs", "generated", "tracking_bench_nodelet.csv")
ENCODINGS = ["rgba8", "bgra8", "rgb8", "bgr8", "mono8", "yuv422", "yuv422_yuy2", "bgr8_pad64"]
CASES = ["pub_" + e for e in ENCODINGS] + ["image_publisher_bgr8", "image_publisher_bgr8_overlay"]
FIELDS = ["case", "source", "encoding", "width", "height", "frames", "callback_cpu_median_ms",
          "callback_cpu_mean_ms", "callback_cpu_p95_ms", "core_median_ms", "manager_cpu_ms_per_frame",
          "tracked_frames", "zero_copy"]


def free_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def launch_xml(case, video):
    ns = case
    lines = ['<launch>', '  <group ns="%s">' % ns,
             '    <node pkg="nodelet" type="nodelet" name="manager" args="manager">',
             '      <param name="num_worker_threads" value="2"/>', '    </node>']
    if case.startswith("image_publisher"):
        lines += ['    <node pkg="nodelet" type="nodelet" name="camera" args="load image_publisher/image_publisher manager">',
                  '      <param name="filename" value="%s"/>' % video,
                  '      <param name="publish_rate" value="30"/>',
                  '    </node>']  # it advertises ~image_raw, ~camera_info: camera/image_raw in the namespace
    else:
        enc = case[len("pub_"):]
        pad = 0
        if enc.endswith("_pad64"):
            enc, pad = enc[:-len("_pad64")], 64
        lines += ['    <node pkg="nodelet" type="nodelet" name="pub" args="load convoy_tracking/TestImagePublisherNodelet manager">',
                  '      <param name="rate_hz" value="30"/>', '      <param name="depth_m" value="0.75"/>',
                  '      <param name="sway_m" value="0.1"/>', '      <param name="cycle_frames" value="60"/>',
                  '      <param name="noise_std" value="2.0"/>', '      <param name="encoding" value="%s"/>' % enc,
                  '      <param name="row_padding_bytes" value="%d"/>' % pad, '    </node>']
    lines += ['    <rosparam command="load" file="%s"/>' % os.path.join(ROOT, "convoy_tracking", "config", "default.yaml"),
              '    <node pkg="nodelet" type="nodelet" name="snake_tracker" args="load convoy_tracking/SnakeTrackerNodelet manager">',
              '      <param name="publish_timing" value="true"/>']
    if case == "pub_mono8":
        # grey: value only, auto-acquired from the plate's grey level ((230 + 40 + 140) / 3)
        lines += ['      <param name="mode" value="value"/>', '      <rosparam param="target_rgb">[137, 137, 137]</rosparam>',
                  '      <rosparam param="target_hsv_std">[3.0, 0.05, 0.03]</rosparam>']  # +-23 grey levels: not the 110 background
    lines += ['    </node>']
    lines += ['  </group>', '</launch>']
    return "\n".join(lines) + "\n"


def schedstat_ns(pid):
    """Sum of the run time (ns) of every thread of process pid."""
    total = 0
    for tid in os.listdir("/proc/%d/task" % pid):
        try:
            with open("/proc/%d/task/%s/schedstat" % (pid, tid)) as f:
                total += int(f.read().split()[0])
        except (OSError, ValueError, IndexError):
            pass
    return total


def percentile(v, q):
    v = sorted(v)
    return v[min(len(v) - 1, int(q * (len(v) - 1) + 0.5))] if v else float("nan")


class Collector:
    def __init__(self, rospy, case):
        from std_msgs.msg import UInt64MultiArray
        from convoy_msgs.msg import SnakeState
        self.lock = threading.Lock()
        self.cpu, self.core, self.status = [], [], []
        self.collect = False
        self.subs = []
        if case.endswith("_overlay"):  # someone watches the debug overlay from another process (rviz, rqt)
            self.subs.append(rospy.Subscriber("/%s/camera/image_overlay" % case, rospy.AnyMsg, lambda m: None,
                                              queue_size=1))
        self.subs += [rospy.Subscriber("/%s/snake_tracker/callback_cpu" % case, UInt64MultiArray, self.on_cpu, queue_size=100),
                     rospy.Subscriber("/%s/snake_state" % case, SnakeState, self.on_state, queue_size=100)]

    def on_cpu(self, m):
        with self.lock:
            if self.collect and len(m.data) == 2:
                self.cpu.append(m.data[1] * 1e-6)

    def on_state(self, s):
        with self.lock:
            if self.collect:
                self.core.append(s.processing_time_ms)
                self.status.append(s.status)

    def count(self):
        with self.lock:
            return len(self.cpu)

    def close(self):
        for s in self.subs:
            s.unregister()


def manager_pid(case):
    import rosgraph
    master = rosgraph.Master("/bench_tracking_nodelet")
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline:
        try:
            api = master.lookupNode("/%s/manager" % case)
            if api:
                code, _, pid = xmlrpc.client.ServerProxy(api).getPid("/bench_tracking_nodelet")
                if code == 1:
                    return pid
        except Exception:
            pass
        time.sleep(0.2)
    return None


def run_case(rospy, case, frames, video, tmp, env):
    path = os.path.join(tmp, case + ".launch")
    with open(path, "w") as f:
        f.write(launch_xml(case, video))
    log = open(os.path.join(tmp, case + ".log"), "w")
    proc = subprocess.Popen(["roslaunch", path], env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
    col = Collector(rospy, case)
    row = {"case": case, "source": "image_publisher (MJPG video, by reference)" if case.startswith("image_publisher")
           else "TestImagePublisherNodelet (by pointer)", "width": 640, "height": 480}
    enc = "bgr8" if case.startswith("image_publisher") else case[len("pub_"):]
    row["encoding"] = enc
    try:
        pid = manager_pid(case)
        if pid is None:
            raise RuntimeError("manager of %s did not come up (log %s)" % (case, log.name))
        # warm-up: wait for the first frame (the acquisition), then 3 s more (first allocations)
        with col.lock:
            col.collect = True
        deadline = time.monotonic() + 30
        while col.count() == 0 and time.monotonic() < deadline:
            time.sleep(0.1)
        time.sleep(3.0)
        with col.lock:
            col.cpu, col.core, col.status = [], [], []
            col.collect = True
        cpu0 = schedstat_ns(pid)
        deadline = time.monotonic() + frames / 30.0 * 3 + 20
        while col.count() < frames and time.monotonic() < deadline:
            time.sleep(0.05)
        cpu1 = schedstat_ns(pid)
        with col.lock:
            col.collect = False
            n = len(col.cpu)
            cpu, core, status = list(col.cpu), list(col.core), list(col.status)
        if n == 0:
            raise RuntimeError("%s: no frames (log %s)" % (case, log.name))
        row.update(frames=n, manager_cpu_ms_per_frame="%.4f" % ((cpu1 - cpu0) * 1e-6 / n))
        if cpu:
            row.update(callback_cpu_median_ms="%.4f" % percentile(cpu, 0.5),
                       callback_cpu_mean_ms="%.4f" % (sum(cpu) / len(cpu)),
                       callback_cpu_p95_ms="%.4f" % percentile(cpu, 0.95),
                       core_median_ms="%.4f" % percentile(core, 0.5) if core else "",
                       tracked_frames=sum(1 for s in status if s == 1))
        row["zero_copy"] = diag_zero_copy(rospy, case)
    finally:
        col.close()
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGINT)
            try:
                proc.wait(timeout=15)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait()
        log.close()
    return row


def diag_zero_copy(rospy, case):
    """The tracker's own diagnostic value 'zero copy' (or its in-place statement), from /diagnostics."""
    from diagnostic_msgs.msg import DiagnosticArray
    try:
        deadline = time.monotonic() + 3.0
        while time.monotonic() < deadline:
            m = rospy.wait_for_message("/diagnostics", DiagnosticArray, timeout=3.0)
            for st in m.status:
                if case in st.name or "snake_tracker" in st.hardware_id:
                    for kv in st.values:
                        if kv.key == "zero copy":
                            return kv.value
    except rospy.ROSException:
        pass
    return ""


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--frames", type=int, default=300, help="frames measured per case (after the warm-up)")
    ap.add_argument("--out", default=CSV)
    ap.add_argument("--cases", default=",".join(CASES))
    a = ap.parse_args(argv)
    cases = [c for c in a.cases.split(",") if c]
    unknown = [c for c in cases if c not in CASES]
    if unknown:
        sys.exit("bench_tracking_nodelet: unknown case(s) %s (known: %s)" % (",".join(unknown), ",".join(CASES)))
    tmp = tempfile.mkdtemp(prefix="convoy-bench-nodelet-")
    port = free_port()
    env = dict(os.environ, ROS_HOME=tmp, ROS_LOG_DIR=os.path.join(tmp, "log"),
               ROS_MASTER_URI="http://127.0.0.1:%d" % port, ROS_IP="127.0.0.1")
    env["PATH"] = "/usr/bin:/bin:" + env.get("PATH", "")
    os.environ.update(env)
    video = os.path.join(tmp, "plate.avi")
    if any(c.startswith("image_publisher") for c in cases):
        if subprocess.call([EVAL, "video", "--out", video, "--frames", "300", "--plate-px", "100"],
                           stdout=subprocess.DEVNULL) != 0:
            sys.exit("bench_tracking_nodelet: tracking_eval video failed")
    core = subprocess.Popen(["roscore", "-p", str(port)], env=env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.STDOUT, start_new_session=True)
    rows = []
    try:
        import rospy
        import rosgraph
        deadline = time.monotonic() + 30
        while not rosgraph.is_master_online():
            if time.monotonic() > deadline:
                sys.exit("bench_tracking_nodelet: roscore did not start")
            time.sleep(0.2)
        rospy.init_node("bench_tracking_nodelet", disable_signals=True)
        print("%-22s %-12s %12s %12s %12s %12s %10s %8s" % ("case", "encoding", "cb med ms", "cb p95 ms", "core ms",
                                                             "manager ms", "tracked", "frames"))
        for c in cases:
            r = run_case(rospy, c, a.frames, video, tmp, env)
            rows.append(r)
            print("%-22s %-12s %12s %12s %12s %12s %10s %8s" % (
                c, r["encoding"], r.get("callback_cpu_median_ms", "-"), r.get("callback_cpu_p95_ms", "-"),
                r.get("core_median_ms", "-"), r.get("manager_cpu_ms_per_frame", "-"), r.get("tracked_frames", "-"),
                r.get("frames", "-")), flush=True)
    finally:
        os.killpg(core.pid, signal.SIGINT)
        try:
            core.wait(timeout=15)
        except subprocess.TimeoutExpired:
            os.killpg(core.pid, signal.SIGKILL)
        if os.environ.get("CONVOY_KEEP_BENCH_DIR"):
            print("kept %s" % tmp)
        else:
            shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    with open(a.out, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS)
        w.writeheader()
        for r in rows:
            w.writerow({k: r.get(k, "") for k in FIELDS})
    print("wrote %s" % a.out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
