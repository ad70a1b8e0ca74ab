#!/usr/bin/env python3
"""Start rviz on one follower: rviz/convoy.rviz (written for follower0) with its topics and frames
renamed, written to $ROS_HOME/convoy/rviz/<name>.rviz (rviz configs take no arguments).

    rviz_follower.py --name follower1 [--odom-frame F] [--base-frame F] [--write-only] [ROS args...]
"""
import argparse
import os
import sys

TEMPLATE_NAME = "follower0"


def follower_config(template, name, odom_frame, base_frame):
    """The template with follower0's frames and topics given to `name`. Frames first: on a robot
    they need not carry the name (p2os, RosAria: odom, base_link)."""
    text = template.replace(TEMPLATE_NAME + "/odom", odom_frame)
    text = text.replace(TEMPLATE_NAME + "/base_link", base_frame)
    return text.replace("/" + TEMPLATE_NAME + "/", "/" + name + "/")


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--name", required=True)
    ap.add_argument("--odom-frame", default=None, help="default <name>/odom")
    ap.add_argument("--base-frame", default=None, help="default <name>/base_link")
    ap.add_argument("--template", default=None, help="default: the convoy package's rviz/convoy.rviz")
    ap.add_argument("--write-only", action="store_true", help="print the config's path instead of starting rviz")
    opts, ros_args = ap.parse_known_args(argv)
    template = opts.template
    if template is None:
        import rospkg
        template = os.path.join(rospkg.RosPack().get_path("convoy"), "rviz", "convoy.rviz")
    with open(template) as f:
        text = follower_config(f.read(), opts.name, opts.odom_frame or opts.name + "/odom",
                               opts.base_frame or opts.name + "/base_link")
    out_dir = os.path.join(os.environ.get("ROS_HOME") or os.path.expanduser("~/.ros"), "convoy", "rviz")
    os.makedirs(out_dir, exist_ok=True)
    out = os.path.join(out_dir, opts.name + ".rviz")
    with open(out, "w") as f:
        f.write(text)
    if opts.write_only:
        print(out)
        return 0
    # roslaunch's __name:= / __log:= go on to rviz (ros::init reads them)
    os.execvp("rviz", ["rviz", "-d", out] + [a for a in ros_args if ":=" in a])
    return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
