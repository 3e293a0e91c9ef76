#!/bin/sh
# make check-slurm: the quick atlas on a real single-node Slurm.
#
# Starts munged, slurmctld and slurmd as root on this host from a
# slurm.conf written into a temporary directory (ports SLURM_PORTS, away
# from the defaults; state, spool, logs and pids there too), then:
#   1. make -j atlas-quick inside one allocation (salloc), each program a
#      job step (LAUNCH='srun --exclusive -n1 -c1 --quiet'): byte-identical
#      to the quick atlas that make built without Slurm (the reference,
#      which make check-slurm makes first);
#   2. a small atlas of its own (ATLAS_SMALL points), each program its own
#      job (LAUNCH='srun -n1 -c1 --quiet', slowed at its start), with one
#      running job cancelled by scancel: that point fails, the others
#      complete; a rerun computes exactly the missing points, and the
#      outputs are byte-identical to the same atlas made without Slurm,
#      at -j1 and at -j2;
# and stops the daemons by their pids.  Job steps in one allocation wait
# for no scheduling pass, which separate jobs do: the whole quick atlas
# runs as steps, and only the cancellation, which needs jobs, runs as jobs
# on a few points.  Prints PASS/FAIL lines and "N passed, N failed".
: "${BIN:=bin}" "${SLURM_PORTS:=26817-26818}"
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
# Loopback addresses: this host's name need not resolve (in a fresh
# debootstrap root it did not: slurmd 'Unable to resolve').
SlurmctldHost=$host(127.0.0.1)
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
SlurmctldPort=${SLURM_PORTS%-*}
SlurmdPort=${SLURM_PORTS#*-}
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldLogFile=$T/slurmctld.log
SlurmdLogFile=$T/slurmd.log
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=$memory State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF2
export SLURM_CONF="$T/slurm.conf"
slurmctld 2>"$T/slurmctld.err" ||
    { fail "slurmctld did not start: $(cat "$T/slurmctld.err"; tail -n 3 "$T/slurmctld.log" 2>/dev/null)"; finish; }
# Without /sys/fs/cgroup slurmd exits at once and says why only in its log.
slurmd 2>"$T/slurmd.err" ||
    { fail "slurmd did not start: $(cat "$T/slurmd.err"; tail -n 3 "$T/slurmd.log" 2>/dev/null)"; finish; }
# Up to 30 s of the clock, each look bounded too: a controller that does
# not answer would make sinfo wait its own timeout at every look.
deadline=$(( $(date +%s) + 30 ))
until [ "$(timeout 3 sinfo -h -n "$host" -o %T 2>/dev/null)" = idle ]; do
    if [ "$(date +%s)" -ge $deadline ]; then
        fail "the node did not come up idle in 30 s: $(timeout 3 sinfo 2>&1 | tail -1); $(tail -n 3 "$T/slurmd.log")"
        finish
    fi
    sleep 0.5
done
pass "munged, slurmctld and slurmd up on $host ($(nproc) CPUs, partition debug)"
srun -n1 -c1 --quiet true 2>"$T/srun.err" && pass "srun runs a job" ||
    { fail "srun: $(cat "$T/srun.err")"; finish; }

# --------------------------------------------------------------- runs ---
outputs() { # NAME COPY: the atlas NAME's outputs, copied to COPY
    mkdir -p "$2"
    cp -r "data/atlas/$1" "figures/atlas/$1" "$2/" && cp "report/atlas-$1.md" "report/atlas-$1.html" "$2/"
    rm -f "$2/$1/started.stamp"
}
fresh() { rm -rf "data/atlas/$1" "data/atlas/$1.lock" "figures/atlas/$1" "report/atlas-$1.md" "report/atlas-$1.html"; }
run() { # name, make arguments...; the wall time in $seconds
    name=$1; shift
    start=$(date +%s)
    "$@" >"$T/$name.log" 2>&1; rc=$?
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

# 1. The quick atlas as job steps of one allocation, against make's own.
# The pipeline's quick atlas is put back as it was, times and all, at the
# end, so that the report built from it stays up to date.
[ -f report/atlas-quick.html ] && outputs quick "$T/reference" ||
    { fail "no quick atlas to compare with (make check-slurm makes it first)"; finish; }
mkdir -p "$T/kept/data" "$T/kept/figures" "$T/kept/report"
cp -a data/atlas/quick "$T/kept/data/" && cp -a figures/atlas/quick "$T/kept/figures/" &&
    cp -a report/atlas-quick.md report/atlas-quick.html "$T/kept/report/" || { fail "could not keep the quick atlas"; finish; }
restore() {
    fresh quick
    cp -a "$T/kept/data/quick" data/atlas/ && cp -a "$T/kept/figures/quick" figures/atlas/ &&
        cp -a "$T/kept/report/atlas-quick.md" "$T/kept/report/atlas-quick.html" report/
}
trap 'restore; stop' EXIT
cpus=$(nproc)
STEPS="srun --exclusive -n1 -c1 --quiet"
fresh quick
run steps salloc -N1 -n"$cpus" --quiet make --no-print-directory -j"$cpus" atlas-quick LAUNCH="$STEPS" &&
    outputs quick "$T/steps" && pass "salloc -n$cpus make -j$cpus atlas-quick LAUNCH='$STEPS', $seconds s: $(tail -1 "$T/steps.log")" ||
    fail "the run in one allocation: $(tail -3 "$T/steps.log")"
steps=$(grep -c 'launch task StepId=' "$T/slurmd.log")
[ "$steps" -gt 100 ] && pass "the run went through slurmd as job steps: $steps steps launched" ||
    fail "only $steps job steps in slurmd's log"
# Its data and figures: the page also records the commit it was built at.
same "$T/reference/quick" "$T/steps/quick" "make's own and the job steps' quick atlas (data and figures)"

# 2. One running job cancelled, on a small atlas of the quick atlas's
# kind: once a point is done, the first job that is running is
# cancelled.  A run takes a fraction of a second, so a job can end
# between squeue and scancel, or be cancelled as it completes with its
# work done (the controller then records CANCELLED and srun still
# succeeds).  So each job sleeps half a second before its program starts
# (slow-start; the outputs are the same), and only a cancellation the
# controller records counts; otherwise the next running job is tried.
ATLAS_SMALL=6
sed -e 's/^families *=.*/families = params\/pm1-sigma-beam.par/' -e "s/^sigma_points *=.*/sigma_points = $ATLAS_SMALL/" \
    -e 's/^m_list *=.*/m_list = 0.4/' params/atlas-quick.par > "$T/atlas-slurmcheck.par"
small=slurmcheck
trap 'fresh $small; restore; stop' EXIT
fresh $small
run small make --no-print-directory -j1 atlas ATLAS="$T/atlas-$small.par" && outputs $small "$T/small" ||
    { fail "the small atlas without Slurm, -j1: $(tail -3 "$T/small.log")"; finish; }
fresh $small
run small-j2 make --no-print-directory -j2 atlas ATLAS="$T/atlas-$small.par" && outputs $small "$T/small-j2" ||
    fail "the small atlas without Slurm, -j2: $(tail -3 "$T/small-j2.log")"
same "$T/small" "$T/small-j2" "the small atlas at -j1 and -j2"
points=$(grep -c '^ATLAS_POINTS += ' data/atlas/$small/points.mk)
printf '#!/bin/sh\nsleep 0.5\nexec "$@"\n' > "$T/slow-start"
chmod 755 "$T/slow-start"
JOBS="srun -n1 -c1 --quiet"
LAUNCH_CANCEL="$JOBS --job-name=atlas-step $T/slow-start"
settled() { # JOB: its state once it has stopped running
    k=0
    while [ $k -lt 50 ]; do
        state=$(scontrol show job "$1" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p')
        case $state in RUNNING|COMPLETING|PENDING) ;; *) echo "$state"; return ;; esac
        k=$((k + 1))
        sleep 0.1
    done
}
fresh $small
make --no-print-directory -j4 atlas ATLAS="$T/atlas-$small.par" LAUNCH="$LAUNCH_CANCEL" >"$T/cancel.log" 2>&1 &
make_pid=$!
cancelled=
i=0
while [ -z "$cancelled" ] && [ $i -lt 1200 ] && kill -0 $make_pid 2>/dev/null; do
    i=$((i + 1))
    sleep 0.1
    [ "$(find data/atlas/$small/points -name '*.dat' 2>/dev/null | wc -l)" -ge 1 ] || continue
    job=$(squeue -h -t R -n atlas-step -o %i | head -n 1)
    [ -n "$job" ] && scancel "$job" 2>/dev/null &&
        [ "$(settled "$job")" = CANCELLED ] && cancelled=$job
done
wait $make_pid; status=$?
missing=$(sed -n 's/^ATLAS_POINTS += \(.*\)/\1.dat/p' data/atlas/$small/points.mk | while read -r f; do [ -e "$f" ] || echo "$f"; done)
nmissing=$(echo "$missing" | sed '/^$/d' | wc -l)
if [ -n "$cancelled" ] && [ $status -ne 0 ] && [ "$nmissing" -ge 1 ] &&
   grep -q "$nmissing failed" "$T/cancel.log"; then
    pass "scancel of job $cancelled: make exits $status, $nmissing point missing, the summary says so: $(grep " points: " "$T/cancel.log" | tail -1)"
else
    fail "cancel: job '$cancelled', status $status, $nmissing missing; $(tail -2 "$T/cancel.log")"
fi
awk '!/^#/ && NF > 4 && $4 == 0 { n++ } END { exit !(n >= 1) }' data/atlas/$small/*.dat &&
    pass "the collector keeps the missing point as a row with computed = 0" ||
    fail "the collector dropped the missing point"
touch "$T/before-rerun"
sleep 1
run rerun make --no-print-directory -j4 atlas ATLAS="$T/atlas-$small.par" LAUNCH="$JOBS" && outputs $small "$T/rerun" ||
    fail "rerun: $(tail -3 "$T/rerun.log")"
recomputed=$(find data/atlas/$small/points -name '*.dat' -newer "$T/before-rerun" | sort)
if [ "$recomputed" = "$(echo "$missing" | sed '/^$/d' | sort)" ] &&
   grep -q ": $nmissing computed, 0 failed, $((points - nmissing)) skipped as up to date" "$T/rerun.log"; then
    pass "the rerun computed exactly the $nmissing missing point(s): $(tail -1 "$T/rerun.log")"
else
    fail "rerun computed: $recomputed; missing were: $missing; $(tail -1 "$T/rerun.log")"
fi
same "$T/small" "$T/rerun" "the small atlas without Slurm and cancelled-then-rerun under Slurm"
finish
