#!/bin/sh
# make check-slurm: the quick atlas on a real single-node Slurm.
#
# Starts munged, slurmctld and slurmd as root on this host from a
# slurm.conf written into a temporary directory (ports away from the
# defaults, state, spool, logs and pids there too), then:
#   1. make -j1 atlas-quick, and again with -j2: byte-identical outputs;
#   2. make -j4 atlas-quick LAUNCH='srun -n1 -c1 --quiet': identical again;
#   3. the same run (each job slowed at its start) with one running job
#      cancelled by scancel: that point fails, the others complete; a
#      rerun computes exactly the missing points and the outputs are
#      identical again;
# and stops the daemons by their pids.  Each run starts from no atlas
# outputs at all.  Prints PASS/FAIL lines and "N passed, N failed".
: "${BIN:=bin}"
T=$(mktemp -d /tmp/check-slurm.XXXXXX)
chmod 755 "$T"
passed=0 failed=0
pass() { echo "PASS check-slurm: $1"; passed=$((passed + 1)); }
fail() { echo "FAIL check-slurm: $1"; failed=$((failed + 1)); }
stop() {
    for d in slurmd slurmctld munged; do
        [ -s "$T/$d.pid" ] && kill "$(cat "$T/$d.pid")" 2>/dev/null
    done
    sleep 1
    for d in slurmd slurmctld munged; do
        [ -s "$T/$d.pid" ] && kill -9 "$(cat "$T/$d.pid")" 2>/dev/null
    done
    rm -rf "$T"
}
trap stop EXIT
trap 'exit 130' INT TERM
finish() { echo "check-slurm: $passed passed, $failed failed"; [ "$failed" -eq 0 ]; exit $?; }

[ "$(id -u)" = 0 ] || { fail "the daemons run as root here (SlurmUser=root): run as root"; finish; }
for p in slurmctld slurmd munged srun scancel squeue scontrol sinfo; do
    command -v "$p" >/dev/null || PATH=$PATH:/usr/sbin
    command -v "$p" >/dev/null || { fail "$p not installed (make check-slurm installs slurm-wlm and munge)"; finish; }
done

# ------------------------------------------------------------ daemons ---
host=$(hostname -s)
memory=$(awk '/^MemTotal:/ { print int($2 / 1024 / 2) }' /proc/meminfo)
dd if=/dev/urandom of="$T/munge.key" bs=1024 count=1 2>/dev/null
chmod 400 "$T/munge.key"
mkdir -p "$T/state" "$T/spool"
munged --force --key-file="$T/munge.key" --socket="$T/munge.socket" \
    --pid-file="$T/munged.pid" --log-file="$T/munged.log" --seed-file="$T/munged.seed" \
    2>"$T/munged.err" || { fail "munged did not start: $(cat "$T/munged.err")"; finish; }
# -j4 on fewer CPUs keeps jobs pending; by default they wait for the next
# periodic scheduling pass (8 jobs of 0.5 s on 2 CPUs took 9.2 s here),
# with a pass every second and no batching delay 4.6 s.
cat > "$T/slurm.conf" <<EOF2
ClusterName=checkslurm
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$T/munge.socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
SchedulerParameters=sched_interval=1,batch_sched_delay=0
SlurmctldPort=26817
SlurmdPort=26818
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldLogFile=$T/slurmctld.log
SlurmdLogFile=$T/slurmd.log
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
NodeName=$host CPUs=$(nproc) RealMemory=$memory State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF2
export SLURM_CONF="$T/slurm.conf"
slurmctld 2>"$T/slurmctld.err" || { fail "slurmctld did not start: $(cat "$T/slurmctld.err")"; finish; }
slurmd 2>"$T/slurmd.err" || { fail "slurmd did not start: $(cat "$T/slurmd.err")"; finish; }
i=0
until [ "$(sinfo -h -n "$host" -o %T 2>/dev/null)" = idle ]; do
    i=$((i + 1))
    if [ $i -gt 60 ]; then
        fail "the node did not come up idle in 30 s: $(sinfo 2>&1 | tail -1); $(tail -3 "$T/slurmctld.log")"
        finish
    fi
    sleep 0.5
done
pass "munged, slurmctld and slurmd up on $host ($(nproc) CPUs, partition debug)"
srun -n1 -c1 --quiet true 2>"$T/srun.err" && pass "srun runs a job" ||
    { fail "srun: $(cat "$T/srun.err")"; finish; }

# --------------------------------------------------------------- runs ---
LAUNCH_SLURM='srun -n1 -c1 --quiet'
outputs() { # copies the atlas's outputs to $1
    mkdir -p "$1"
    cp -r data/atlas/quick figures/atlas/quick "$1/" && cp report/atlas-quick.md report/atlas-quick.html "$1/"
    rm -f "$1/quick/started.stamp"
}
fresh() { rm -rf data/atlas/quick figures/atlas/quick report/atlas-quick.md report/atlas-quick.html; }
run() { # name, make arguments...; the wall time in $seconds
    name=$1; shift
    start=$(date +%s)
    make --no-print-directory "$@" atlas-quick >"$T/$name.log" 2>&1; rc=$?
    seconds=$(( $(date +%s) - start ))
    return $rc
}
same() { # reference copy, copy, what
    if diff -r "$1" "$2" >"$T/diff" 2>&1; then
        pass "$3: $(find "$2" -type f | wc -l) files byte-identical"
    else
        fail "$3 differ: $(head -5 "$T/diff")"
    fi
}

fresh
run j1 -j1 && outputs "$T/j1" && pass "make -j1 atlas-quick, $seconds s: $(tail -1 "$T/j1.log")" ||
    { fail "make -j1 atlas-quick: $(tail -3 "$T/j1.log")"; finish; }
fresh
run j2 -j2 && outputs "$T/j2" && pass "make -j2 atlas-quick, $seconds s: $(tail -1 "$T/j2.log")" ||
    fail "make -j2 atlas-quick: $(tail -3 "$T/j2.log")"
same "$T/j1" "$T/j2" "-j1 and -j2 outputs"
fresh
run slurm -j4 LAUNCH="$LAUNCH_SLURM" && outputs "$T/slurm" &&
    pass "make -j4 atlas-quick LAUNCH='$LAUNCH_SLURM', $seconds s: $(tail -1 "$T/slurm.log")" ||
    fail "Slurm run: $(tail -3 "$T/slurm.log")"
jobs=$(grep -c 'JobId=.* done' "$T/slurmctld.log")
[ "$jobs" -gt 100 ] && pass "the Slurm run went through slurmctld: $jobs jobs completed" ||
    fail "only $jobs jobs in the controller's log"
same "$T/j1" "$T/slurm" "-j1 and Slurm outputs"

# One running job cancelled: once a few points are done, the first job
# that is running is cancelled.  An atlas-quick run takes a fraction of a
# second, so a job can end between squeue and scancel, or be cancelled as
# it completes with its work done (the controller then records CANCELLED
# and srun still succeeds: seen in CI once CVODE was built optimised).  So
# in this run each job sleeps half a second before its program starts
# (slow-start; the outputs are the same), and only a cancellation the
# controller records counts; otherwise the next running job is tried.
# Each run is its own job and make -j4 starts the runs of several points
# before it finishes one, so the first points take a minute or more: the
# loop waits up to 3 minutes.
printf '#!/bin/sh\nsleep 0.5\nexec "$@"\n' > "$T/slow-start"
chmod 755 "$T/slow-start"
LAUNCH_CANCEL="srun -n1 -c1 --quiet --job-name=atlas-step $T/slow-start"
settled() { # JOB: its state once it has stopped running
    k=0
    while [ $k -lt 50 ]; do
        state=$(scontrol show job "$1" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p')
        case $state in RUNNING|COMPLETING|PENDING) ;; *) echo "$state"; return ;; esac
        k=$((k + 1))
        sleep 0.1
    done
}
fresh
make --no-print-directory -j4 atlas-quick LAUNCH="$LAUNCH_CANCEL" >"$T/cancel.log" 2>&1 &
make_pid=$!
cancelled=
i=0
while [ -z "$cancelled" ] && [ $i -lt 1800 ]; do
    i=$((i + 1))
    sleep 0.1
    [ "$(find data/atlas/quick/points -name '*.dat' 2>/dev/null | wc -l)" -ge 2 ] || continue
    job=$(squeue -h -t R -n atlas-step -o %i | head -n 1)
    [ -n "$job" ] && scancel "$job" 2>/dev/null &&
        [ "$(settled "$job")" = CANCELLED ] && cancelled=$job
done
wait $make_pid; status=$?
missing=$(sed -n 's/^ATLAS_POINTS += \(.*\)/\1.dat/p' data/atlas/quick/points.mk | while read -r f; do [ -e "$f" ] || echo "$f"; done)
nmissing=$(echo "$missing" | sed '/^$/d' | wc -l)
if [ -n "$cancelled" ] && [ $status -ne 0 ] && [ "$nmissing" -ge 1 ] &&
   grep -q "$nmissing failed" "$T/cancel.log"; then
    pass "scancel of job $cancelled: make exits $status, $nmissing point missing, the summary says so: $(grep " points: " "$T/cancel.log" | tail -1)"
else
    fail "cancel: job '$cancelled', status $status, $nmissing missing; $(tail -2 "$T/cancel.log")"
fi
awk '!/^#/ && NF > 4 && $4 == 0 { n++ } END { exit !(n >= 1) }' data/atlas/quick/*.dat &&
    pass "the collector keeps the missing point as a row with computed = 0" ||
    fail "the collector dropped the missing point"
touch "$T/before-rerun"
sleep 1
run rerun -j4 LAUNCH="$LAUNCH_SLURM" && outputs "$T/rerun" || fail "rerun: $(tail -3 "$T/rerun.log")"
recomputed=$(find data/atlas/quick/points -name '*.dat' -newer "$T/before-rerun" | sort)
if [ "$recomputed" = "$(echo "$missing" | sed '/^$/d' | sort)" ] &&
   grep -q ": $nmissing computed, 0 failed, $((40 - nmissing)) skipped as up to date" "$T/rerun.log"; then
    pass "the rerun computed exactly the $nmissing missing point(s): $(tail -1 "$T/rerun.log")"
else
    fail "rerun computed: $recomputed; missing were: $missing; $(tail -1 "$T/rerun.log")"
fi
same "$T/j1" "$T/rerun" "-j1 and the cancelled-then-rerun Slurm outputs"
finish
