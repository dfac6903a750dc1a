#!/usr/bin/env bash
# README command 2 (and .ci/run): install the dependencies, then build and run the whole test suite
# in the normal build, under ASan+UBSan, and the threaded parts under TSan.
# RAVON_PRESETS="default" limits the run to some of the presets.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/install-deps.sh
start=$(date +%s)
for preset in ${RAVON_PRESETS:-default asan tsan fuzz}; do
  echo "=== preset $preset: configure, build, test"
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset"
  ctest --preset "$preset"
done
echo "=== all presets passed in $(( $(date +%s) - start )) s"
