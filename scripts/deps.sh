#!/usr/bin/env bash
# Installs the Debian packages the build needs, if any are missing. Quick (and offline)
# when everything is already installed.
set -euo pipefail

# clang, libclang-rt-dev (libFuzzer and sanitizer runtimes), llvm (symbolizer): scripts/fuzz.sh.
packages=(
  build-essential cmake ccache
  libompl-dev
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev libboost-dev
  libeigen3-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  liburdfdom-dev liburdfdom-headers-dev libtinyxml-dev libyaml-cpp-dev libfcl-dev
  python3 python3-matplotlib python3-numpy ompl-demos sqlite3
  strace
  clang libclang-rt-dev llvm
)

missing=()
for pkg in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)
  if [[ "$status" != *"install ok installed"* ]]; then
    missing+=("$pkg")
  fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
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
