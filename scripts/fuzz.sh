#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, clang, ASan + UBSan) and runs each for a bounded
# time on a copy of its seed corpus (fuzz/corpus/<target>/); exits non-zero when a target
# crashes, leaks, hangs or runs out of memory. Crashing inputs are kept in
# build-sanitize/artifacts/<target>/.
#   JITSTAR_FUZZ_SECONDS  seconds per target (default 45)
#   JITSTAR_FUZZ_TARGETS  space-separated targets to run (default: all in fuzz/CMakeLists.txt)
#   JITSTAR_BUILD_DIR     build directory (default build-sanitize, shared with the
#                         sanitized test suite); JITSTAR_JOBS (default 2)
# Reproduce a crash: build-sanitize/fuzz/fuzz_<target> build-sanitize/artifacts/<target>/crash-...
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
# shellcheck source=sanitizer-build.sh
source "$root/scripts/sanitizer-build.sh"
build_dir=$sanitizer_build_dir
jobs=${JITSTAR_JOBS:-2}
seconds=${JITSTAR_FUZZ_SECONDS:-45}
cd "$root"

if [[ -n "${JITSTAR_FUZZ_TARGETS:-}" ]]; then
  read -r -a targets <<<"$JITSTAR_FUZZ_TARGETS"
else
  mapfile -t targets < <(sed -n 's/^jitstar_add_fuzzer(\([a-z0-9_]*\)).*/\1/p' fuzz/CMakeLists.txt)
fi
if [[ ${#targets[@]} -eq 0 ]]; then
  echo "error: no fuzz targets found in fuzz/CMakeLists.txt" >&2
  exit 1
fi

"$root/scripts/deps.sh"
# The sanitized test suite's build (scripts/sanitizer-build.sh): after
# `JITSTAR_SANITIZE=1 ./scripts/test.sh` only the targets' links are left to do.
cmake -S . -B "$build_dir" "${sanitizer_cmake_args[@]}" >/dev/null
cmake --build "$build_dir" -j"$jobs" --target "${targets[@]/#/fuzz_}"

failed=()
passed=0
for target in "${targets[@]}"; do
  seeds="$root/fuzz/corpus/$target"
  work="$build_dir/corpus/$target"
  artifacts="$build_dir/artifacts/$target"
  mkdir -p "$work" "$artifacts"
  dict=()
  [[ -f "fuzz/$target.dict" ]] && dict=(-dict="fuzz/$target.dict")
  echo "== fuzz $target for ${seconds} s (seeds: $(find "$seeds" -type f | wc -l) files)"
  # New inputs go to the work corpus (the first directory); the seeds are only read.
  if "$build_dir/fuzz/fuzz_$target" "${dict[@]}" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
    -artifact_prefix="$artifacts/" "$work" "$seeds" >"$build_dir/fuzz-$target.log" 2>&1; then
    passed=$((passed + 1))
    grep -E '^stat::(number_of_executed_units|new_units_added)' "$build_dir/fuzz-$target.log" || true
  else
    failed+=("$target")
    tail -n 60 "$build_dir/fuzz-$target.log"
    echo "fuzz target $target failed; inputs in $artifacts/" >&2
  fi
done
echo "fuzz: ${passed} passed, ${#failed[@]} failed"
[[ ${#failed[@]} -eq 0 ]]
