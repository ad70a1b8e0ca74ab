#!/usr/bin/env python3
"""The pan controller's commands to a Canon VC-C4 on p2os_driver, and the pan back into tf (docs/pan.md).

Subscribes `pan/command` (sensor_msgs/JointState: position[0], the absolute pan in rad, + left) and
publishes on p2os_driver's `ptz_control`:
  - p2os_msgs/PTZState {int32 pan, tilt, zoom; bool relative} (pan in whole degrees, absolute, tilt and
    zoom 0) when p2os_msgs is installed (a real p2os robot);
  - else std_msgs/Int32 {data: pan in degrees} (no p2os_msgs on Debian: the stack does not depend on
    it, as enable_motors.py).
The pan goes into tf as ~base_frame -> ~pan_frame (translation ~pan_axis "x y z", m) from p2os's
`ptz_state` feedback where p2os_msgs exists (stamped on arrival: p2os does not stamp it), else from the
commanded angle (stamped with the command).
Sign: VC-C4 pan is taken + left (CCW from above), as REP-103; set ~pan_sign -1 if a unit turns the other way.
"""
import math

import rospy
import tf2_ros
from geometry_msgs.msg import TransformStamped
from sensor_msgs.msg import JointState

try:
    from p2os_msgs.msg import PTZState as Msg  # type: ignore
    HAVE_P2OS = True
except ImportError:
    from std_msgs.msg import Int32 as Msg
    HAVE_P2OS = False


class Bridge:
    def __init__(self):
        self.base_frame = rospy.get_param("~base_frame", "base_link")
        self.pan_frame = rospy.get_param("~pan_frame", "camera_pan")
        axis = str(rospy.get_param("~pan_axis", "0.1 0 0.3")).split()
        if len(axis) != 3:
            raise ValueError("parameter ~pan_axis = %r must be \"x y z\" (m)" % " ".join(axis))
        self.axis = [float(v) for v in axis]
        self.sign = float(rospy.get_param("~pan_sign", 1.0))
        if self.sign not in (1.0, -1.0):
            raise ValueError("parameter ~pan_sign = %g must be 1 or -1" % self.sign)
        self.tf = tf2_ros.TransformBroadcaster()
        self.pub = rospy.Publisher("ptz_control", Msg, queue_size=1)
        rospy.Subscriber("pan/command", JointState, self.command, queue_size=1)
        if HAVE_P2OS:
            rospy.Subscriber("ptz_state", Msg, self.feedback, queue_size=1)
        rospy.loginfo("ptz_bridge: pan/command -> %s (%s); tf %s -> %s from %s", self.pub.resolved_name, Msg._type,
                      self.base_frame, self.pan_frame, "ptz_state" if HAVE_P2OS else "the commands")

    def command(self, msg):
        if not msg.position or not math.isfinite(msg.position[0]):
            rospy.logwarn_throttle(5.0, "ptz_bridge: pan/command without a finite position[0]: ignored")
            return
        deg = int(round(self.sign * math.degrees(msg.position[0])))
        self.pub.publish(Msg(pan=deg, tilt=0, zoom=0, relative=False) if HAVE_P2OS else Msg(data=deg))
        if not HAVE_P2OS:
            self.publish_tf(msg.header.stamp if not msg.header.stamp.is_zero() else rospy.Time.now(),
                            msg.position[0])

    def feedback(self, msg):
        self.publish_tf(rospy.Time.now(), self.sign * math.radians(msg.pan))

    def publish_tf(self, stamp, pan_rad):
        t = TransformStamped()
        t.header.stamp = stamp
        t.header.frame_id = self.base_frame
        t.child_frame_id = self.pan_frame
        t.transform.translation.x, t.transform.translation.y, t.transform.translation.z = self.axis
        t.transform.rotation.z = math.sin(0.5 * pan_rad)
        t.transform.rotation.w = math.cos(0.5 * pan_rad)
        self.tf.sendTransform(t)


def main():
    rospy.init_node("ptz_bridge")
    try:
        Bridge()
    except ValueError as e:
        rospy.logfatal("ptz_bridge: %s", e)
        return
    rospy.spin()


if __name__ == "__main__":
    main()
