#!/bin/sh
# Every certified match of the pipeline (the cases' and the candidate
# readings'): its beat period, run again at a hundredth of the tolerances
# and with CVODE Adams, changes by no more than the tolerance it states.
# The verdict is recomputed here from what the match file records of the
# three runs, never taken from sigma-match's own `certified` flag: the
# run's period is the mean of the file's `period` column, each
# certificate run's period is on its "certificate run" line, and the
# allowed change is the file's tau_tolerance times the period.  There must
# be two certificate runs (the tighter and the second integrator), and
# the flag the file states must agree with the recomputed verdict.
# Prints the numbers either way.
# CERTIFIED: the match files (make check-suite sets it).
[ -n "$CERTIFIED" ] || { echo "FAIL CERTIFIED names no match file"; exit 1; }
for f in $CERTIFIED; do
    [ -f "$f" ] || { echo "FAIL $f: no such match file"; continue; }
    awk -v f="$f" '
        function fail(why) { print "FAIL " f ": " why; bad = 1; exit }
        /^# tau_tolerance = / { tol = $4 }
        /^# certificate run / { sub(/:$/, "", $4); run[++n] = $4; tau[n] = substr($7, 1) + 0 }
        /^# result tau_measured = / { stated_tau = $5 }
        /^# result certified = / { stated = $5 }
        /^beat / { for (i = 1; i <= NF; i++) if ($i == "period") col = i; next }
        !/^#/ && col { sum += $col; rows++ }
        END {
            if (bad) exit 1
            if (tol == "") fail("no tau_tolerance in its header")
            if (n < 2) fail(n + 0 " certificate runs; a certificate needs the tighter run and the second integrator")
            if (rows < 1) fail("no beat periods")
            mean = sum / rows
            if (stated_tau == "" || (mean - stated_tau) ^ 2 > (1e-12 * mean) ^ 2)
                fail("tau_measured " stated_tau " is not the mean of its " rows " periods, " mean)
            allowed = tol * mean
            for (k = 1; k <= n; k++) {
                d = tau[k] - mean; if (d < 0) d = -d
                if (d > change) change = d
            }
            ok = change <= allowed
            line = sprintf("tau %.10g, change %.3g over %d runs, allowed %.3g", mean, change, n, allowed)
            if (stated != ok) fail("states certified = " stated " where its runs give " ok ": " line)
            if (ok) print "PASS " f ": certified: " line
            else print "FAIL " f ": the certificate exceeds the stated tolerance: " line
        }' "$f"
done
