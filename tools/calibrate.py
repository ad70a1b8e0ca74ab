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
"""
import argparse
import sys


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--depth", type=float, required=True, help="known depth D, m (> 0)")
    ap.add_argument("--lateral", type=float, default=0.0, help="known lateral offset X (camera x, right +), m")
    ap.add_argument("--frames", type=int, default=30, help="frames to average")
    ap.add_argument("--ns", default="follower0", help="the follower's namespace")
    ap.add_argument("--out", default="", help="YAML to write (default: the interface's user_calibration_file, "
                                              "under ROS_HOME)")
    ap.add_argument("--timeout", type=float, default=10.0, help="wait this long for the service, s")
    a = ap.parse_args()
    if not a.depth > 0 or a.frames <= 0:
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
