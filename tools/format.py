#!/usr/bin/env python3
"""format.py [--check] [--junit FILE] [FILE...]

The tree's C++ formatter: clang-format (Debian's clang-format-14) with the repository's .clang-format
(ROS style: Allman braces, 2-space indent, 120 columns; comments and string literals are left as
written). Without --check it rewrites every C++ file of the repository in place (./convoy format);
with --check it changes nothing and fails, naming each file and its first differing line, when a file
is not formatted (the test suite runs it: ./convoy test). FILE... limits it to those files.

Formatting changes whitespace only; --same-tokens A B checks that for two trees (every C++ file equal
once all whitespace outside string literals is removed).
"""
import argparse
import os
import shutil
import subprocess
import sys
import time
import xml.sax.saxutils as su

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXTS = (".cpp", ".h", ".hpp", ".cc")
CANDIDATES = ("clang-format-14", "clang-format")


def find_clang_format():
    for c in CANDIDATES:
        p = shutil.which(c)
        if p:
            return p
    sys.exit("format.py: clang-format not found (apt install clang-format-14; tools/apt-packages.txt lists it)")


def cpp_files(root):
    """The repository's C++ files: git's list when it is a checkout, else a walk without build dirs."""
    try:
        out = subprocess.run(["git", "-C", root, "ls-files", "-z"], check=True, capture_output=True).stdout
        files = [f for f in out.decode().split("\0") if f.endswith(EXTS)]
        if files:
            return sorted(files)
    except (OSError, subprocess.CalledProcessError):
        pass
    files = []
    for d, dirs, names in os.walk(root):
        dirs[:] = [x for x in dirs if not x.startswith(".")]
        files += [os.path.relpath(os.path.join(d, n), root) for n in names if n.endswith(EXTS)]
    return sorted(files)


def first_difference(a, b):
    al, bl = a.splitlines(), b.splitlines()
    for i, (x, y) in enumerate(zip(al, bl)):
        if x != y:
            return i + 1, x, y
    n = min(len(al), len(bl))
    return n + 1, (al[n] if n < len(al) else ""), (bl[n] if n < len(bl) else "")


def check(cf, files):
    """[(file, message or None)] for every file."""
    results = []
    for f in files:
        path = os.path.join(ROOT, f)
        with open(path, encoding="utf-8") as fh:
            text = fh.read()
        out = subprocess.run([cf, "--style=file", "--assume-filename=" + path], input=text, capture_output=True,
                             text=True, cwd=ROOT)
        if out.returncode != 0:
            results.append((f, "clang-format failed: " + out.stderr.strip()))
        elif out.stdout != text:
            line, was, want = first_difference(text, out.stdout)
            results.append((f, "not formatted: line %d is\n  %r\nclang-format wants\n  %r\n(./convoy format)"
                            % (line, was, want)))
        else:
            results.append((f, None))
    return results


def write_junit(path, results, seconds):
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    bad = [r for r in results if r[1]]
    with open(path, "w") as fh:
        fh.write('<?xml version="1.0" encoding="UTF-8"?>\n')
        fh.write('<testsuite name="format_check" tests="1" failures="%d" errors="0" time="%.1f">\n'
                 % (1 if bad else 0, seconds))
        fh.write('  <testcase classname="convoy.format" name="every_cpp_file_formatted" time="%.1f">\n' % seconds)
        if bad:
            msg = "%d of %d C++ files not formatted" % (len(bad), len(results))
            fh.write('    <failure message=%s>%s</failure>\n'
                     % (su.quoteattr(msg), su.escape("\n\n".join("%s: %s" % r for r in bad))))
        fh.write('    <system-out>%s</system-out>\n' % su.escape("%d files checked" % len(results)))
        fh.write("  </testcase>\n</testsuite>\n")


def strip_ws(text):
    """The text without whitespace outside string and character literals (comments: without any)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i) or text.startswith("/*", i):
            j = text.find("\n" if c == "/" and text[i + 1] == "/" else "*/", i + 2)
            j = n if j < 0 else j
            out.append("".join(text[i:j].split()))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(text[i:j + 1])
            i = j + 1
        elif c.isspace():
            i += 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def same_tokens(a, b):
    fa, fb = set(cpp_files(a)), set(cpp_files(b))
    bad = sorted(fa ^ fb)
    for f in sorted(fa & fb):
        with open(os.path.join(a, f), encoding="utf-8") as x, open(os.path.join(b, f), encoding="utf-8") as y:
            if strip_ws(x.read()) != strip_ws(y.read()):
                bad.append(f)
    for f in bad:
        print("differs beyond whitespace: " + f)
    print("%d C++ files compared, %d differ beyond whitespace" % (len(fa | fb), len(bad)))
    return 1 if bad else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--check", action="store_true", help="change nothing; fail when a file is not formatted")
    ap.add_argument("--junit", help="with --check: also write a JUnit XML result here (the test suite)")
    ap.add_argument("--same-tokens", nargs=2, metavar=("TREE_A", "TREE_B"),
                    help="check that two trees' C++ files differ in whitespace only")
    ap.add_argument("files", nargs="*", help="only these files (relative to the repository)")
    a = ap.parse_args()
    if a.same_tokens:
        return same_tokens(*a.same_tokens)
    cf = find_clang_format()
    files = a.files or cpp_files(ROOT)
    if not a.check:
        subprocess.run([cf, "-i", "--style=file"] + [os.path.join(ROOT, f) for f in files], check=True, cwd=ROOT)
        print("formatted %d C++ files with %s" % (len(files), cf))
        return 0
    t0 = time.time()
    results = check(cf, files)
    if a.junit:
        write_junit(a.junit, results, time.time() - t0)
    bad = [r for r in results if r[1]]
    for f, msg in bad:
        print("%s: %s" % (f, msg))
    print("%d C++ files checked, %d not formatted" % (len(results), len(bad)))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
