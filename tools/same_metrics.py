#!/usr/bin/python3
"""same_metrics.py A/metrics.json B/metrics.json [...]: exit 0 when every run gave the same metrics.

Host timing is left out (wall_duration_s, real_time_factor, pipeline_ms, stage_cpu_ms: they measure
the computer, not the simulation); every other value must be identical, bit for bit as printed.
Prints the first differences otherwise (exit 1). Used by the lock-step determinism rostest and by
./convoy sweep --repeat.
"""
import json
import sys

HOST_KEYS = {"wall_duration_s", "real_time_factor", "pipeline_ms", "stage_cpu_ms"}


def strip(value):
    """The metrics without the host's timing."""
    if isinstance(value, dict):
        return {k: strip(v) for k, v in value.items() if k not in HOST_KEYS}
    if isinstance(value, list):
        return [strip(v) for v in value]
    return value


def differences(a, b, path=""):
    if isinstance(a, dict) and isinstance(b, dict):
        for k in sorted(set(a) | set(b)):
            if k not in a or k not in b:
                yield "%s.%s: only in one run" % (path, k)
            else:
                yield from differences(a[k], b[k], "%s.%s" % (path, k))
    elif isinstance(a, list) and isinstance(b, list) and len(a) == len(b):
        for i, (x, y) in enumerate(zip(a, b)):
            yield from differences(x, y, "%s[%d]" % (path, i))
    elif a != b:
        yield "%s: %r vs %r" % (path or "(top)", a, b)


def main(paths):
    if len(paths) < 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    runs = []
    for p in paths:
        with open(p) as f:
            runs.append(strip(json.load(f)))
    bad = 0
    for p, r in zip(paths[1:], runs[1:]):
        diff = list(differences(runs[0], r))
        if diff:
            bad += 1
            print("%s differs from %s in %d value(s):" % (p, paths[0], len(diff)))
            for d in diff[:20]:
                print("  " + d)
    if not bad:
        print("same metrics in all %d runs (host timing aside)" % len(paths))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
