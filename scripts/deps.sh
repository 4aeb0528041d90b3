#!/usr/bin/env bash
# Installs the Debian packages the build needs, if any are missing. Quick (and offline)
# when everything is already installed.
set -euo pipefail

# clang, libclang-rt-dev (libFuzzer and sanitizer runtimes), llvm (symbolizer): scripts/fuzz.sh.
# pybind11-dev, python3-pybind11, python3-numpy, python3-pytest: the Python module (python/).
# liborocos-kdl-dev: the tests' independent forward kinematics (tests/bench/Planning_test.cpp).
packages=(
  build-essential cmake ccache
  libompl-dev
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev libboost-dev
  libeigen3-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  liburdfdom-dev liburdfdom-headers-dev libtinyxml-dev libyaml-cpp-dev libfcl-dev libassimp-dev
  liborocos-kdl-dev
  python3 python3-matplotlib python3-numpy ompl-demos sqlite3
  pybind11-dev python3-pybind11 python3-pytest
  strace
  clang libclang-rt-dev llvm
  zlib1g-dev nodejs
)
# Headless Chromium for the 3-D view test (about 120 MB to download, 410 MB installed, 42 s
# here): only with JITSTAR_DEPS_BROWSER=1 (.ci/run sets it); the test skips without it.
if [[ "${JITSTAR_DEPS_BROWSER:-0}" == 1 ]]; then
  packages+=(chromium)
fi

missing=()
for pkg in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)
  if [[ "$status" != *"install ok installed"* ]]; then
    missing+=("$pkg")
  fi
done

# three.js for the 3-D views (web/package.json pins it; web/package-lock.json locks it):
# installed into web/node_modules by npm, again whenever the lock file changes.
web_deps() {
  local web
  web="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/web"
  local stamp="$web/node_modules/.jitstar-lock"
  if [[ -f "$web/node_modules/three/build/three.module.min.js" && -f "$stamp" ]] &&
    cmp -s "$web/package-lock.json" "$stamp"; then
    return 0
  fi
  if ! command -v npm >/dev/null 2>&1; then
    echo "error: npm is missing (needed for three.js in web/): install it with apt-get install npm" >&2
    exit 1
  fi
  echo "Installing web/ dependencies (npm ci)"
  (cd "$web" && npm ci --no-audit --no-fund)
  cp "$web/package-lock.json" "$stamp"
}

if [[ ${#missing[@]} -eq 0 ]]; then
  web_deps
  exit 0
fi

echo "Installing missing packages: ${missing[*]}"
sudo=()
if [[ $(id -u) -ne 0 ]]; then
  if command -v sudo >/dev/null 2>&1; then
    sudo=(sudo)
  else
    echo "error: missing packages (${missing[*]}) and not root; install them with apt-get" >&2
    exit 1
  fi
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update
"${sudo[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
web_deps
