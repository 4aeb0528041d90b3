#!/usr/bin/env bash
# Installs dependencies, builds and runs the test suite: ctest, then (where the Python
# module is built) the pytest tests of python/tests, whose ctest test python_tests is
# left out of the ctest run so that they run once, with pytest's own summary line.
# Exits non-zero if either fails.
# JITSTAR_BUILD_DIR (default build) and JITSTAR_JOBS (default 2) override the build;
# JITSTAR_SANITIZE=1 builds (with clang) and runs the suite under AddressSanitizer and
# UndefinedBehaviorSanitizer instead (default build directory build-sanitize, which
# scripts/fuzz.sh then reuses);
# JITSTAR_TSAN=1 builds only the concurrent tests (tests/hardening/CMakeLists.txt) under
# ThreadSanitizer and runs them (default build directory build-tsan); any report fails.
# JITSTAR_WERROR=1 makes compiler warnings in the project's targets errors (CMake option
# JITSTAR_WERROR; .ci/run sets it).
# JITSTAR_OMPL_PREFIX=DIR builds against the OMPL installed under DIR (for example OMPL
# 2.0.2 unpacked there) instead of Debian's, in build-ompl2 by default.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
sanitize=${JITSTAR_SANITIZE:-0}
tsan=${JITSTAR_TSAN:-0}
# The tests that read progress properties from other threads while planners solve.
tsan_filter='JITstarConcurrency.*:JITstarBenchmark.*'
tsan_filter+=':JITstarRobustness.ProgressPropertiesReadWhileSolving'
tsan_filter+=':JITstarRobustness.TwoPlannersOnOneSpaceSolveConcurrently'
if [[ "$sanitize" == 1 && "$tsan" == 1 ]]; then
  echo "error: JITSTAR_SANITIZE and JITSTAR_TSAN cannot be combined" >&2
  exit 2
fi
if [[ "$sanitize" == 1 ]]; then
  # shellcheck source=sanitizer-build.sh
  source "$root/scripts/sanitizer-build.sh"
  build_dir=$sanitizer_build_dir
  config=("${sanitizer_cmake_args[@]}")
elif [[ "$tsan" == 1 ]]; then
  build_dir=${JITSTAR_BUILD_DIR:-build-tsan}
  config=(-DCMAKE_BUILD_TYPE=Sanitize "-DCMAKE_CXX_FLAGS=-O1 -g1" -DJITSTAR_TSAN=ON
    -DJITSTAR_BUILD_TESTS=OFF)
  export TSAN_OPTIONS=${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1:exitcode=66:suppressions=$root/tests/hardening/tsan.supp}
elif [[ -n "${JITSTAR_OMPL_PREFIX:-}" ]]; then
  build_dir=${JITSTAR_BUILD_DIR:-build-ompl2}
  config=("-DCMAKE_PREFIX_PATH=$JITSTAR_OMPL_PREFIX")
else
  build_dir=${JITSTAR_BUILD_DIR:-build}
  config=()
fi
# JITSTAR_PYTHON=0 leaves the Python module (and its pytest tests) out of the build.
if [[ "${JITSTAR_PYTHON:-}" == 0 ]]; then
  config+=(-DJITSTAR_BUILD_PYTHON=OFF)
fi
if [[ "${JITSTAR_WERROR:-0}" == 1 ]]; then
  config+=(-DJITSTAR_WERROR=ON)
else
  config+=(-DJITSTAR_WERROR=OFF)
fi
jobs=${JITSTAR_JOBS:-2}
cd "$root"

"$root/scripts/deps.sh"
cmake -S . -B "$build_dir" "${config[@]}"
status=0
if [[ "$tsan" == 1 ]]; then
  cmake --build "$build_dir" -j"$jobs" --target jitstar_tsan_tests
  "$build_dir/tests/hardening/jitstar_tsan_tests" --gtest_filter="$tsan_filter" || status=$?
  exit "$status"
fi
cmake --build "$build_dir" -j"$jobs"
ctest --test-dir "$build_dir" --output-on-failure -j"$jobs" -E '^python_tests$' || status=$?
# The Python tests, as their ctest test python_tests runs them.
if grep -q '^JITSTAR_BUILD_PYTHON:BOOL=ON$' "$build_dir/CMakeCache.txt"; then
  build_abs=$(cd "$build_dir" && pwd)
  python=$(sed -n 's/^JITSTAR_PYTHON_EXECUTABLE:FILEPATH=//p' "$build_dir/CMakeCache.txt")
  shared=$(sed -n 's/^JITSTAR_SHARED_DATA_DIR:PATH=//p' "$build_dir/CMakeCache.txt")
  echo "== pytest python/tests (${python:-/usr/bin/python3})"
  PYTHONPATH="$build_abs/python" JITSTAR_CLI="$build_abs/bin/jitstar" JITSTAR_SOURCE_DIR="$root" \
    JITSTAR_SHARED_DATA_DIR="$shared" \
    "${python:-/usr/bin/python3}" -m pytest -q -p no:cacheprovider "$root/python/tests" ||
    status=$?
fi
exit "$status"
