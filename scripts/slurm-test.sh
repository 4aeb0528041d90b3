#!/usr/bin/env bash
# Integration test of `jitstar bench --slurm` on a real Slurm: starts munged, slurmctld and
# slurmd on localhost from a generated slurm.conf in a temporary folder (one node, 2 CPUs,
# proctrack/linuxproc, task/none), submits a 4-shard campaign with an iteration budget
# through jitstar, waits for its merge job and compares the merged table with the unsharded
# run's; then cancels a running shard with scancel, checks that `bench status` names it and
# that submitting again reruns only that shard, and compares again. The daemons are stopped
# by their PIDs at the end, also on failure. Installs slurm-wlm and munge with apt-get when
# missing (as root). Skips (exit 0, printing "skipped") where Slurm cannot start.
#
# Usage: scripts/slurm-test.sh [JITSTAR]   (default: $JITSTAR_BIN, else build/bin/jitstar)
# Ends with the line "N passed, N failed"; exits 1 if a check failed.
set -uo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
jitstar=${1:-${JITSTAR_BIN:-$root/build/bin/jitstar}}
# shellcheck source=../tests/slurm/cluster.sh
source "$root/tests/slurm/cluster.sh"

passed=0
failed=0
pass() {
  echo "ok: $*"
  passed=$((passed + 1))
}
fail() {
  echo "FAILED: $*"
  failed=$((failed + 1))
}
finish() {
  echo "$passed passed, $failed failed"
  ((failed == 0))
  exit $?
}
skip() {
  echo "skipped: $*"
  echo "0 passed, 0 failed"
  exit 0
}

if [[ ! -x "$jitstar" ]]; then
  fail "no jitstar executable at $jitstar (build it first, or pass its path)"
  finish
fi
jitstar=$(cd "$(dirname "$jitstar")" && pwd)/$(basename "$jitstar")
[[ $(id -u) == 0 ]] || skip "starting slurmd needs root"
install_slurm || skip "Slurm is not available"

tmp=$(mktemp -d "${TMPDIR:-/tmp}/jitstar-slurm.XXXXXX")
cleanup() {
  stop_cluster
  if ((failed == 0)); then
    rm -rf "$tmp"
  else
    echo "kept $tmp for inspection"
  fi
}
trap cleanup EXIT
trap 'exit 130' INT TERM

start_cluster "$tmp/cluster" || skip "Slurm could not start on this machine"
echo "Slurm is up (SLURM_CONF=$SLURM_CONF)"
cd "$tmp" || exit 1

# 24 runs with an iteration budget: repeatable, so the shards' merge must equal one run.
campaign=(--problems np4,rr4@2 --planners JITstar,JITstar-noJIT,RRTConnect --runs 4
  --max-iterations 4000 --time 60 --warmup 0 --no-figures)
# kpi.csv without the wall-clock columns (t_init and the overrun figures differ per run).
table() { cut -d, -f1-4,8-13 "$1"; }

# Waits (bounded) until none of the given jobs is queued or running.
wait_jobs() {
  local ids=$1 i
  for ((i = 0; i < 600; i++)); do
    [[ -z $(squeue -h -o %i -j "$ids" 2>/dev/null) ]] && return 0
    sleep 0.5
  done
  echo "jobs $ids still queued after 300 s"
  return 1
}
job_state() { scontrol show job "$1" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | head -1; }
job_of() { sed -n "s/^$1: job \([0-9]*\).*/\1/p" <<<"$2" | head -1; }

"$jitstar" bench "${campaign[@]}" --jobs 2 --out "$tmp/whole" >"$tmp/whole.log" 2>&1 ||
  fail "the unsharded campaign failed: $(tail -3 "$tmp/whole.log")"
expected=$(table "$tmp/whole/kpi.csv")
[[ $(wc -l <<<"$expected") == 7 ]] || fail "the unsharded table has no 6 rows: $expected"

# 1. A campaign of 4 shards, its merge job after them.
out=$("$jitstar" bench "${campaign[@]}" --slurm 4 --slurm-args "--time=20 --partition=jitstar" \
  --out "$tmp/a" 2>&1)
echo "$out"
shards=$(job_of shards "$out")
merge=$(job_of merge "$out")
if [[ -n $shards && -n $merge ]]; then
  pass "submitted 4 shards as array job $shards and the merge as job $merge"
  limits=$(scontrol show job "$shards" | grep -o "TimeLimit=[^ ]*" | sort -u)
  [[ $limits == "TimeLimit=00:20:00" ]] &&
    pass "--slurm-args reach sbatch (time limit of every shard: 20 min)" ||
    fail "--slurm-args: the shards' time limits are '$limits', not 20 min"
  wait_jobs "$shards,$merge"
  [[ $(job_state "$merge") == COMPLETED ]] && pass "the merge job completed" ||
    fail "merge job $merge is $(job_state "$merge"): $(cat "$tmp"/a/slurm/logs/merge.* 2>/dev/null)"
  if [[ -f "$tmp/a/merged/kpi.csv" && $(table "$tmp/a/merged/kpi.csv") == "$expected" ]]; then
    pass "the merged table of 4 Slurm shards equals the unsharded table"
  else
    fail "the merged table differs from the unsharded one"
    diff <(echo "$expected") <(table "$tmp/a/merged/kpi.csv" 2>&1) | head -20
  fi
else
  fail "bench --slurm did not print the job ids"
fi

# 2. A shard cancelled while it runs is detected, and submitting again reruns only it.
out=$("$jitstar" bench "${campaign[@]}" --slurm 4 --out "$tmp/b" 2>&1)
echo "$out"
shards=$(job_of shards "$out")
merge=$(job_of merge "$out")
victim=2
for ((i = 0; i < 600; i++)); do
  state=$(squeue -h -o %T -j "${shards}_$victim" 2>/dev/null)
  stored=$(find "$tmp/b/shards/$victim/runs" -name '*.json' 2>/dev/null | wc -l)
  [[ $state == RUNNING && $stored -ge 1 ]] && break
  [[ -z $state && $i -gt 10 ]] && break
  sleep 0.1
done
if [[ $state == RUNNING ]]; then
  scancel "${shards}_$victim"
  pass "cancelled shard $victim (array task ${shards}_$victim) after $stored of its 6 runs"
else
  fail "shard $victim was not seen running (state '${state}')"
fi
wait_jobs "$shards,$merge"
[[ $(job_state "$merge") == CANCELLED && ! -e "$tmp/b/merged" ]] &&
  pass "the merge job was dropped (a shard failed)" ||
  fail "merge job $merge is $(job_state "$merge") after a cancelled shard"
status=$("$jitstar" bench status "$tmp/b" 2>&1)
code=$?
echo "$status"
[[ $code == 3 && $status == *"shard $victim/4: "* && $(grep -c '^shard ' <<<"$status") == 1 ]] &&
  pass "bench status names shard $victim as missing or incomplete (exit 3)" ||
  fail "bench status (exit $code) does not name just shard $victim"
before=$(find "$tmp/b/shards" -name '*.json' -path '*/runs/*' -printf '%p %T@\n' | sort)
out=$("$jitstar" bench "${campaign[@]}" --slurm 4 --out "$tmp/b" 2>&1)
echo "$out"
shards=$(job_of shards "$out")
merge=$(job_of merge "$out")
[[ $out == *"shards: job $shards (array $victim)"* ]] &&
  pass "submitting again submits only shard $victim" ||
  fail "submitting again did not submit just shard $victim"
wait_jobs "$shards,$merge"
after=$(find "$tmp/b/shards" -name '*.json' -path '*/runs/*' -printf '%p %T@\n' | sort)
[[ -z $(comm -23 <(echo "$before") <(echo "$after")) ]] &&
  pass "the stored runs were kept ($(wc -l <<<"$before") of 24), only missing runs ran" ||
  fail "stored runs were rewritten by the rerun"
if [[ $(job_state "$merge") == COMPLETED && -f "$tmp/b/merged/kpi.csv" &&
  $(table "$tmp/b/merged/kpi.csv") == "$expected" ]]; then
  pass "after the rerun the merged table equals the unsharded table"
else
  fail "after the rerun: merge job $(job_state "$merge"), table differs or is missing"
fi

finish
