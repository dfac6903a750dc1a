#!/usr/bin/env bash
# Issue 25: what the live view costs the VO. Runs ravon-vo RUNS times with the live view on (in a window on
# Xvfb) and RUNS times with --no-display, alternating, on the same source, and prints the median VO step
# (frames.csv total_ms, the first frame left out) of all frames of each, and their ratio.
# Usage: scripts/bench-live-view.sh [BUILD_DIR (build/default)] [RUNS (8)] -- RAVON_VO_ARGS...
#   e.g. scripts/bench-live-view.sh build/default 12 -- --kitti ../shared/data/kitti/sequences/06
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$(cd "${1:-$root/build/default}" && pwd)
runs=${2:-8}
shift $(($# >= 2 ? 2 : $#))
[ "${1:-}" = "--" ] && shift
vo=$build/apps/ravon-vo/ravon-vo
command -v Xvfb >/dev/null || { echo "bench-live-view: Xvfb is not installed (Debian: xvfb)" >&2; exit 1; }
work=$(mktemp -d /tmp/ravon-bench-live-view.XXXXXX)
Xvfb -displayfd 3 -screen 0 1920x1080x24 -nolisten tcp 3>"$work/display" 2>/dev/null &
xvfb=$!
trap 'kill $xvfb 2>/dev/null || true; rm -rf "$work"' EXIT
for _ in $(seq 50); do [ -s "$work/display" ] && break; sleep 0.1; done
export DISPLAY=:$(cat "$work/display")

steps() {  # the total_ms column of frames.csv, without the header and the first frame
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "total_ms") c = i; next } NR > 2 { print $c }' "$1"
}
median() { sort -g "$1" | awk '{ v[NR] = $1 } END { print (NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2) }'; }

for run in $(seq "$runs"); do
  for mode in on off; do
    flag=()
    [ $mode = off ] && flag=(--no-display)
    "$vo" "$@" --no-publish --output "$work/$mode" "${flag[@]}" >/dev/null 2>&1
    steps "$work/$mode/frames.csv" >>"$work/$mode.ms"
  done
  echo "run $run of $runs done" >&2
done
on=$(median "$work/on.ms")
off=$(median "$work/off.ms")
echo "frames $(wc -l <"$work/on.ms") each; median VO step: live view on $on ms, off $off ms; ratio $(awk "BEGIN { printf \"%.3f\", $on / $off }")"
