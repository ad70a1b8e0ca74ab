"""The leader's path, open loop (ROS-free; leader_path.py is the node).

A path is the scenario format's list of segments (docs/scenarios.md `leader.path`):
  {straight: L, speed: v}        L m straight ahead (negative: reverse) at v m/s
  {arc: A, radius: R, speed: v}  turn by A rad (+ left, REP-103) on a circle of radius R at v m/s
  {stop: T}                      stand still T s
Each segment becomes a constant (v, omega) command held for the segment's duration, then zero.

Open loop on purpose: a follower retraces the path the leader really drove (it sees the leader, not
its plan), so the leader's base only has to drive something smooth, not exactly these primitives.
"""
import math


class PathError(ValueError):
    """One path segment is invalid; the message names it as path[i].key."""


def _number(seg, i, key, positive=False, nonzero=False, nonnegative=False):
    if key not in seg:
        raise PathError("path[%d].%s: required" % (i, key))
    v = seg[key]
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise PathError("path[%d].%s: must be a finite number, got %r" % (i, key, v))
    if positive and not v > 0:
        raise PathError("path[%d].%s: must be > 0, got %g" % (i, key, v))
    if nonzero and v == 0:
        raise PathError("path[%d].%s: must be != 0, got 0" % (i, key))
    if nonnegative and v < 0:
        raise PathError("path[%d].%s: must be >= 0, got %g" % (i, key, v))
    return float(v)


def schedule(path):
    """[(duration_s, v_mps, omega_radps)] for the path's segments, in order."""
    if not isinstance(path, list):
        raise PathError("path: must be a list of segments, got %r" % (path,))
    out = []
    for i, seg in enumerate(path):
        if not isinstance(seg, dict):
            raise PathError("path[%d]: must be a map, got %r" % (i, seg))
        kinds = [k for k in ("straight", "arc", "stop") if k in seg]
        if len(kinds) != 1:
            raise PathError("path[%d]: must have exactly one of straight, arc, stop, got %s" % (i, sorted(seg)))
        kind = kinds[0]
        allowed = {"straight": {"straight", "speed"}, "arc": {"arc", "radius", "speed"}, "stop": {"stop"}}[kind]
        extra = sorted(set(seg) - allowed)
        if extra:
            raise PathError("path[%d].%s: unknown key for a %s segment" % (i, extra[0], kind))
        if kind == "stop":
            out.append((_number(seg, i, "stop", nonnegative=True), 0.0, 0.0))
            continue
        speed = _number(seg, i, "speed", positive=True)
        if kind == "straight":
            length = _number(seg, i, "straight", nonzero=True)
            out.append((abs(length) / speed, math.copysign(speed, length), 0.0))
        else:
            angle = _number(seg, i, "arc", nonzero=True)
            radius = _number(seg, i, "radius", positive=True)
            out.append((abs(angle) * radius / speed, speed, math.copysign(speed / radius, angle)))
    return out


def command_at(sched, t):
    """(v, omega, done) at t s after the start: the segment's command, zeros and done after the end."""
    if t < 0:
        return 0.0, 0.0, False
    start = 0.0
    for duration, v, w in sched:
        if t < start + duration:
            return v, w, False
        start += duration
    return 0.0, 0.0, True


def duration(sched):
    return sum(d for d, _, _ in sched)


def slew(previous, target, max_step):
    """target, approached from previous by at most max_step (<= 0: at once). The node ramps the
    commands at the leader's acceleration limits, so that a stop is not a step even on a base that
    has none (the simulator's kinematic leader), and the followers behind see a drivable motion."""
    if max_step <= 0:
        return target
    return previous + max(-max_step, min(max_step, target - previous))
