#!/bin/sh
# The report's continuum section: when make continuum has built the tables
# (data/continuum/CASE-MODEL.dat), the limit of each case and model and
# whether a published sigma fits it; otherwise a plain statement that it
# is not built.  Usage: sh report/continuum-section.sh CASE...
set -e
. report/lookup.sh
echo "## The continuum limit"
echo
if ! continuum_built "$@"; then
    "$DATUM" -t report/text/continuum-absent.md
    exit 0
fi
"$DATUM" -t report/text/continuum.md
echo
paper=$(value "data/continuum/$1-nm.dat" '#paper_modes')
echo "| case | model | modes | beat period at each N | limit | order | in range | check | N = $paper from the limit | sigma limit | published | fits |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
for c; do
    pub=$(published "data/$c-match.dat" '#sigma')
    for m in $CONTINUUM_MODELS; do
        f=data/continuum/$c-$m.dat
        modes=$(awk '!/^#/ && $1 != "N" { printf "%s%s", sep, $1; sep = ", " }' "$f")
        taus=$(awk '!/^#/ && $1 != "N" { printf "%s%.6g", sep, $2; sep = ", " }' "$f")
        limit=$(echo "{{ $f:#tau_limit | %.6g }} +- {{ $f:#tau_limit_error | %.2g }}" | "$DATUM" -t -)
        sigma=$(echo "{{ $f:#sigma_limit | %.6f }} +- {{ $f:#sigma_limit_error | %.1g }}" | "$DATUM" -t -)
        # A limit outside the asymptotic range is only the last value: no fit.
        fits=$(continuum_fits "$c" "$m"); fits=${fits:-no}
        near=$(echo "{{ 100 * $f:#paper_relative | %+.2g }}% ({{ $f:#paper_near > 0 ? within : not within }} {{ 100 * $f:#near | %g }}%)" | "$DATUM" -t -)
        [ "$(value "$f" '#asymptotic')" = 1 ] || near=-
        order=$(echo "{{ $f:#asymptotic > 0 ? {{ORDER}} : - }}" | sed "s/{{ORDER}}/$(printf '%.2g' "$(value "$f" '#order')")/" | "$DATUM" -t -)
        inrange=$(echo "{{ $f:#asymptotic > 0 ? yes : no }}" | "$DATUM" -t -)
        check=$(echo "{{ $f:#prediction_holds > 0 ? holds : fails }}" | "$DATUM" -t -)
        echo "| $c | $m | $modes | $taus | $limit | $order | $inrange | $check | $near | $sigma | $pub | $fits |"
    done
done
echo
"$DATUM" -t report/text/continuum-static.md
echo
echo "| case | model | modes | beat period at each N | estimate | in range | modes' limit | agrees |"
echo "|---|---|---|---|---|---|---|---|"
agree= disagree= checked=0
for c; do
    continuum_corrected "$c" || continue
    for m in $CONTINUUM_MODELS; do
        f=data/continuum/$c-$m.dat s=data/continuum/$c-$m-static.dat
        modes=$(awk '!/^#/ && $1 != "N" { printf "%s%s", sep, $1; sep = ", " }' "$s")
        taus=$(awk '!/^#/ && $1 != "N" { printf "%s%.6g", sep, $2; sep = ", " }' "$s")
        estimate=$(echo "{{ $s:#tau_limit | %.6g }} +- {{ $s:#tau_limit_error | %.2g }}" | "$DATUM" -t -)
        inrange=$(echo "{{ $s:#asymptotic > 0 ? yes : no }}" | "$DATUM" -t -)
        agrees=$(continuum_agrees "$c" "$m")
        limit=-
        if [ "$agrees" != - ]; then
            limit=$(echo "{{ $f:#tau_limit | %.6g }} +- {{ $f:#tau_limit_error | %.2g }}" | "$DATUM" -t -)
            checked=$((checked + 1))
            if [ "$agrees" = yes ]; then agree="$agree $c"; else disagree="$disagree $c"; fi
        fi
        echo "| $c | $m + static | $modes | $taus | $estimate | $inrange | $limit | $agrees |"
    done
done
echo
cases() { printf '%s\n' $1 | sort -u | paste -sd ' ' | sed 's/ /, /g'; }
n_agree=$(printf '%s\n' $agree | grep -c . || :)
n_cases=$(printf '%s\n' $agree | sort -u | grep -c . || :)
printf 'Where the modes have a limit (%s case and model pairs), the corrected estimate agrees with it in %s' "$checked" "$n_agree"
[ -z "$agree" ] || printf ' (%s)' "$(cases "$agree")"
[ -z "$disagree" ] || printf ' and disagrees in %s (%s)' "$(printf '%s\n' $disagree | grep -c .)" "$(cases "$disagree")"
if [ -z "$disagree" ] && [ "$n_cases" -ge 2 ]; then
    printf ': the second discretisation has its check on %s cases, so its estimates may stand where the modes have no limit.\n' "$n_cases"
else
    printf ': the second discretisation is not checked on two cases without a disagreement, so no number here rests on it.\n'
fi
echo
for c; do
    echo "[![Continuum, $c](../figures/continuum/$c.png)](../figures/continuum/$c.png)"
    echo
done
