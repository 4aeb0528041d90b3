# A one-node Slurm cluster on localhost in a temporary folder, for scripts/slurm-test.sh.
# Source it, then: install_slurm, start_cluster DIR, ..., stop_cluster (also from a trap).
# Every daemon runs in the foreground of a background job, so its PID is known and it is
# stopped by that PID; nothing outside DIR is configured or touched.

cluster_dir=""
cluster_pids=()

# Installs Debian's slurm-wlm and munge when missing (as root). Returns 1 if impossible.
install_slurm() {
  local missing=0 cmd
  for cmd in munged slurmctld slurmd sbatch squeue scancel sinfo; do
    command -v "$cmd" >/dev/null 2>&1 || missing=1
  done
  ((missing == 0)) && return 0
  if [[ $(id -u) != 0 ]] || ! command -v apt-get >/dev/null 2>&1; then
    echo "slurm-wlm and munge are not installed (and cannot be installed without root apt-get)"
    return 1
  fi
  echo "installing slurm-wlm and munge with apt-get"
  # Daemons are not started by the packages here: policy-rc.d is not touched, and without
  # systemd as init nothing is started anyway; the test starts its own.
  if ! DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
    slurm-wlm munge >"${TMPDIR:-/tmp}/jitstar-slurm-apt.log" 2>&1; then
    DEBIAN_FRONTEND=noninteractive apt-get update >/dev/null 2>&1 || true
    DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      slurm-wlm munge >"${TMPDIR:-/tmp}/jitstar-slurm-apt.log" 2>&1 || {
      tail -5 "${TMPDIR:-/tmp}/jitstar-slurm-apt.log"
      return 1
    }
  fi
}

# Starts munged, slurmctld and slurmd with a configuration in $1; exports SLURM_CONF.
# Returns 1 (after printing the daemons' logs) if the node does not come up.
start_cluster() {
  cluster_dir=$1
  local d=$cluster_dir
  mkdir -p "$d/state" "$d/spool"
  # munged checks that its key is private and its folders are not writable by others.
  chmod 0755 "$d"
  head -c 1024 /dev/urandom >"$d/munge.key"
  chmod 0400 "$d/munge.key"
  munged -F -f --key-file="$d/munge.key" --socket="$d/munge.sock" \
    --pid-file="$d/munged.pid" --log-file="$d/munged.log" --seed-file="$d/munged.seed" \
    >"$d/munged.out" 2>&1 &
  cluster_pids+=($!)
  local i
  for ((i = 0; i < 50; i++)); do
    [[ -S "$d/munge.sock" ]] && break
    sleep 0.1
  done
  if [[ ! -S "$d/munge.sock" ]]; then
    echo "munged did not start:"
    cat "$d/munged.out"
    return 1
  fi

  # Random ports, so that a Slurm already on the machine (or a second test) is not hit.
  local port=$((20000 + RANDOM % 20000))
  cat >"$d/slurm.conf" <<EOF
ClusterName=jitstartest
SlurmctldHost=$(hostname -s)(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$d/munge.sock
SlurmUser=$(id -un)
SlurmdUser=root
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool
SlurmctldPidFile=$d/slurmctld.pid
SlurmdPidFile=$d/slurmd.pid
SlurmctldLogFile=$d/slurmctld.log
SlurmdLogFile=$d/slurmd.log
PlugStackConfig=$d/plugstack.conf
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SwitchType=switch/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
KillWait=5
MinJobAge=600
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
NodeName=localhost NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=jitstar Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
  : >"$d/plugstack.conf"
  export SLURM_CONF=$d/slurm.conf
  slurmctld -D -i -f "$SLURM_CONF" >"$d/slurmctld.out" 2>&1 &
  cluster_pids+=($!)
  slurmd -D -N localhost -f "$SLURM_CONF" >"$d/slurmd.out" 2>&1 &
  cluster_pids+=($!)
  for ((i = 0; i < 60; i++)); do
    [[ $(sinfo -h -n localhost -o %T 2>/dev/null) == idle ]] && return 0
    sleep 0.5
  done
  echo "the Slurm node did not come up; the daemons' output:"
  tail -n 15 "$d/munged.out" "$d/slurmctld.out" "$d/slurmd.out" 2>/dev/null
  return 1
}

# Cancels every job of the test cluster, then stops the daemons by their PIDs.
stop_cluster() {
  [[ -n "$cluster_dir" ]] || return 0
  local i pid env
  if [[ -n "${SLURM_CONF:-}" ]] && ((${#cluster_pids[@]} > 1)); then
    scancel --quiet --user="$(id -un)" 2>/dev/null || true
    for ((i = 0; i < 40; i++)); do
      [[ -z $(squeue -h -o %i 2>/dev/null) ]] && break
      sleep 0.5
    done
  fi
  # slurmd first, munged last: the other daemons talk to munged while they stop.
  for ((i = ${#cluster_pids[@]} - 1; i >= 0; i--)); do
    pid=${cluster_pids[i]}
    kill "$pid" 2>/dev/null && wait "$pid" 2>/dev/null
  done
  # Job processes that outlived their slurmstepd (they carry this cluster's SLURM_CONF).
  for pid in /proc/[0-9]*; do
    pid=${pid#/proc/}
    [[ $pid == "$$" ]] && continue
    env=$(tr '\0' '\n' 2>/dev/null <"/proc/$pid/environ") 2>/dev/null || continue
    if grep -qx "SLURM_CONF=$cluster_dir/slurm.conf" <<<"$env" && grep -q "^SLURM_JOB_ID=" <<<"$env"; then
      kill -9 "$pid" 2>/dev/null || true
    fi
  done
  cluster_pids=()
  cluster_dir=""
}
