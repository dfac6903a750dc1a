#!/usr/bin/env bash
# A longer libFuzzer campaign than CI's: builds every fuzz target (the asan preset's settings, in a build
# folder of its own), fuzzes each for a given time, merges the inputs that reach new coverage into
# tests/fuzz/corpus/<name> (libFuzzer's -merge=1 keeps only those), and prints per target the executions,
# the coverage before and after, the corpus files added and any crash (left under <build>/campaign/).
#
#   nice -n 19 scripts/fuzz-campaign.sh --seconds 150
#
# A crash found: fix it, then copy the crash file into tests/fuzz/corpus/<name>/ as regression-<what>.<ext>;
# the replay test of every preset (fuzz_replay.<name>) then feeds it to the parser on each run.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

seconds=60
build=build/relfuzz
targets="rig_yaml dsp_codec ptu_codec slcan_line kitti euroc recording permissions_xml"
merge=1
build_first=1
usage() {
  cat <<EOF
usage: $0 [--seconds N] [--build DIR] [--targets "a b ..."] [--no-merge]
  --seconds N   fuzzing time per target (default $seconds)
  --build DIR   build folder for the clang/libFuzzer build (default $build)
  --targets     which targets (default: $targets)
  --no-merge    leave tests/fuzz/corpus alone
  --no-build    use the fuzzers already built in the build folder
EOF
}
while (($#)); do
  case "$1" in
    --seconds) seconds="$2"; shift 2 ;;
    --build) build="$2"; shift 2 ;;
    --targets) targets="$2"; shift 2 ;;
    --no-merge) merge=0; shift ;;
    --no-build) build_first=0; shift ;;
    -h | --help) usage; exit 0 ;;
    *) echo "unknown argument: $1" >&2; usage >&2; exit 2 ;;
  esac
done
[[ "$seconds" =~ ^[0-9]+$ ]] || { echo "--seconds needs a whole number, not '$seconds'" >&2; exit 2; }

if ((build_first)); then
  launcher=()
  if command -v ccache >/dev/null; then
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  fi
  # The cache variables of the asan preset in CMakePresets.json.
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
    -DCMAKE_CXX_COMPILER=clang++ -DRAVON_SANITIZE=address -DRAVON_FUZZ=ON "${launcher[@]}" >/dev/null
  cmake --build "$build" -j "${RAVON_BUILD_JOBS:-2}" --target $(printf 'fuzz_%s ' $targets)
fi

campaign="$build/campaign"
mkdir -p "$campaign"
summary="$campaign/summary.txt"
printf '%-11s %12s %9s %9s %8s %8s %7s %s\n' target executions exec/s cov-start cov-end ft-end added crashes \
  | tee "$summary"
status=0
for name in $targets; do
  fuzzer="$build/tests/fuzz/fuzz_$name"
  corpus="tests/fuzz/corpus/$name"
  [[ -x "$fuzzer" && -d "$corpus" ]] || { echo "no fuzzer $fuzzer or corpus $corpus" >&2; exit 1; }
  work="$campaign/work-$name"
  rm -rf "$work" && mkdir -p "$work"
  artifacts="$campaign/artifacts-$name"
  rm -rf "$artifacts" && mkdir -p "$artifacts"
  log="$campaign/$name.log"
  # New inputs go to $work (the first folder); the seed corpus is read only.
  set +e
  "$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$artifacts/" "$work" "$corpus" >"$log" 2>&1
  rc=$?
  set -e
  # The numbers from libFuzzer's log: the final stats, and cov/ft on its status lines ("#N\tINITED cov: ...").
  executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  cov_start=$(sed -n -E 's/^#[0-9]+[[:space:]]+INITED .*cov: ([0-9]+).*/\1/p' "$log" | head -1)
  cov_end=$(sed -n -E 's/^#[0-9]+[[:space:]].* cov: ([0-9]+) .*/\1/p' "$log" | tail -1)
  ft_end=$(sed -n -E 's/^#[0-9]+[[:space:]].* ft: ([0-9]+) .*/\1/p' "$log" | tail -1)
  crashes=$(find "$artifacts" -type f -printf '%f ' | sed 's/ $//')
  if ((rc != 0)) && [[ -z "$crashes" ]]; then crashes="exit $rc, see $log"; fi
  [[ -n "$crashes" ]] && status=1
  added=0
  if ((merge)); then
    before=$(find "$corpus" -type f | wc -l)
    "$fuzzer" -merge=1 -timeout=10 -rss_limit_mb=2048 "$corpus" "$work" >"$campaign/$name.merge.log" 2>&1 \
      || { echo "merge for $name failed, see $campaign/$name.merge.log" >&2; status=1; }
    added=$(($(find "$corpus" -type f | wc -l) - before))
  fi
  printf '%-11s %12s %9s %9s %8s %8s %7s %s\n' "$name" "${executions:-?}" "${rate:-?}" "${cov_start:-?}" \
    "${cov_end:-?}" "${ft_end:-?}" "$added" "${crashes:-none}" | tee -a "$summary"
done
echo "logs: $campaign/<target>.log; crash files: $campaign/artifacts-<target>/; summary: $summary"
exit $status
