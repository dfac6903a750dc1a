#!/usr/bin/env bash
# README command 2 (and .ci/run): install the dependencies, then build and run the whole test suite,
# each test at least once: under ASan+UBSan (with a short libFuzzer run of every fuzz target) all but the
# slow, timing and display tests, which run in the normal build, and the threaded parts again under
# TSan: one CMake workflow preset each (CMakePresets.json).
# RAVON_PRESETS="default" limits the run to some of the presets.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/install-deps.sh
start=$(date +%s)
for preset in ${RAVON_PRESETS:-default asan tsan}; do
  echo "=== preset $preset: configure, build, test ($(( $(date +%s) - start )) s so far)"
  cmake --workflow --preset "$preset"
done
echo "=== all presets passed in $(( $(date +%s) - start )) s"
