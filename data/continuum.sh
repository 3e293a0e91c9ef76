#!/bin/sh
# One table of the continuum study: a case's beat period and matched sigma
# against the number of modes N for one model, from its certified matches,
# and the limit N -> infinity by Richardson extrapolation over the three
# largest N (which double): with d1, d2 the last two differences, the
# observed order is log2(d1 / d2), the limit tau_N + d2 / (d1 / d2 - 1) and
# its error estimate the larger of that correction's size and the limit's
# change from the three N before (when they are in range too), plus the
# certificate's change.
# The estimate is itself checked: from the three N below the largest, it
# predicts the largest N's value (tau + d / r, the next difference), and
# prediction_holds says whether it lands within that next difference.
# asymptotic = 1 where the last three differences (over the four largest
# N) have one sign and each is smaller than the one before, so that both
# triples are in range and the error always holds the limit's change;
# elsewhere the extrapolation is not in its asymptotic range and the limit
# is only the last value, with the larger of the last two changes as its
# error (one change alone can be a lucky small step).
# paper_relative is the beat period at PAPER modes (the paper's NM4)
# relative to the limit, and paper_near whether it is within NEAR of it.
# Usage: sh data/continuum.sh CASE MODEL PAPER NEAR N=MATCH... > data/continuum/CASE-MODEL.dat
# Every argument is checked and every value read is checked: a missing
# match or quantity stops the table (exit 2), never shifts a column.
set -eu
die() { echo "data/continuum.sh: $*" >&2; exit 2; }
[ $# -ge 4 ] || die "usage: sh data/continuum.sh CASE MODEL PAPER NEAR N=MATCH..."
case=$1 model=$2 paper=$3 near=$4; shift 4
DATUM=${BIN:-bin}/datum
case $paper in ''|*[!0-9]*|0*) die "PAPER '$paper': not a whole number above zero";; esac
awk -v x="$near" 'BEGIN { exit !(x ~ /^[0-9]*[.]?[0-9]+([eE][-+]?[0-9]+)?$/ && x + 0 > 0) }' ||
    die "NEAR '$near': not a number above zero"
[ $# -ge 4 ] || die "$# rows: the extrapolation needs four N at least"
previous=
for arg; do
    n=${arg%%=*}
    case $n in ''|*[!0-9]*|0*) die "row '$arg': N is not a whole number above zero";; esac
    [ -z "$previous" ] || [ "$n" -eq $((2 * previous)) ] || die "row '$arg': N = $n after $previous, not twice it"
    [ -f "${arg#*=}" ] || die "row '$arg': no match ${arg#*=}"
    previous=$n
done
tmp=${TMPDIR:-/tmp}/continuum.$$
trap 'rm -f "$tmp"' EXIT
echo "N tau sigma change certified" > "$tmp"
for arg; do
    m=${arg#*=}
    tau=$("$DATUM" "$m" '#tau_measured') && sigma=$("$DATUM" "$m" '#sigma') &&
        change=$("$DATUM" "$m" '#tau_change') && certified=$("$DATUM" "$m" '#certified') ||
        die "row '$arg': the match lacks a quantity the table needs"
    echo "${arg%%=*} $tau $sigma $change $certified" >> "$tmp"
done
echo "# continuum (data/continuum.sh): case $case, model $model, the beat period and matched sigma against the modes N"
for arg; do echo "# N = ${arg%%=*}: ${arg#*=}"; done
awk -v paper="$paper" -v near="$near" 'NR == 1 { next }
    { n++; N[n] = $1; t[n] = $2; s[n] = $3; c[n] = $4; cert[n] = $5 }
    function abs(x) { return x < 0 ? -x : x }
    function larger(x, y) { return x > y ? x : y }
    function extrapolate(v, k,    d1, d2, r) {   # over k-2, k-1, k
        d1 = v[k - 1] - v[k - 2]; d2 = v[k] - v[k - 1]
        if (d2 != 0 && d1 * d2 > 0 && (d2 < 0 ? -d2 : d2) < (d1 < 0 ? -d1 : d1)) {
            r = d1 / d2; lim = v[k] + d2 / (r - 1); err = d2 / (r - 1); ord = log(r) / log(2); asym = 1
        } else { lim = v[k]; err = (d2 < 0 ? -d2 : d2); ord = 0; asym = 0 }
        if (err < 0) err = -err
        next_d = (r ? d2 / r : d2)
    }
    END {
        # The error is the larger of the last correction and the change of
        # the limit from the triple before (where that one is in range too),
        # plus the certificate'"'"'s change.
        # The check, from the same triple: the value at the largest N predicted
        # as tau + (next difference), within that difference.
        extrapolate(t, n - 1); tl0 = lim; ta0 = asym; pred = t[n - 1] + next_d; perr = abs(next_d) + c[n]
        extrapolate(s, n - 1); sl0 = lim
        extrapolate(t, n); tl = lim; te = err; to = ord; ta = asym && ta0
        if (!ta) { tl = t[n]; te = larger(abs(t[n] - t[n - 1]), abs(t[n - 1] - t[n - 2])); to = 0 }
        else if (abs(tl - tl0) > te) te = abs(tl - tl0)
        te += c[n]
        extrapolate(s, n); sl = lim; se = err
        if (!ta) { sl = s[n]; se = larger(abs(s[n] - s[n - 1]), abs(s[n - 1] - s[n - 2])) }
        else if (abs(sl - sl0) > se) se = abs(sl - sl0)
        held = (t[n] - pred < 0 ? pred - t[n] : t[n] - pred) <= perr
        printf "# result tau_limit = %.17g\n# result tau_limit_error = %.17g\n", tl, te
        printf "# result sigma_limit = %.17g\n# result sigma_limit_error = %.17g\n", sl, se
        printf "# result order = %.17g\n# result asymptotic = %d\n", to, ta
        printf "# result predicted_tau = %.17g\n# result predicted_error = %.17g\n# result prediction_holds = %d\n", pred, perr, held
        for (i = 1; i <= n; i++) if (N[i] == paper) tp = t[i]
        if (tp == "") { print "continuum.sh: no row for the paper'"'"'s N = " paper > "/dev/stderr"; exit 2 }
        rel = (tp - tl) / tl
        printf "# result paper_modes = %d\n# result paper_relative = %.17g\n", paper, rel
        printf "# result near = %.17g\n# result paper_near = %d\n", near, (rel < 0 ? -rel : rel) <= near
        all = 1; for (i = 1; i <= n; i++) all = all && cert[i] == 1
        printf "# result certified = %d\n", all
    }' "$tmp" || exit 2
cat "$tmp"
