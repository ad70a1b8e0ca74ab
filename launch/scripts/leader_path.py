#!/usr/bin/env python3
"""Drive a leader along a path, open loop (leader_path_core.py says why open loop is enough).

Publishes geometry_msgs/Twist on `cmd_vel` (remap it onto the base: p2os cmd_vel, RosAria
RosAria/cmd_vel, the simulator /leader/cmd_vel) at ~rate_hz on ROS time (sim time in a simulation):
zero for ~start_delay_s, each segment's (v, omega) for its duration, then zero; zero on shutdown.

Parameters: ~path (list, docs/scenarios.md leader.path format), ~start_delay_s (5), ~rate_hz (20),
~accel_mps2 (0.25, the simulated leader's ramp) and ~yaw_accel_radps2 (1.0): the commands change at
most this fast (0: steps), ~wait_for_subscriber (true: the clock of the path starts once the base
subscribes).
"""
import os
import sys

import rospy
from geometry_msgs.msg import Twist

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import leader_path_core as core  # noqa: E402  (beside this script, devel and install)


def twist(v, w):
    msg = Twist()
    msg.linear.x = v
    msg.angular.z = w
    return msg


def main():
    rospy.init_node("leader_path")
    try:
        sched = core.schedule(rospy.get_param("~path", []))
    except core.PathError as e:
        rospy.logfatal("leader_path: %s" % e)
        sys.exit(2)
    delay = float(rospy.get_param("~start_delay_s", 5.0))
    rate_hz = float(rospy.get_param("~rate_hz", 20.0))
    if not rate_hz > 0:
        rospy.logfatal("leader_path: ~rate_hz must be > 0, got %g" % rate_hz)
        sys.exit(2)
    accel = float(rospy.get_param("~accel_mps2", 0.25))
    yaw_accel = float(rospy.get_param("~yaw_accel_radps2", 1.0))
    pub = rospy.Publisher("cmd_vel", Twist, queue_size=1)
    rospy.on_shutdown(lambda: pub.publish(twist(0.0, 0.0)))
    rate = rospy.Rate(rate_hz)
    while not rospy.is_shutdown() and rospy.Time.now().is_zero():  # sim time: wait for the clock
        rospy.sleep(0.01)
    if rospy.get_param("~wait_for_subscriber", True):
        while not rospy.is_shutdown() and pub.get_num_connections() == 0:
            rospy.sleep(0.05)
    start = rospy.Time.now() + rospy.Duration.from_sec(delay)
    rospy.loginfo("leader_path: %d segments, %.1f s, starting in %.1f s on %s" % (
        len(sched), core.duration(sched), delay, pub.resolved_name))
    announced = False
    v, w, last = 0.0, 0.0, rospy.Time.now()
    while not rospy.is_shutdown():
        now = rospy.Time.now()
        dt = max(0.0, (now - last).to_sec())
        last = now
        v_target, w_target, done = core.command_at(sched, (now - start).to_sec())
        v = core.slew(v, v_target, accel * dt)
        w = core.slew(w, w_target, yaw_accel * dt)
        pub.publish(twist(v, w))
        if done and not announced:
            rospy.loginfo("leader_path: path done, holding zero")
            announced = True
        try:
            rate.sleep()
        except rospy.ROSInterruptException:
            break


if __name__ == "__main__":
    main()
