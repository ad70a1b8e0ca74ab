#!/usr/bin/env bash
# Take an rviz screenshot of a running scenario under Xvfb (headless machines).
#   bash tools/rviz_screenshot.sh SCENARIO.yaml OUT.png [SIM_SECONDS_BEFORE_SHOT] [extra run_scenario args...]
# Starts Xvfb on a free display, runs the scenario with --rviz, waits until the given sim time
# (default 40 s), grabs the rviz window with ImageMagick's `import`, and lets the run finish.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
scenario="$1"; out="$2"; at="${3:-40}"; shift 3 || shift $#
export PATH=/usr/bin:$PATH LIBGL_ALWAYS_SOFTWARE=1
disp=":$((90 + RANDOM % 100))"
Xvfb "$disp" -screen 0 1280x800x24 -nolisten tcp >/dev/null 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null || true' EXIT
export DISPLAY="$disp"
sleep 1
run_dir="$(mktemp -d /tmp/convoy-shot.XXXXXX)"
# shellcheck disable=SC1091
set +u; source "$ROOT/.build/devel/setup.bash"; set -u
/usr/bin/python3 "$ROOT/tools/run_scenario.py" "$scenario" --out "$run_dir" --rviz --no-plot "$@" &
run=$!
# wait for the recorder's progress file to pass the requested sim time
while kill -0 $run 2>/dev/null; do
  t=$(sed -E 's/.*"sim_t": *([0-9.]+).*/\1/' "$run_dir/progress" 2>/dev/null || echo 0)
  if awk -v t="$t" -v at="$at" 'BEGIN{exit !(t+0 >= at+0)}'; then break; fi
  sleep 1
done
import -window root "$out"
echo "screenshot: $out (run in $run_dir)"
wait $run || true
