#!/usr/bin/env bash
# Installs dependencies, builds and runs the test suite; exits with ctest's status.
# JITSTAR_BUILD_DIR (default build) and JITSTAR_JOBS (default 2) override the build;
# JITSTAR_SANITIZE=1 builds and runs the suite under AddressSanitizer and
# UndefinedBehaviorSanitizer instead (default build directory build-sanitize).
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
sanitize=${JITSTAR_SANITIZE:-0}
if [[ "$sanitize" == 1 ]]; then
  build_dir=${JITSTAR_BUILD_DIR:-build-sanitize}
  config=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DJITSTAR_SANITIZE=ON)
  export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
  export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
else
  build_dir=${JITSTAR_BUILD_DIR:-build}
  config=()
fi
jobs=${JITSTAR_JOBS:-2}
cd "$root"

"$root/scripts/deps.sh"
cmake -S . -B "$build_dir" "${config[@]}"
cmake --build "$build_dir" -j"$jobs"
status=0
ctest --test-dir "$build_dir" --output-on-failure -j"$jobs" || status=$?
exit "$status"
