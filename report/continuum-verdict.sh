#!/bin/sh
# A figure's verdict restated against the continuum limit: for the case's
# three N-mode models, the limit of the matched sigma, whether the
# published sigma fits it (report/lookup.sh's continuum_fits), and whether
# the paper's mode count is within CONTINUUM_NEAR of the beat period's
# limit; or, where make continuum has not built the study, that the
# verdict rests on the mode counts of its runs; or, for a case of eq. (9),
# why the limit does not restate it.
# Usage: sh report/continuum-verdict.sh CASE
set -eu
. report/lookup.sh
c=$1
if ! continuum_built "$c"; then
    "$DATUM" -t report/text/continuum-verdict-absent.md
    exit 0
fi
# A case of eq. (9) keeps its omega in the N-mode runs, twice the one-mode
# omega_1, not twice their own fundamental: their sigma is another detuning.
if continuum_one_mode "$c"; then
    sed "s|CASE|$c|g" report/text/continuum-verdict-nm1.md | "$DATUM" -t -
    exit 0
fi
name() {
    case $1 in
    nm) echo "eqs. (3)-(4)";; lagrangian) echo "the Lagrangian completion";; arclength) echo "the arclength completion";;
    esac
}
# "a, b and c" from the words given.
join() {
    n=$# i=0 out=
    for w; do
        i=$((i + 1))
        if [ $i -eq 1 ]; then out=$w; elif [ $i -eq $n ]; then out="$out and $w"; else out="$out, $w"; fi
    done
    echo "$out"
}
limits= unsettled= fits= near= far=
for m in $CONTINUUM_MODELS; do
    f=data/continuum/$c-$m.dat
    l=$(echo "{{ $f:#sigma_limit | %.5f }}" | "$DATUM" -t -)
    if [ "$(value "$f" '#asymptotic')" != 1 ]; then
        unsettled="$unsettled|$(name $m) ($l)"
        continue
    fi
    limits="$limits|$l for $(name $m)"
    [ "$(continuum_fits "$c" "$m")" != yes ] || fits="$fits|$(name $m)"
    if [ "$(value "$f" '#paper_near')" = 1 ]; then near="$near|$(name $m)"; else far="$far|$(name $m)"; fi
done
list() { (IFS='|'; set -- ${1#|}; join "$@"); }
f=data/continuum/$c-nm.dat
last=$(echo "{{ $f:N:last }}" | "$DATUM" -t -)
pub=$(published "data/$c-match.dat" '#sigma')
printf '**Against the continuum limit** (`make continuum`, N up to %s):' "$last"
[ -z "$limits" ] || printf ' as N grows, the matched sigma tends to %s.' "$(list "$limits")"
[ -z "$unsettled" ] || printf ' For %s the beat period has not settled by the largest N (its differences in N do not shrink steadily), so there is no limit; the matched sigma at the largest N is given in parentheses.' "$(list "$unsettled")"
if [ -z "$limits" ]; then
    printf ' No limit can be compared with the published sigma, %s.\n' "$pub"
    exit 0
fi
if [ -n "$fits" ]; then printf ' The published sigma, %s, fits the limit of %s: it ' "$pub" "$(list "$fits")"
else printf ' The published sigma, %s, fits none of these limits: no limit ' "$pub"; fi
printf 'lies within its printed tolerance plus the limit'"'"'s error.'
paper=$(value "$f" '#paper_modes')
pct=$(echo "{{ 100 * $f:#near | %g }}" | "$DATUM" -t -)
if [ -z "$far" ]; then printf ' The beat period at the paper'"'"'s N = %s is within %s%% of its limit for %s.\n' "$paper" "$pct" "$(list "$near")"
elif [ -z "$near" ]; then printf ' The beat period at the paper'"'"'s N = %s is more than %s%% from its limit for %s.\n' "$paper" "$pct" "$(list "$far")"
else printf ' The beat period at the paper'"'"'s N = %s is within %s%% of its limit for %s, not for %s.\n' "$paper" "$pct" "$(list "$near")" "$(list "$far")"
fi
