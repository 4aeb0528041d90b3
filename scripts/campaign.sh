#!/usr/bin/env bash
# Reruns a campaign the README cites, by its name: the folder under docs/results that
# holds its benchmark.json (mbm-panda, paper, frontier-ompl2/seed1-fdb2c97, ...).
#
#   scripts/campaign.sh --list                 the campaigns and the commits they were measured at
#   scripts/campaign.sh NAME [OUT] [-- ARGS]   reruns NAME's config into OUT (default
#                                              campaigns/NAME), passing ARGS to jitstar bench
#
# The config is the campaign's own (benchmark.json's `config`: problems, planners, runs,
# budgets, seed, motion check), so the rerun is the same campaign at the current commit.
# Campaigns that compare with OMPL's planners were measured built against OMPL 2.0.2 (their
# benchmark.json's build.ompl): the binary is build-ompl2/bin/jitstar then (built with
# JITSTAR_OMPL_PREFIX=DIR ./scripts/test.sh, see README), else build/bin/jitstar;
# JITSTAR_BIN overrides it. Runs one timed run at a time unless ARGS say --jobs N.
# To replace the cited figures, rerun into a new folder, then move it to docs/results/NAME
# (its benchmark.json records the commit it was measured at).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
results="$root/docs/results"

usage() {
  sed -n '2,8p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
}

if [[ $# -eq 0 || "$1" == -h || "$1" == --help ]]; then
  usage
  exit $(($# == 0 ? 2 : 0))
fi

if [[ "$1" == --list ]]; then
  find "$results" -name benchmark.json | sort | while read -r f; do
    name=${f#"$results/"}
    name=${name%/benchmark.json}
    python3 - "$f" "$name" <<'EOF'
import json, sys
j = json.load(open(sys.argv[1]))
c = j.get("config", {})
build = j.get("build", {})
print(f"{sys.argv[2]:<36} commit {j.get('commit', '?')[:7]}  OMPL {build.get('ompl', '?'):<6} "
      f"{len(c.get('problems', []))} problems x {len(c.get('planners', []))} planners x "
      f"{c.get('runs', '?')} runs")
EOF
  done
  exit 0
fi

name=${1%/}
shift
config="$results/$name/benchmark.json"
if [[ ! -f "$config" ]]; then
  echo "error: no campaign '$name' (no $config); scripts/campaign.sh --list names them" >&2
  exit 2
fi
out="campaigns/$name"
if [[ $# -gt 0 && "$1" != -- ]]; then
  out=$1
  shift
fi
if [[ $# -gt 0 && "$1" == -- ]]; then
  shift
fi

ompl=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1])).get("build", {}).get("ompl", ""))' "$config")
if [[ -n "${JITSTAR_BIN:-}" ]]; then
  bin=$JITSTAR_BIN
elif [[ "$ompl" == 2.* ]]; then
  bin="$root/build-ompl2/bin/jitstar"
else
  bin="$root/build/bin/jitstar"
fi
if [[ ! -x "$bin" ]]; then
  echo "error: $bin is not built (campaign '$name' was measured with OMPL ${ompl:-?}); build it or set JITSTAR_BIN" >&2
  exit 2
fi
built_ompl=$("$bin" --version 2>/dev/null | sed -n 's/.*OMPL \([0-9.]*\).*/\1/p' | head -n 1)
if [[ -n "$ompl" && -n "$built_ompl" && "$built_ompl" != "$ompl" ]]; then
  echo "warning: '$name' was measured with OMPL $ompl; $bin is built with OMPL $built_ompl" >&2
fi

mkdir -p "$(dirname "$out")"
cfg=$(mktemp "${TMPDIR:-/tmp}/jitstar-campaign.XXXXXX.json")
trap 'rm -f "$cfg"' EXIT
python3 - "$config" "$cfg" <<'EOF'
import json, sys
config = json.load(open(sys.argv[1]))["config"]
# Unset fields (null) take jitstar bench's defaults, as they did when the campaign ran.
json.dump({k: v for k, v in config.items() if v is not None}, open(sys.argv[2], "w"), indent=1)
EOF
echo "campaign $name -> $out ($bin)"
"$bin" bench --config "$cfg" --out "$out" "$@"
