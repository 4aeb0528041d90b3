#!/usr/bin/env bash
# Checks that an existing build installs as a relocatable package (nothing is rebuilt):
#  1. `cmake --install BUILD --prefix P` into a temporary folder, then P is moved, so that
#     no path written at install time can be what makes it work;
#  2. examples/downstream is configured against it with only the prefix on
#     CMAKE_PREFIX_PATH (find_package(jitstar CONFIG)), built and run: it plans the
#     narrow passage with jitstar::JITstar through SimpleSetup;
#  3. the installed CLI plans with the panda preset on the installed GPIT task from /,
#     with JITSTAR_DATA_DIR unset; where strace is installed, it also checks that the CLI
#     opens nothing in the source tree or in the build tree;
#  4. where the build has the Python module, Debian's python3 imports the installed one
#     from / with PYTHONPATH=P/lib/python3/dist-packages and plans the same task with it
#     (the module finds P/share/jitstar from its own location);
#  5. installing to a read-only prefix fails with cmake's message.
# Usage: scripts/install-test.sh [BUILD_DIR] (default build). Exits non-zero on a failure.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
jobs=${JITSTAR_JOBS:-2}
work=$(mktemp -d "${TMPDIR:-/tmp}/jitstar-install.XXXXXX")
trap 'chmod -R u+w "$work" 2>/dev/null || true; rm -rf "$work"' EXIT

fail() {
  echo "install test: FAILED: $*" >&2
  exit 1
}

echo "== install $build into a temporary prefix"
cmake --install "$build" --prefix "$work/staging" >"$work/install.log" ||
  { cat "$work/install.log" >&2; fail "cmake --install"; }
mv "$work/staging" "$work/prefix"
prefix=$work/prefix
for f in bin/jitstar lib/cmake/jitstar/jitstarConfig.cmake \
  lib/cmake/jitstar/jitstarConfigVersion.cmake include/jitstar/JITstar.h \
  share/jitstar/plot_benchmark.py share/jitstar/data/tasks/gpit/scene.yaml; do
  [[ -e "$prefix/$f" ]] || fail "the prefix has no $f"
done

echo "== build examples/downstream against the prefix"
cmake -S "$root/examples/downstream" -B "$work/downstream" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_BUILD_TYPE=Release >"$work/downstream.log" 2>&1 ||
  { cat "$work/downstream.log" >&2; fail "configuring the downstream example"; }
cmake --build "$work/downstream" -j"$jobs" >>"$work/downstream.log" 2>&1 ||
  { cat "$work/downstream.log" >&2; fail "building the downstream example"; }
"$work/downstream/plan_narrow_passage" || fail "the downstream example found no exact solution"

echo "== the installed CLI from /, JITSTAR_DATA_DIR unset"
data=$prefix/share/jitstar/data
cli=("$prefix/bin/jitstar" plan --robot panda --scene "$data/tasks/gpit/scene.yaml"
  --request "$data/tasks/gpit/request.yaml" --max-iterations 2000 --out "$work/gpit.json")
trace=()
if command -v strace >/dev/null 2>&1; then
  trace=(strace -f -qq -e trace=%file -o "$work/files.log")
fi
(cd / && env -u JITSTAR_DATA_DIR "${trace[@]}" "${cli[@]}") || fail "the installed CLI"
grep -q '"exact": true' "$work/gpit.json" || fail "the installed CLI found no exact solution"
if [[ ${#trace[@]} -gt 0 ]]; then
  if grep -F -e "$root/" -e "$build/" "$work/files.log" | grep -v -F "$work/" >"$work/source.log"; then
    cat "$work/source.log" >&2
    fail "the installed CLI opened files in the source or build tree"
  fi
  echo "(strace: no file of the source or build tree opened)"
else
  echo "(strace not installed: file accesses not checked)"
fi

if grep -q '^JITSTAR_BUILD_PYTHON:BOOL=ON$' "$build/CMakeCache.txt"; then
  echo "== the installed Python module from /, JITSTAR_DATA_DIR unset"
  site=$prefix/lib/python3/dist-packages
  [[ -f "$site/jitstar/__init__.py" ]] || fail "the prefix has no lib/python3/dist-packages/jitstar"
  python=$(sed -n 's/^JITSTAR_PYTHON_EXECUTABLE:FILEPATH=//p' "$build/CMakeCache.txt")
  trace=()
  if command -v strace >/dev/null 2>&1; then
    trace=(strace -f -qq -e trace=%file -o "$work/python-files.log")
  fi
  (cd / && env -u JITSTAR_DATA_DIR PYTHONPATH="$site" "${trace[@]}" "${python:-/usr/bin/python3}" \
    -c 'import sys, jitstar
assert jitstar.__file__.startswith(sys.argv[1]), jitstar.__file__
data = sys.argv[2]
r = jitstar.plan(robot="panda", scene=data + "/tasks/gpit/scene.yaml",
                 request=data + "/tasks/gpit/request.yaml", max_iterations=2000)
assert r["exact"], r
print("jitstar", jitstar.__version__, "from", jitstar.__file__, "planned", r["path"].shape)' \
    "$site/jitstar" "$data") || fail "the installed Python module"
  if [[ ${#trace[@]} -gt 0 ]]; then
    if grep -F -e "$root/" -e "$build/" "$work/python-files.log" | grep -v -F "$work/" \
      >"$work/python-source.log"; then
      cat "$work/python-source.log" >&2
      fail "the installed Python module opened files in the source or build tree"
    fi
    grep -q -F "$prefix/share/jitstar/data/robots/panda/" "$work/python-files.log" ||
      fail "the installed Python module did not read the preset robot from the prefix"
    echo "(strace: no file of the source or build tree opened; the robot read from the prefix)"
  fi
fi

echo "== installing to a read-only prefix fails"
readonly_dir=$work/readonly
mkdir -p "$readonly_dir"
chmod 755 "$work"
chmod 555 "$readonly_dir"
as_user=()
if [[ $(id -u) -eq 0 ]]; then
  # root writes anywhere: install as nobody instead, where setpriv is there.
  if command -v setpriv >/dev/null 2>&1; then
    as_user=(setpriv --reuid=65534 --regid=65534 --clear-groups)
  else
    echo "(root without setpriv: read-only prefix not checked)"
  fi
fi
if [[ $(id -u) -ne 0 || ${#as_user[@]} -gt 0 ]]; then
  if "${as_user[@]}" cmake --install "$build" --prefix "$readonly_dir/p" >"$readonly_dir.log" 2>&1; then
    fail "installing into a read-only folder succeeded"
  fi
  grep -q -i "cannot create\|permission denied\|privileges" "$readonly_dir.log" ||
    { cat "$readonly_dir.log" >&2; fail "no clear message for a read-only prefix"; }
  echo "(refused: $(grep -i -m1 "cannot create\|permission denied\|privileges" "$readonly_dir.log"))"
fi
echo "install test: passed"
