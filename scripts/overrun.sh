#!/usr/bin/env bash
# Measures how far planners overrun their time limit: runs `jitstar plan --time T` on
# NP and RR in R^4, R^8, R^16, 5 seeds each, and compares the elapsed time it reports
# (setup + solve) with T, and the planning thread's CPU time with T (the planner's own
# overrun, without time the machine ran something else). The allowed overrun is
# max(5 % of T, 10 ms), judged on wall time.
#   scripts/overrun.sh [BUDGET...]      (default budgets: 0.1 1.0 seconds)
#   JITSTAR_PLANNER (default JITstar), JITSTAR_RUNS (default 5), JITSTAR_BUILD_DIR (build)
# Prints one line per run set and the worst overrun per problem; exits 1 if any run
# overran. Wall-clock figures: run it on an otherwise idle machine.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cli="$root/${JITSTAR_BUILD_DIR:-build}/bin/jitstar"
planner=${JITSTAR_PLANNER:-JITstar}
runs=${JITSTAR_RUNS:-5}
budgets=("$@")
[[ ${#budgets[@]} -eq 0 ]] && budgets=(0.1 1.0)
if [[ ! -x "$cli" ]]; then
  echo "error: $cli not found; build first (./scripts/test.sh)" >&2
  exit 2
fi

status=0
printf '%-8s %-8s %6s %s\n' problem budget runs "overrun per run, wall/CPU (ms; + = late)"
declare -A worst worst_cpu
for type in np rr; do
  for dim in 4 8 16; do
    problem="$type-R$dim"
    worst[$problem]=-1e9
    worst_cpu[$problem]=-1e9
    for budget in "${budgets[@]}"; do
      line=""
      for seed in $(seq 1 "$runs"); do
        out=$("$cli" plan --planner "$planner" --type "$type" --dim "$dim" --seed "$seed" \
          --time "$budget")
        status_line=$(grep '^status: ' <<<"$out")
        elapsed=$(sed -n 's/^status: .* after \([0-9.e+-]*\) s.*$/\1/p' <<<"$status_line")
        cpu=$(sed -n 's/^.*(CPU \([0-9.e+-]*\) s)$/\1/p' <<<"$status_line")
        read -r ms cms bad < <(awk -v e="$elapsed" -v c="${cpu:-$elapsed}" -v t="$budget" 'BEGIN {
          o = e - t; oc = c - t; lim = (0.05 * t > 0.01) ? 0.05 * t : 0.01
          printf "%.1f %.1f %d\n", 1000 * o, 1000 * oc, (o > lim) }')
        line+=" $ms/$cms"
        [[ "$bad" == 1 ]] && line+="(!)" && status=1
        worst[$problem]=$(awk -v a="${worst[$problem]}" -v b="$ms" 'BEGIN {print (b > a) ? b : a}')
        worst_cpu[$problem]=$(awk -v a="${worst_cpu[$problem]}" -v b="$cms" 'BEGIN {print (b > a) ? b : a}')
      done
      printf '%-8s %-8s %6s%s\n' "$problem" "$budget" "$runs" "$line"
    done
  done
done
echo "worst overrun per problem, wall / CPU (ms), allowed max(5 % of the budget, 10 ms):"
for type in np rr; do
  for dim in 4 8 16; do
    printf '  %-8s %s / %s\n' "$type-R$dim" "${worst[$type-R$dim]}" "${worst_cpu[$type-R$dim]}"
  done
done
[[ $status == 0 ]] && echo "no run overran" || echo "some runs overran (marked (!))"
exit "$status"
