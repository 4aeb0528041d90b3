#!/usr/bin/env bash
# Installs dependencies, builds (Release) and runs one planning query:
#   ./scripts/quickstart.sh [plan options...]
# e.g. ./scripts/quickstart.sh --planner BITstar --type rr --dim 8 --time 2
# JITSTAR_BUILD_DIR (default build) and JITSTAR_JOBS (default 2) override the build.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${JITSTAR_BUILD_DIR:-build}
jobs=${JITSTAR_JOBS:-2}
cd "$root"

"$root/scripts/deps.sh"
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build_dir" -j"$jobs"
"$build_dir/bin/jitstar" plan "$@"
