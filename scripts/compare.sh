#!/usr/bin/env bash
# Side-by-side comparison of planners on one problem with `jitstar plan`, in one run:
# the same problem instance and seed series for every planner, planner order shuffled
# per run, one run at a time. Prints success, median time to first solution, median
# first and final cost (a run without a solution counts as infinite).
#
#   scripts/compare.sh TYPE DIM SECONDS RUNS PLANNER...
#   scripts/compare.sh rr 8 2.0 20 JITstar JITstar-noJIT AITstar BITstar
#
# The per-run JSON results stay in $JITSTAR_COMPARE_DIR (default: a new temp folder).
set -euo pipefail

if [[ $# -lt 5 ]]; then
  sed -n '2,9p' "$0" >&2
  exit 2
fi
type=$1 dim=$2 seconds=$3 runs=$4
shift 4
planners=("$@")
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cli="$root/${JITSTAR_BUILD_DIR:-build}/bin/jitstar"
[[ -x "$cli" ]] || { echo "error: $cli not built (run scripts/quickstart.sh)" >&2; exit 2; }
out=${JITSTAR_COMPARE_DIR:-$(mktemp -d)}
mkdir -p "$out"

problem="$out/problem.json"
"$cli" problem --type "$type" --dim "$dim" --seed 1 --out "$problem"
for ((run = 1; run <= runs; ++run)); do
  for planner in $(printf '%s\n' "${planners[@]}" | shuf --random-source=<(yes "$run")); do
    "$cli" plan --problem "$problem" --planner "$planner" --time "$seconds" --seed "$((1000 + run))" \
      --out "$out/$planner@$run.json" >/dev/null
  done
done

python3 - "$out" "${planners[@]}" <<'PY'
import glob, json, math, os, sys
out, planners = sys.argv[1], sys.argv[2:]
def median(values):
    values = sorted(values)
    return values[math.ceil(0.5 * (len(values) - 1))]
print(f"{'planner':16s} {'runs':>4s} {'success':>7s} {'t_init med [s]':>14s} {'c_init med':>10s} {'c_final med':>11s}")
for planner in planners:
    runs = [json.load(open(f)) for f in glob.glob(os.path.join(out, f"{planner}@*.json"))]
    exact = [r for r in runs if r["exact"]]
    inf = math.inf
    t = median([r["initial_solution_time"] if r["exact"] else inf for r in runs])
    ci = median([r["initial_solution_cost"] if r["exact"] else inf for r in runs])
    cf = median([r["final_cost"] if r["exact"] else inf for r in runs])
    print(f"{planner:16s} {len(runs):4d} {len(exact) / len(runs):7.2f} {t:14.4f} {ci:10.4f} {cf:11.4f}")
print(f"(results in {out})")
PY
