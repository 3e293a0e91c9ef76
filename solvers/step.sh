#!/bin/sh
# One step of the pipeline in the kbuild manner: runs COMMAND (which makes
# TARGET, in a directory made for it) and prints one line, "LABEL TARGET", with the time it took when
# that is over a second and "[k/n]" when make counted the steps of its goal
# (PROGRESS_FILE, PROGRESS_TOTAL; see solvers/progress.sh).  When COMMAND
# fails: the command itself, and its exit status.  Each step also appends
# "LABEL TARGET SECONDS" to STEP_LOG, build/steps.log unless set (the
# report's run times, make bench-pipeline's stage split).
# Usage: sh solvers/step.sh LABEL TARGET COMMAND [ARG...]
set -eu
label=$1 target=$2
shift 2
# A temporary of TARGET that no process has open and whose writer (the
# PID of an OUTPUT.tmp.PID) is gone is what a killed step left (kill -9
# runs no trap): removed, never taken for a result.
for t in "$target".tmp.*; do
    [ -e "$t" ] || continue
    pid=${t##*.}
    case $pid in *[!0-9]*) ;; *) ! kill -0 "$pid" 2>/dev/null || continue;; esac
    abs=$(readlink -f "$t")
    find /proc/[0-9]*/fd -lname "$abs" 2>/dev/null | grep -q . || rm -f "$t"
done
start=$(date +%s.%N)
mkdir -p "$(dirname "$target")" && "$@"
status=$?
if [ $status -ne 0 ]; then
    printf 'FAILED %s %s (exit %s):' "$label" "$target" "$status" >&2
    for a; do
        case $a in
        *[!A-Za-z0-9_./=,:+-]*) printf " '%s'" "$(printf '%s' "$a" | sed "s/'/'\\\\''/g")" >&2 ;;
        *) printf ' %s' "$a" >&2 ;;
        esac
    done
    printf '\n' >&2
    exit $status
fi
count=
if [ -n "${PROGRESS_FILE:-}" ] && [ -n "${PROGRESS_TOTAL:-}" ] && [ "${PROGRESS_TOTAL:-0}" -gt 1 ]; then
    k=$(flock "$PROGRESS_FILE" sh -c 'echo >> "$1" && wc -l < "$1"' sh "$PROGRESS_FILE" 2>/dev/null) &&
        count=$(printf '[%*d/%d] ' ${#PROGRESS_TOTAL} "$k" "$PROGRESS_TOTAL")
fi
steplog=${STEP_LOG:-build/steps.log}
mkdir -p "$(dirname "$steplog")"
awk -v c="$count" -v l="$label" -v t="$target" -v a="$start" -v b="$(date +%s.%N)" -v steplog="$steplog" \
    'BEGIN { s = b - a; printf "%s%-5s %s%s\n", c, l, t, (s >= 1 ? sprintf(" (%.1f s)", s) : "")
             printf "%s %s %.3f\n", l, t, s >> steplog }'
