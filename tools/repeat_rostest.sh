#!/usr/bin/env bash
# Runs one rostest N times, each with its own ROS_HOME / ROS_LOG_DIR, and counts the failures: the
# evidence for "this test does not flake" (or the way to catch one). A run's logs are kept in
# OUT/<k>/ (the nodes' output, the rostest log, the results); a manager that crashed shows as
# "process has died ... exit code -11" in OUT/<k>/log/rostest-*.log.
#
#   tools/repeat_rostest.sh PKG FILE.test [N=10] [OUT=/tmp/repeat_rostest]
#   e.g. tools/repeat_rostest.sh convoy_tracking bad_input.test 20
#
# Needs a built workspace (./convoy setup). Run it beside a busy machine to see what load does.

if [ $# -lt 2 ]; then
  sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
fi
pkg=$1 test=$2 n=${3:-10} out=${4:-/tmp/repeat_rostest}
root=$(cd "$(dirname "$0")/.." && pwd)
export PATH=/usr/bin:$PATH
# shellcheck disable=SC1091
source "$root/.build/devel/setup.bash"
failed=0
for k in $(seq 1 "$n"); do
  d=$out/$k
  rm -rf "$d" && mkdir -p "$d/home" "$d/log"
  start=$SECONDS
  ROS_HOME=$d/home ROS_LOG_DIR=$d/log rostest --results-base-dir "$d/results" "$pkg" "$test" > "$d/out.txt" 2>&1
  rc=$?
  died=$(grep -ho "process has died \[pid [0-9]*, exit code -*[0-9]*" "$d"/log/rostest-*.log 2>/dev/null | grep -c "exit code -" || true)
  [ "$rc" -ne 0 ] && failed=$((failed + 1))
  echo "run $k/$n: $([ "$rc" -eq 0 ] && echo passed || echo FAILED) in $((SECONDS - start)) s, processes killed by a signal: $died"
done
echo "$pkg $test: $failed of $n runs failed (logs in $out)"
[ "$failed" -eq 0 ]
