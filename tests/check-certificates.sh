#!/bin/sh
# Every certified match of the pipeline (the cases' and the candidate
# readings'): its beat period, run again at a hundredth of the tolerances
# and with CVODE Adams, changes by no more than the tolerance it states
# (tau_allowed = tau_tolerance x tau).  Prints the numbers either way.
# CERTIFIED: the match files (make check-suite sets it).
[ -n "$CERTIFIED" ] || { echo "FAIL CERTIFIED names no match file"; exit 1; }
. report/lookup.sh
for f in $CERTIFIED; do
    certified=$(value "$f" '#certified' 2>/dev/null) || { echo "FAIL $f: no certificate"; continue; }
    line=$(printf 'tau %s, change %s, allowed %s, sigma %s, sigma change %s' \
        "$(value "$f" '#tau_measured')" "$(value "$f" '#tau_change')" \
        "$(value "$f" '#tau_allowed')" "$(value "$f" '#sigma')" "$(value "$f" '#sigma_change')")
    if [ "$certified" = 1 ]; then echo "PASS $f: certified: $line"
    else echo "FAIL $f: the certificate exceeds the stated tolerance: $line"; fi
done
