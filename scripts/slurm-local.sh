#!/usr/bin/env bash
# A real one-node SLURM cluster on 127.0.0.1 (munged + slurmctld + slurmd started by hand, no
# systemd) for the tests of gsx's SLURM executor and for CI; see docs/cluster.md.
# Debian 12, as root. Installs slurmctld/slurmd/slurm-client/munge the first time.
# Usage: scripts/slurm-local.sh start    install if needed, start, wait until a smoke job has run
#        scripts/slurm-local.sh stop     cancel every job, shut the daemons down
#        scripts/slurm-local.sh status   print "up" (exit 0) or "down" (exit 1)
# start and stop are idempotent. Logs: /var/log/slurm/*.log. Harmless log noise:
# "mpi/pmix_v4 ... can not load PMIx library", "Could not open node state file".
set -euo pipefail

conf=/etc/slurm/slurm.conf
logdir=/var/log/slurm
rundir=/run/slurm
munge_pid=/run/munge/munged.pid
timeout_s=60

say() { echo "slurm-local: $*"; }
die() { echo "slurm-local: error: $*" >&2; exit 1; }

host() { hostname -s; }

# The PID in pid file $1 if it is a live (not zombie) process whose command is $2.
read_pid() {
  local pid
  pid=$({ tr -dc '0-9' <"$1"; } 2>/dev/null || true)
  [[ -n "$pid" ]] && proc_alive "$pid" "$2" && echo "$pid"
}
proc_alive() {
  local stat
  [[ "$(cat "/proc/$1/comm" 2>/dev/null)" == "$2" ]] || return 1
  stat=$(cat "/proc/$1/stat" 2>/dev/null) || return 1
  stat=${stat##*) }
  [[ "${stat%% *}" != Z ]]
}
pid_alive() { read_pid "$1" "$2" >/dev/null; }

# Waits up to $3 tenths of a second for process $1 (command $2) to exit.
wait_exit() {
  local i
  for ((i = 0; i < $3; i++)); do
    proc_alive "$1" "$2" || return 0
    sleep 0.1
  done
  return 1
}

# TERM (then, after 10 s, KILL) process $1 (command $2), by PID only; waits for it to exit.
stop_proc() {
  local pid="$1" name="$2"
  [[ -n "$pid" ]] && proc_alive "$pid" "$name" || return 0
  kill -TERM "$pid" 2>/dev/null || true
  wait_exit "$pid" "$name" 100 && return 0
  say "$name (pid $pid) ignored TERM for 10 s; sending KILL"
  kill -KILL "$pid" 2>/dev/null || true
  wait_exit "$pid" "$name" 50 || say "$name (pid $pid) still there after KILL"
}

controller_up() {
  [[ -r "$conf" ]] && command -v scontrol >/dev/null || return 1
  timeout 15 scontrol ping 2>/dev/null | grep -q ' is UP'
}

node_state() { timeout 15 sinfo -h -n "$(host)" -o %T 2>/dev/null | head -n1; }

# Up: controller answers, the local slurmd and munged live (sinfo notices a dead slurmd only after
# SlurmdTimeout), and the node is usable.
is_up() {
  controller_up || return 1
  pid_alive "$rundir/slurmd.pid" slurmd && pid_alive "$munge_pid" munged || return 1
  [[ "$(node_state)" =~ ^(idle|mixed|allocated)$ ]]
}

install_slurm() {
  local pkgs=(slurmctld slurmd slurm-client munge)
  export DEBIAN_FRONTEND=noninteractive
  local apt=(apt-get install -y --no-install-recommends -o DPkg::Lock::Timeout=900 "${pkgs[@]}")
  say "installing ${pkgs[*]}"
  if ! "${apt[@]}"; then
    apt-get -o DPkg::Lock::Timeout=900 update -qq
    "${apt[@]}"
  fi
}

write_conf() {
  local h node
  h=$(host)
  # slurmd -C line 1: "NodeName=<h> CPUs=... RealMemory=..."; keep all but NodeName.
  node=$(slurmd -C | head -n1 | sed -E 's/^NodeName=[^ ]+ *//')
  [[ -n "$node" ]] || die "slurmd -C printed no node description"
  install -d -m 0755 /etc/slurm
  cat >"$conf" <<EOF
# Written by gsx scripts/slurm-local.sh: a one-node cluster on 127.0.0.1 for tests.
ClusterName=gsx-local
SlurmctldHost=$h(127.0.0.1)
SlurmUser=slurm
MailProg=/bin/true
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$logdir/jobcomp.log
SchedulerParameters=batch_sched_delay=0
DependencyParameters=kill_invalid_depend
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
EnforcePartLimits=ALL
MinJobAge=86400
KillWait=10
ReturnToService=2
StateSaveLocation=/var/lib/slurm/slurmctld
SlurmdSpoolDir=/var/lib/slurm/slurmd
SlurmctldPidFile=$rundir/slurmctld.pid
SlurmdPidFile=$rundir/slurmd.pid
SlurmctldLogFile=$logdir/slurmctld.log
SlurmdLogFile=$logdir/slurmd.log
NodeName=$h NodeAddr=127.0.0.1 NodeHostname=$h $node State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
}

# Waits (until the shared deadline) for "$@" to succeed; dies naming the logs otherwise.
deadline=0
wait_for() {
  local what="$1"; shift
  until "$@"; do
    if ((SECONDS >= deadline)); then
      die "$what not reached within ${timeout_s} s; see $logdir/*.log (slurmctld.log, slurmd.log)"
    fi
    sleep 0.2
  done
}

node_idle() { [[ "$(node_state)" == idle ]]; }

smoke_id=""
smoke_done() {
  local st
  st=$(timeout 15 scontrol show job -o "$smoke_id" 2>/dev/null | grep -o 'JobState=[A-Z_]*' || true)
  case "$st" in
    JobState=COMPLETED) return 0 ;;
    JobState=PENDING | JobState=CONFIGURING | JobState=RUNNING | JobState=COMPLETING | "") return 1 ;;
    *) die "smoke job $smoke_id ended in ${st#JobState=}; see $logdir/*.log" ;;
  esac
}

cmd_start() {
  [[ $(id -u) -eq 0 ]] || die "must run as root"
  local t0=$SECONDS
  if ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null ||
    ! command -v sbatch >/dev/null || ! command -v munged >/dev/null; then
    install_slurm
  fi
  if is_up; then
    say "already running (controller UP, node $(node_state))"
    return 0
  fi
  # Partly up (e.g. one daemon died): start over from a clean state.
  if pid_alive "$rundir/slurmctld.pid" slurmctld || pid_alive "$rundir/slurmd.pid" slurmd; then
    say "partly running; restarting"
    cmd_stop
  fi
  deadline=$((SECONDS + timeout_s))

  # munge
  [[ -s /etc/munge/munge.key ]] || runuser -u munge -- mungekey --create
  install -d -o munge -g munge -m 0755 /run/munge
  if ! pid_alive "$munge_pid" munged; then
    runuser -u munge -- /usr/sbin/munged --origin=127.0.0.1 || die "munged failed to start"
  fi
  wait_for "munge (munge -n | unmunge)" bash -c 'munge -n | unmunge >/dev/null 2>&1'

  # slurm
  write_conf
  install -d -o slurm -g slurm -m 0755 /var/lib/slurm/slurmctld "$logdir" "$rundir"
  install -d -o root -g root -m 0755 /var/lib/slurm/slurmd
  /usr/sbin/slurmctld -c || die "slurmctld failed to start; see $logdir/slurmctld.log"
  wait_for "slurmctld answering scontrol ping" controller_up
  /usr/sbin/slurmd || die "slurmd failed to start; see $logdir/slurmd.log"
  wait_for "node $(host) idle in sinfo" node_idle

  # A smoke job, so that the first scheduling pass is behind us.
  smoke_id=$(cd /tmp && sbatch --parsable --job-name=slurm-local-smoke --output=/dev/null \
    --wrap true) || die "sbatch of the smoke job failed; see $logdir/*.log"
  smoke_id=${smoke_id%%;*}
  wait_for "smoke job $smoke_id COMPLETED" smoke_done
  say "up in $((SECONDS - t0)) s (host $(host), 127.0.0.1; smoke job $smoke_id done)"
}

cmd_stop() {
  local t0=$SECONDS i ids ctld slurmd munged
  ctld=$(read_pid "$rundir/slurmctld.pid" slurmctld || true)
  slurmd=$(read_pid "$rundir/slurmd.pid" slurmd || true)
  munged=$(read_pid "$munge_pid" munged || true)
  if controller_up; then
    ids=$(timeout 15 squeue -h -o %i 2>/dev/null | sed 's/_.*//' | sort -u || true)
    if [[ -n "$ids" ]]; then
      # shellcheck disable=SC2086
      scancel $ids 2>/dev/null || true
      for ((i = 0; i < 150; i++)); do  # 30 s; KillWait=10 bounds a job's TERM grace
        [[ -z "$(timeout 15 squeue -h -t PD,CF,R,CG,S -o %i 2>/dev/null)" ]] && break
        sleep 0.2
      done
      ((i < 150)) || say "jobs still active after 30 s; shutting down anyway"
    fi
    timeout 30 scontrol shutdown >/dev/null 2>&1 || true
    [[ -z "$ctld" ]] || wait_exit "$ctld" slurmctld 200 || true
    [[ -z "$slurmd" ]] || wait_exit "$slurmd" slurmd 200 || true
  fi
  # Whatever did not exit (or a controller that no longer answered): by PID.
  stop_proc "$slurmd" slurmd
  stop_proc "$ctld" slurmctld
  stop_proc "$munged" munged
  say "stopped in $((SECONDS - t0)) s"
}

cmd_status() {
  if is_up; then
    echo up
  else
    echo down
    return 1
  fi
}

case "${1:-}" in
  start) cmd_start ;;
  stop) cmd_stop ;;
  status) cmd_status ;;
  *) echo "usage: $0 start|stop|status" >&2; exit 2 ;;
esac
