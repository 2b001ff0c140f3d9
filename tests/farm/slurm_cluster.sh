# A one-node Slurm cluster on this machine, for the farm tests (docs/farm.md).
#
# Source this file, then:
#   slurm_cluster_start DIR   # munged + slurmctld + slurmd, everything under DIR, loopback only
#   ...                       # sbatch/squeue/scancel/scontrol use it (SLURM_CONF is exported)
#   slurm_cluster_stop        # stops the daemons it started (by pid) and leaves DIR to the caller
# Or run it: `bash tests/farm/slurm_cluster.sh selftest` brings a cluster up, runs a 3-task
# array job, checks its output and tears everything down.
#
# Everything lives in DIR: the munge key, munged's socket, slurm.conf, state, spool and logs.
# The ports are picked free at random, the cluster name is unique, so several instances (two
# test runs, CI beside a developer) never share anything. Start needs root (slurmd runs the
# jobs as their user, here root) and Debian's slurm-wlm and munge (scripts/setup installs them);
# a missing program is an error, not a skip. The caller must call slurm_cluster_stop on every
# exit path (a trap): slurm_cluster_start itself stops what it started when it fails.

# slurm_cluster_isolate SCRIPT ARGS...: re-runs SCRIPT in a private network namespace whose
# only way in or out is the loopback (slurmctld and slurmd bind every interface: Slurm has no
# bind address), so the cluster is reachable from this machine's 127.0.0.1 only and its ports
# can collide with nothing. Call it first thing in a test, before making temporary files (exec drops traps).
# Where namespaces are not allowed (a container without CAP_SYS_ADMIN) it says so and goes on
# in the host's network: random free ports, still only 127.0.0.1 in slurm.conf.
slurm_cluster_isolate() {
  [ -n "${SLURM_CLUSTER_NETNS:-}" ] && return 0
  export SLURM_CLUSTER_NETNS=1
  local ip
  ip=$(command -v ip || echo /usr/sbin/ip)
  # Slurm asks getaddrinfo(AI_ADDRCONFIG) for its listening address, which wants one address
  # besides the loopback's: a veth pair (its two ends both in the namespace, so it leads
  # nowhere) with a link-local address.
  local setup='"$0" link set lo up && "$0" link add wcfarm0 type veth peer name wcfarm1 &&
    "$0" addr add 169.254.77.1/32 dev wcfarm0 && "$0" link set wcfarm0 up &&
    "$0" link set wcfarm1 up'
  if unshare --net -- bash -c "$setup" "$ip" 2>/dev/null; then
    exec unshare --net -- bash -c "$setup"' && exec bash "$@"' "$ip" "$@"
  fi
  echo "slurm_cluster: note: no private network namespace (unshare --net failed); the daemons" \
    "listen on random free ports of every interface" >&2
}

SLURM_CLUSTER_PIDS=()
SLURM_CLUSTER_DIR=

_slurm_log() { echo "slurm_cluster: $*" >&2; }

# A TCP port on 127.0.0.1 that nothing listens on, in a range away from the usual services.
_slurm_free_port() {
  local p used
  used=$(ss -Htan 2>/dev/null | awk '{print $4}' | sed 's/.*://' | sort -u)
  for _ in $(seq 200); do
    p=$((20000 + RANDOM % 20000))
    if ! grep -qx "$p" <<<"$used"; then
      echo "$p"
      return 0
    fi
  done
  return 1
}

# Waits up to $1 seconds for the command $2... to succeed.
_slurm_wait_for() {
  local limit=$1
  shift
  local t0=$SECONDS
  until "$@" >/dev/null 2>&1; do
    if ((SECONDS - t0 >= limit)); then return 1; fi
    sleep 0.2
  done
}

_slurm_write_conf() {
  local d=$1 name=$2 node=$3 cport=$4 dport=$5 cpus=$6 mem=$7
  : >"$d/plugstack.conf"
  cat >"$d/slurm.conf" <<EOF
# Written by tests/farm/slurm_cluster.sh: one node, loopback only, everything under $d.
ClusterName=$name
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$cport
SlurmdPort=$dport
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$d/munge/munge.socket
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool/%n
SlurmctldPidFile=$d/slurmctld.pid
SlurmdPidFile=$d/slurmd.pid
SlurmctldLogFile=$d/log/slurmctld.log
SlurmdLogFile=$d/log/slurmd.log
PlugStackConfig=$d/plugstack.conf
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SwitchType=switch/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
MinJobAge=300
KillWait=5
SchedulerParameters=sched_interval=1
NodeName=$node NodeAddr=127.0.0.1 NodeHostname=$node CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=debug Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
}

slurm_cluster_stop() {
  local p
  # Newest first: slurmd, slurmctld, munged.
  for ((i = ${#SLURM_CLUSTER_PIDS[@]} - 1; i >= 0; i--)); do
    p=${SLURM_CLUSTER_PIDS[i]}
    kill "$p" 2>/dev/null || true
  done
  for p in "${SLURM_CLUSTER_PIDS[@]}"; do
    for _ in $(seq 50); do
      kill -0 "$p" 2>/dev/null || break
      sleep 0.1
    done
    kill -9 "$p" 2>/dev/null || true
    wait "$p" 2>/dev/null || true
  done
  SLURM_CLUSTER_PIDS=()
}

# Prints the tail of the daemons' logs (for a failure message).
slurm_cluster_logs() {
  local f
  for f in "$SLURM_CLUSTER_DIR"/log/*.log; do
    [ -f "$f" ] || continue
    echo "---- $f (last 20 lines)"
    tail -n 20 "$f"
  done
}

slurm_cluster_start() {
  local d=$1
  local tool
  for tool in munged mungekey slurmctld slurmd sbatch squeue scontrol scancel sinfo ss; do
    if ! command -v "$tool" >/dev/null 2>&1 && [ ! -x "/usr/sbin/$tool" ]; then
      _slurm_log "error: '$tool' not found (scripts/setup installs slurm-wlm and munge)"
      return 1
    fi
  done
  if [ "$(id -u)" -ne 0 ]; then
    _slurm_log "error: starting slurmd needs root"
    return 1
  fi
  export PATH="$PATH:/usr/sbin"
  SLURM_CLUSTER_DIR=$d
  mkdir -p "$d/munge" "$d/state" "$d/spool" "$d/log"
  chmod 700 "$d/munge"

  # munge: a fresh key, the daemon on its own socket.
  if ! mungekey --create --keyfile="$d/munge/munge.key" --bits=1024 2>"$d/log/mungekey.err"; then
    dd if=/dev/urandom of="$d/munge/munge.key" bs=1 count=1024 status=none || return 1
  fi
  chmod 600 "$d/munge/munge.key"
  munged --foreground --force --socket="$d/munge/munge.socket" \
    --key-file="$d/munge/munge.key" --pid-file="$d/munge/munged.pid" \
    --log-file="$d/log/munged.log" --seed-file="$d/munge/munged.seed" \
    >"$d/log/munged.out" 2>&1 &
  SLURM_CLUSTER_PIDS+=($!)
  if ! _slurm_wait_for 15 test -S "$d/munge/munge.socket"; then
    _slurm_log "error: munged did not start within 15 s"
    cat "$d/log/munged.out" >&2
    slurm_cluster_stop
    return 1
  fi

  # slurm.conf: this host as the only node with its real CPU count and memory.
  local node cpus mem cport dport name
  node=$(hostname -s)
  cpus=$(slurmd -C | sed -n 's/.*CPUs=\([0-9]*\).*/\1/p' | head -n1)
  mem=$(slurmd -C | sed -n 's/.*RealMemory=\([0-9]*\).*/\1/p' | head -n1)
  if [ -z "$cpus" ] || [ -z "$mem" ]; then
    _slurm_log "error: 'slurmd -C' gave no CPU count or memory"
    slurm_cluster_stop
    return 1
  fi
  cport=$(_slurm_free_port) && dport=$(_slurm_free_port) || {
    _slurm_log "error: no free port"
    slurm_cluster_stop
    return 1
  }
  while [ "$dport" = "$cport" ]; do dport=$(_slurm_free_port); done
  name="wc$$$RANDOM"
  _slurm_write_conf "$d" "$name" "$node" "$cport" "$dport" "$cpus" "$mem"
  export SLURM_CONF="$d/slurm.conf"
  SLURM_CLUSTER_CPUS=$cpus
  SLURM_CLUSTER_NODE=$node

  slurmctld -D -c -f "$SLURM_CONF" >"$d/log/slurmctld.out" 2>&1 &
  SLURM_CLUSTER_PIDS+=($!)
  if ! _slurm_wait_for 30 scontrol ping; then
    _slurm_log "error: slurmctld did not answer within 30 s"
    slurm_cluster_logs >&2
    slurm_cluster_stop
    return 1
  fi
  slurmd -D -N "$node" -f "$SLURM_CONF" >"$d/log/slurmd.out" 2>&1 &
  SLURM_CLUSTER_PIDS+=($!)
  # Ready: the node is idle in the partition.
  if ! _slurm_wait_for 30 bash -c '[ "$(sinfo -h -N -o %T | head -n1)" = idle ]'; then
    _slurm_log "error: node $node not idle within 30 s ($(sinfo -h -N -o %T 2>&1 | head -n1))"
    slurm_cluster_logs >&2
    slurm_cluster_stop
    return 1
  fi
  _slurm_log "up: cluster $name, node $node ($cpus CPUs), slurmctld 127.0.0.1:$cport, slurmd :$dport"
}

# Waits up to $2 seconds for job $1 to leave the queue.
slurm_wait_job() {
  local job=$1 limit=$2
  _slurm_wait_for "$limit" bash -c "[ -z \"\$(squeue -h -j $job -o %i 2>/dev/null)\" ]"
}

_slurm_selftest() {
  local d rc=0 job out
  d=$(mktemp -d)
  trap 'slurm_cluster_stop; rm -rf "$d"' EXIT
  slurm_cluster_start "$d/cluster" || return 1
  mkdir -p "$d/out"
  cat >"$d/array.sh" <<'EOF'
#!/bin/bash
#SBATCH --array=1-3
#SBATCH --cpus-per-task=1
echo "task $SLURM_ARRAY_TASK_ID of job $SLURM_ARRAY_JOB_ID on $(hostname -s)" >"$OUTDIR/task.$SLURM_ARRAY_TASK_ID"
EOF
  out=$(OUTDIR="$d/out" sbatch --parsable -o "$d/out/log.%a" "$d/array.sh") || return 1
  job=${out%%;*}
  if ! slurm_wait_job "$job" 60; then
    echo "selftest: job $job still queued after 60 s" >&2
    rc=1
  fi
  for i in 1 2 3; do
    if ! grep -q "^task $i of job $job" "$d/out/task.$i" 2>/dev/null; then
      echo "selftest: array task $i wrote no output" >&2
      rc=1
    fi
  done
  [ "$rc" -eq 0 ] && echo "selftest: array job $job ran its 3 tasks on a $SLURM_CLUSTER_CPUS-CPU node"
  return "$rc"
}

if [ "${BASH_SOURCE[0]}" = "$0" ]; then
  case "${1:-}" in
    selftest)
      slurm_cluster_isolate "$0" "$@"
      _slurm_selftest
      ;;
    *)
      echo "usage: bash $0 selftest   (or source it and call slurm_cluster_start DIR)" >&2
      exit 2
      ;;
  esac
fi
