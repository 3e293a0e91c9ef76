#!/bin/sh
# envelope keeps every extremum: on a dense two-frequency signal, each
# bin's band is exactly the least and greatest sample of the rows whose
# time falls in it (recomputed here by awk), every sample lies in its band,
# and the global extremes survive.  Bad requests exit 2.
. tests/lib.sh
awk 'BEGIN { print "t x y"; for (i = 0; i <= 20000; i++) { t = 0.05 * i;
    printf "%.17g %.17g %.17g\n", t, (1 + 0.5 * cos(0.01 * t)) * cos(2.9 * t), sin(0.37 * t) } }' > "$dir/h.dat"
"$BIN/envelope" -q -o "$dir/e.dat" in="$dir/h.dat" columns="x y" bins=300
# awk's own binning, the same rule: row time < t0 + span (b + 1) / bins
awk 'NR == FNR { if (FNR > 1) { t[FNR] = $1; x[FNR] = $2; n = FNR }; next }
     !/^#/ && !/^t / { lo[++k] = $2; hi[k] = $3 }
     END {
        span = t[n] - t[2]; b = 1; bad = 0; mn = 1e9; mx = -1e9
        for (i = 2; i <= n; i++) {
            while (b < 300 && t[i] >= t[2] + span * b / 300) b++
            if (!(b in a) || x[i] < a[b]) a[b] = x[i]
            if (!(b in c) || x[i] > c[b]) c[b] = x[i]
            if (x[i] < lo[b] || x[i] > hi[b]) bad++
            if (x[i] < mn) mn = x[i]; if (x[i] > mx) mx = x[i]
        }
        for (b = 1; b <= 300; b++) if (a[b] != lo[b] || c[b] != hi[b]) bad++
        gmn = 1e9; gmx = -1e9; for (b = 1; b <= k; b++) { if (lo[b] < gmn) gmn = lo[b]; if (hi[b] > gmx) gmx = hi[b] }
        printf "%d %d %d\n", k, bad, (gmn == mn && gmx == mx)
     }' "$dir/h.dat" "$dir/e.dat" > "$dir/verdict"
read -r bins bad extremes < "$dir/verdict"
[ "$bins" = 300 ] && [ "$bad" = 0 ] && [ "$extremes" = 1 ] &&
    echo "PASS envelope: 300 bands equal awk's least and greatest sample of each bin, every sample inside, global extremes kept" ||
    echo "FAIL envelope: $bins bins, $bad mismatches, extremes kept: $extremes"
cols=$(awk '/^t /' "$dir/e.dat")
[ "$cols" = "t x_min x_max y_min y_max" ] && echo "PASS envelope: columns t NAME_min NAME_max" || echo "FAIL envelope columns: $cols"
grep -q "^# of $dir/h.dat" "$dir/e.dat" && echo "PASS envelope: the header names the history it reduces" || echo "FAIL envelope header"
# the step of the history, which a reader of amplitudes needs (0.05 exactly
# to the 17 digits that round-trip the history's own times)
step=$("$BIN/datum" "$dir/e.dat" '#step')
awk -v s="$step" 'BEGIN { d = s - 0.05; exit !(d < 1e-15 && d > -1e-15) }' &&
    echo "PASS envelope: the header gives the history's sampling step, $step" || echo "FAIL envelope step: '$step', want 0.05"
"$BIN/envelope" -o "$dir/o" in="$dir/h.dat" columns="x" bins=30000 2>"$dir/err"; rc=$?
[ $rc -eq 2 ] && grep -q "more bins than the 20001 rows" "$dir/err" && [ ! -e "$dir/o" ] &&
    echo "PASS envelope: more bins than rows refused" || echo "FAIL envelope bins > rows: $rc $(cat "$dir/err")"
"$BIN/envelope" -o "$dir/o" in="$dir/h.dat" columns="x nosuch" 2>"$dir/err"; rc=$?
[ $rc -eq 2 ] && grep -q "no column 'nosuch'" "$dir/err" && [ ! -e "$dir/o" ] &&
    echo "PASS envelope: an unknown column refused" || echo "FAIL envelope unknown column: $rc $(cat "$dir/err")"
"$BIN/envelope" -o "$dir/o" in="$dir/h.dat" columns="x x" 2>"$dir/err"; rc=$?
[ $rc -eq 2 ] && grep -q "column 'x' named twice" "$dir/err" && [ ! -e "$dir/o" ] &&
    echo "PASS envelope: a column named twice refused" || echo "FAIL envelope column twice: $rc $(cat "$dir/err")"
