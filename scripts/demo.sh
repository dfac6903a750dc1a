#!/usr/bin/env bash
# README command 1: install the dependencies, build, and run the main job on the built-in simulated world.
# Extra arguments go to ravon-vo (try --help).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/install-deps.sh
cmake --preset default >/dev/null
cmake --build --preset default --target ravon-vo
exec ./build/default/apps/ravon-vo/ravon-vo "$@"
