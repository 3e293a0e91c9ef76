#!/bin/sh
# The curve the matching figure draws (data/CASE-pm1-tau.dat, a sweep of
# perturb-elliptic) against the match it illustrates (data/CASE-match.dat,
# sigma-match's root of tau_b(sigma) = the run's period): two programs'
# computations of one function.  The matched sigma lies inside the
# sweep, and the run's beat period lies between PM1's tau_b at the two
# grid points about it: the figure's crossing is where sigma-match found
# it, to the grid's own step, whatever the curve's slope there.  (Between
# two points a ratio of 1.0066 apart the curve is monotone except at a
# pole, which no match lies on.)
# MATCH_CURVES: the curve files (make check-suite sets it).
[ -n "$MATCH_CURVES" ] || { echo "FAIL MATCH_CURVES names no curve file"; exit 1; }
for f in $MATCH_CURVES; do
    m=${f%-pm1-tau.dat}-match.dat
    [ -f "$f" ] && [ -f "$m" ] || { echo "FAIL $f: no such curve file, or no $m"; continue; }
    sigma=$("$BIN/datum" "$m" '#sigma') tau=$("$BIN/datum" "$m" '#tau_measured')
    awk -v f="$f" -v sigma="$sigma" -v tau="$tau" '
        /^#/ { next }
        !col { for (i = 1; i <= NF; i++) { if ($i == "sigma") cs = i; if ($i == "tau_b") ct = i } col = 1; next }
        NF == 0 { next }
        { if (n && (s - sigma) * ($cs - sigma) <= 0) { lo = t < $ct ? t : $ct; hi = t < $ct ? $ct : t; found = 1; exit }
          s = $cs; t = $ct; n++ }
        END {
            if (!found) { printf "FAIL %s: the matched sigma %s lies outside the sweep\n", f, sigma; exit }
            if (tau >= lo && tau <= hi)
                printf "PASS %s: the run'\''s period %s lies between PM1'\''s %s and %s at the grid points about sigma = %s\n", f, tau, lo, hi, sigma
            else
                printf "FAIL %s: the run'\''s period %s lies outside PM1'\''s %s to %s at the grid points about sigma = %s\n", f, tau, lo, hi, sigma
        }' "$f"
done
