#!/usr/bin/env bash
# env-loader of a convoy robot (roslaunch <machine env-loader="...">, written by `convoy fleet`):
# roslaunch runs it over ssh on the robot as `fleet_env.sh roslaunch -c ...`; it sets up the ROS
# environment of the install it lives in and runs the command in it.
#   <install>/lib/convoy_tools/fleet_env.sh -> sources <install>/setup.sh
# ROS_IP: kept when the robot's environment sets it; else the robot's own address on the route to
# the station that opened the ssh session ($SSH_CLIENT), so that the other machines reach its nodes.
# ROS_MASTER_URI needs no setting here: roslaunch gives every node the station's.
set -e
prefix="$(cd "$(dirname "$0")/../.." && pwd)"
# shellcheck disable=SC1091
. "$prefix/setup.sh"
export PATH="/usr/bin:/bin:$PATH"   # Debian's python3 before any other (pyenv's lacks the ROS modules)
if [ -z "${ROS_IP:-}" ] && [ -z "${ROS_HOSTNAME:-}" ] && [ -n "${SSH_CLIENT:-}" ]; then
  station="${SSH_CLIENT%% *}"
  ROS_IP="$(ip route get "$station" 2>/dev/null | sed -nE 's/.* src ([0-9a-fA-F.:]+).*/\1/p' | head -n 1)"
  [ -n "$ROS_IP" ] && export ROS_IP
fi
exec "$@"
