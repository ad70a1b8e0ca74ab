#!/usr/bin/env python3
"""Enable a p2os base's motors once (p2os starts with them disabled).

Publishes state 1 on `cmd_motor_state` (latched, until a subscriber has seen it):
  - as p2os_msgs/MotorState {int32 state} when p2os_msgs is installed (a real p2os_driver robot);
  - else as std_msgs/Int32 {int32 data}, which convoy_sim's base accepts in its p2os contract.
Debian has no p2os_msgs, so the stack does not depend on it.
"""
import rospy

try:
    from p2os_msgs.msg import MotorState as Msg  # type: ignore

    def make():
        return Msg(state=1)
except ImportError:  # no p2os_msgs: the simulated p2os contract
    from std_msgs.msg import Int32 as Msg

    def make():
        return Msg(data=1)


def main():
    rospy.init_node("enable_motors")
    pub = rospy.Publisher("cmd_motor_state", Msg, queue_size=1, latch=True)
    timeout = rospy.get_param("~timeout_s", 30.0)
    start = rospy.Time.now()
    while not rospy.is_shutdown() and pub.get_num_connections() == 0:
        if timeout > 0 and (rospy.Time.now() - start).to_sec() > timeout:
            rospy.logerr("enable_motors: nobody subscribes to %s after %.0f s; motors stay disabled",
                         pub.resolved_name, timeout)
            return
        rospy.sleep(0.1)
    pub.publish(make())
    rospy.loginfo("enable_motors: sent state 1 on %s (%s)", pub.resolved_name, Msg._type)
    rospy.sleep(1.0)  # keep the latched message alive for late subscribers


if __name__ == "__main__":
    main()
