#!/usr/bin/env python3
"""Run the convoy libFuzzer harnesses and report executions and findings (./convoy fuzz).

Each harness built by `./convoy fuzz` (tools/fuzz/convoy_fuzz.cmake) sits in BUILD/build/fuzz with a
description file NAME.fuzz (seed corpus directories, dictionary, maximum input length). Every
harness runs for the given seconds; libFuzzer stops at its first finding (a crash, a sanitizer
report, a broken FUZZ_CHECK invariant, an uncaught exception, a timeout, running out of memory)
and saves the input that caused it under BUILD/findings/NAME/ (BUILD/smoke/findings/NAME/ for --smoke).

Printed per harness: executions, executions per second, corpus size, the finding (if any) and the
reproducer. The exit status is 1 when any harness found something (or did not run), else 0.

--smoke: a reproducible short run for the test suite: a fixed seed, a fresh corpus in a temporary
directory started from the committed seeds only (the long runs' corpus in BUILD/corpus is not used).
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
import xml.sax.saxutils as su

# a single input taking longer than this is a hang (s); the slowest legitimate ones take < 1 s
TIMEOUT_S = 10
RSS_LIMIT_MB = 2048


def read_description(path):
    desc = {"seeds": [], "dict": "", "max_len": "4096"}
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line or line.startswith("#") or "=" not in line:
                continue
            key, value = line.split("=", 1)
            desc[key] = value.split() if key == "seeds" else value
    return desc


def classify(log, rc):
    """The kind of finding in a libFuzzer log ('' when none) and the line that says what broke."""
    patterns = [
        ("invariant", r"FUZZ_CHECK failed.*\n.*"),
        ("undefined behaviour", r"runtime error: .*"),
        ("timeout", r"ERROR: libFuzzer: timeout.*"),
        ("out of memory", r"ERROR: libFuzzer: out-of-memory.*"),
        ("memory error", r"ERROR: AddressSanitizer: .*"),
        ("leak", r"ERROR: LeakSanitizer: .*"),
        ("uncaught exception", r"terminate called after throwing.*\n.*|what\(\): .*"),
        ("crash", r"ERROR: libFuzzer: deadly signal.*"),
    ]
    for kind, pattern in patterns:
        m = re.search(pattern, log)
        if m:
            return kind, " ".join(m.group(0).split())
    if rc != 0:
        return "exit status %d" % rc, ""
    return "", ""


def stat(log, name):
    m = re.findall(r"stat::%s:\s*(\d+)" % name, log)
    return int(m[-1]) if m else None


def run_one(name, exe, desc, seconds, build, smoke, seed, runs=None):
    # the smoke run (the test suite) keeps its logs and findings apart: it may run beside a long run
    out = os.path.join(build, "smoke") if smoke else build
    findings = os.path.join(out, "findings", name)
    os.makedirs(findings, exist_ok=True)
    tmp = None
    if smoke:
        tmp = tempfile.mkdtemp(prefix="convoy-fuzz-%s." % name)
        corpus = tmp
    else:
        corpus = os.path.join(build, "corpus", name)
        os.makedirs(corpus, exist_ok=True)
    args = [exe, "-max_total_time=%d" % max(1, int(round(seconds))), "-timeout=%d" % TIMEOUT_S,
            "-rss_limit_mb=%d" % RSS_LIMIT_MB, "-max_len=%s" % desc["max_len"], "-print_final_stats=1",
            "-artifact_prefix=%s/" % findings]
    if smoke:
        args.append("-seed=%d" % seed)
    if runs:
        # a fixed number of inputs (with a fixed seed and corpus: the same inputs every run, so the
        # test suite's smoke run cannot find something one day and not the next); the seconds stay a cap
        args.append("-runs=%d" % runs)
    if desc["dict"]:
        args.append("-dict=%s" % desc["dict"])
    args.append(corpus)
    args += [d for d in desc["seeds"] if os.path.isdir(d)]
    env = dict(os.environ)
    # the harnesses carry their own sanitizer runtimes (clang, static): nothing preloaded from a
    # sanitized test run, no libraries of another build dir
    for var in ("LD_PRELOAD", "LD_LIBRARY_PATH", "ASAN_OPTIONS", "UBSAN_OPTIONS", "LSAN_OPTIONS"):
        env.pop(var, None)
    env["ASAN_OPTIONS"] = "detect_leaks=1:abort_on_error=0:symbolize=1"
    env["UBSAN_OPTIONS"] = "halt_on_error=1:print_stacktrace=1"
    logs = os.path.join(out, "logs")
    os.makedirs(logs, exist_ok=True)
    log_path = os.path.join(logs, name + ".log")
    before = set(os.listdir(findings))
    t0 = time.time()
    with open(log_path, "w") as log_file:
        rc = subprocess.call(args, stdout=log_file, stderr=subprocess.STDOUT, env=env, cwd=corpus)
    wall = time.time() - t0
    with open(log_path, errors="replace") as f:
        log = f.read()
    kind, what = classify(log, rc)
    artifacts = sorted(set(os.listdir(findings)) - before)
    corpus_size = len(os.listdir(corpus))
    if tmp:
        shutil.rmtree(tmp, ignore_errors=True)
    runs = stat(log, "number_of_executed_units")
    if runs is None:
        m = re.findall(r"#(\d+)\s", log)
        runs = int(m[-1]) if m else 0
    return {
        "name": name, "runs": runs, "exec_per_s": stat(log, "average_exec_per_sec") or 0,
        "corpus": corpus_size, "seconds": wall, "finding": kind, "what": what, "rc": rc,
        "artifacts": [os.path.join(findings, a) for a in artifacts], "log": log_path,
        "peak_rss_mb": stat(log, "peak_rss_mb") or 0, "slowest_s": stat(log, "slowest_unit_time_sec") or 0,
    }


def write_junit(path, results):
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    failures = sum(1 for r in results if r["finding"])
    with open(path, "w") as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n')
        f.write('<testsuite name="fuzz_smoke" tests="%d" failures="%d" errors="0" time="%.1f">\n'
                % (len(results), failures, sum(r["seconds"] for r in results)))
        for r in results:
            f.write('  <testcase classname="convoy.fuzz" name="%s" time="%.1f">\n' % (r["name"], r["seconds"]))
            if r["finding"]:
                msg = "%s: %s (reproducer: %s; log: %s)" % (r["finding"], r["what"], " ".join(r["artifacts"]) or "-",
                                                         r["log"])
                f.write('    <failure message=%s>%s</failure>\n' % (su.quoteattr(msg), su.escape(msg)))
            f.write('    <system-out>%s</system-out>\n' % su.escape(
                "%d executions, %d exec/s, corpus %d" % (r["runs"], r["exec_per_s"], r["corpus"])))
            f.write("  </testcase>\n")
        f.write("</testsuite>\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", required=True, help="the fuzz build dir (.build-fuzz)")
    ap.add_argument("--seconds", type=float, default=60.0, help="seconds per harness (default 60)")
    ap.add_argument("--total-seconds", type=float, help="seconds for all harnesses, split evenly (overrides --seconds)")
    ap.add_argument("--smoke", action="store_true", help="fixed seed, fresh corpus from the committed seeds")
    ap.add_argument("--seed", type=int, default=1, help="libFuzzer seed of --smoke runs")
    ap.add_argument("--runs", type=int, help="inputs per harness (with --smoke: a reproducible run); --seconds caps it")
    ap.add_argument("--junit", help="also write a JUnit XML result here (the test suite)")
    ap.add_argument("harness", nargs="*", help="harness names (default: all)")
    a = ap.parse_args()
    a.build = os.path.abspath(a.build)

    bindir = os.path.join(a.build, "build", "fuzz")
    known = sorted(f[:-5] for f in os.listdir(bindir) if f.endswith(".fuzz")) if os.path.isdir(bindir) else []
    names = a.harness or known
    unknown = [n for n in names if n not in known]
    if unknown or not names:
        print("unknown harness %s (built: %s)" % (", ".join(unknown) or "-", ", ".join(known) or "none"),
              file=sys.stderr)
        return 2
    seconds = a.total_seconds / len(names) if a.total_seconds else a.seconds
    results = []
    for n in names:
        print("[fuzz] %s: %.0f s" % (n, seconds), file=sys.stderr, flush=True)
        desc = read_description(os.path.join(bindir, n + ".fuzz"))
        results.append(run_one(n, os.path.join(bindir, n), desc, seconds, a.build, a.smoke, a.seed, a.runs))

    print("%-24s %12s %9s %8s %7s  %s" % ("harness", "executions", "exec/s", "corpus", "seconds", "finding"))
    for r in results:
        print("%-24s %12d %9d %8d %7.0f  %s" % (r["name"], r["runs"], r["exec_per_s"], r["corpus"], r["seconds"],
                                              r["finding"] or "none"))
    found = [r for r in results if r["finding"]]
    for r in found:
        print("\n%s: %s\n  %s\n  reproduce: %s %s\n  log: %s" % (
            r["name"], r["finding"], r["what"], os.path.join(bindir, r["name"]), " ".join(r["artifacts"]) or "(no input saved)",
            r["log"]))
    print("fuzz: %d harnesses, %d executions, %d with findings" % (len(results), sum(r["runs"] for r in results),
                                                                   len(found)))
    if a.junit:
        write_junit(a.junit, results)
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
