# Sourced by scripts/test.sh (JITSTAR_SANITIZE=1) and scripts/fuzz.sh: the one
# AddressSanitizer + UndefinedBehaviorSanitizer build both use, so the fuzz targets come
# out of the tree the sanitized test suite was built in. clang, with the library
# instrumented for libFuzzer's coverage too (only the fuzz targets link libFuzzer's
# main); -O1 and line tables keep the build quick and the stacks readable; assertions on.
# shellcheck shell=bash
sanitizer_build_dir=${JITSTAR_BUILD_DIR:-build-sanitize}
sanitizer_cmake_args=(
  -DCMAKE_BUILD_TYPE=Sanitize
  "-DCMAKE_CXX_FLAGS=-O1 -gline-tables-only"
  -DCMAKE_CXX_COMPILER=clang++
  -DJITSTAR_SANITIZE=ON
  -DJITSTAR_BUILD_FUZZERS=ON
)
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$root/tests/hardening/lsan.supp:print_suppressions=0}
# A build directory configured with another compiler (an older gcc-based sanitizer
# build) cannot switch to clang in place: start its configuration afresh.
if [[ -f "$sanitizer_build_dir/CMakeCache.txt" ]] &&
  ! grep -q '^CMAKE_CXX_COMPILER:[A-Z]*=.*clang++' "$sanitizer_build_dir/CMakeCache.txt"; then
  rm -rf "$sanitizer_build_dir/CMakeCache.txt" "$sanitizer_build_dir/CMakeFiles"
fi
