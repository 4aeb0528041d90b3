#!/usr/bin/env bash
# Installs dependencies, builds and runs the test suite; exits with ctest's status.
# JITSTAR_BUILD_DIR (default build) and JITSTAR_JOBS (default 2) override the build.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${JITSTAR_BUILD_DIR:-build}
jobs=${JITSTAR_JOBS:-2}
cd "$root"

"$root/scripts/deps.sh"
cmake -S . -B "$build_dir"
cmake --build "$build_dir" -j"$jobs"
status=0
ctest --test-dir "$build_dir" --output-on-failure -j"$jobs" || status=$?
exit "$status"
