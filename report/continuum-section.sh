#!/bin/sh
# The report's continuum section: when make continuum has built the tables
# (data/continuum/CASE-MODEL.dat), the limit of each case and model and
# whether a published sigma fits it; otherwise a plain statement that it
# is not built.  Usage: sh report/continuum-section.sh CASE...
set -eu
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
    one_mode=; ! continuum_one_mode "$c" || one_mode=1
    for m in $CONTINUUM_MODELS; do
        f=data/continuum/$c-$m.dat
        modes=$(continuum_rows "$f" N %s)
        taus=$(continuum_rows "$f" tau %.6g)
        limit=$(continuum_limit "$f")
        sigma=$(echo "{{ $f:#sigma_limit | %.6f }} +- {{ $f:#sigma_limit_error | %.1g }}" | "$DATUM" -t -)
        fits=$(continuum_fits "$c" "$m"); fits=${fits:-no}
        if [ "$(value "$f" '#asymptotic')" != 1 ]; then
            # the last values in brackets: no limit, nothing to be near
            sigma="[$sigma]" near=-
        else
            # within or not, or undecided where the limit's error spans the margin
            near=$(awk -v r="$(value "$f" '#paper_relative')" -v l="$(value "$f" '#tau_limit')" -v e="$(value "$f" '#tau_limit_error')" \
                -v near="$(value "$f" '#near')" 'BEGIN { a = r < 0 ? -r : r; u = e / (l < 0 ? -l : l)
                w = a + u <= near ? "within" : a - u > near ? "not within" : "undecided: the limit'"'"'s error spans"
                printf "%+.2g%% +- %.2g%% (%s %g%%)", 100 * r, 100 * u, w, 100 * near }')
        fi
        if [ -n "$one_mode" ]; then near="- (NM1)" pub="- (another detuning)" fits=-; fi
        order=$(echo "{{ $f:#asymptotic > 0 ? {{ORDER}} : - }}" | sed "s/{{ORDER}}/$(printf '%.2g' "$(value "$f" '#order')")/" | "$DATUM" -t -)
        inrange=$(echo "{{ $f:#asymptotic > 0 ? yes : no }}" | "$DATUM" -t -)
        check=$(echo "{{ $f:#prediction_holds > 0 ? holds : fails }}" | "$DATUM" -t -)
        echo "| $c | $m | $modes | $taus | $limit | $order | $inrange | $check | $near | $sigma | $pub | $fits |"
    done
done
echo
"$DATUM" -t report/text/continuum-static.md
echo
echo "| case | model | modes | beat period at each N | estimate | in range | modes' limit | agrees | sigma at the largest N |"
echo "|---|---|---|---|---|---|---|---|---|"
agree= disagree= within= checked=0
for c; do
    continuum_corrected "$c" || continue
    for m in $CONTINUUM_MODELS; do
        f=data/continuum/$c-$m.dat s=data/continuum/$c-$m-static.dat
        modes=$(continuum_rows "$s" N %s)
        taus=$(continuum_rows "$s" tau %.6g)
        estimate=$(continuum_limit "$s")
        inrange=$(echo "{{ $s:#asymptotic > 0 ? yes : no }}" | "$DATUM" -t -)
        agrees=$(continuum_agrees "$c" "$m")
        limit=-
        if [ "$agrees" != - ]; then
            limit=$(continuum_limit "$f")
            checked=$((checked + 1))
            # how tight the check was: the two errors against the limit
            width=$(echo "{{ 100 * ($s:#tau_limit_error + $f:#tau_limit_error) / $f:#tau_limit | %.2g }}" | "$DATUM" -t -)
            if [ "$agrees" = yes ]; then agree="$agree $c" within="$within|$c $m within $width%"
            else disagree="$disagree $c"; fi
        fi
        sigma=$(echo "{{ $s:sigma:last | %.6f }}" | "$DATUM" -t -)
        echo "| $c | $m + static | $modes | $taus | $estimate | $inrange | $limit | $agrees | $sigma |"
    done
done
echo
cases() { printf '%s\n' $1 | sort -u | paste -sd ' ' | sed 's/ /, /g'; }
n_agree=$(printf '%s\n' $agree | grep -c . || :)
n_cases=$(printf '%s\n' $agree | sort -u | grep -c . || :)
printf 'Where the modes have a limit (%s case and model pairs), the corrected estimate agrees with it in %s' "$checked" "$n_agree"
[ -z "$within" ] || printf ' (%s)' "$(echo "${within#|}" | sed 's/|/; /g')"
[ -z "$disagree" ] || printf ' and disagrees in %s (%s)' "$(printf '%s\n' $disagree | grep -c .)" "$(cases "$disagree")"
if [ -z "$disagree" ] && [ "$n_cases" -ge 2 ]; then
    printf ': the second discretisation passes its check on %s cases, each to the width given. No verdict of this report rests on it: where the modes have no limit, its values are shown beside theirs, in brackets where they are not limits either.\n' "$n_cases"
else
    printf ': the second discretisation is not checked on two cases without a disagreement, so no number here rests on it.\n'
fi
echo
for c; do
    echo "[![Continuum, $c](../figures/continuum/$c.png)](../figures/continuum/$c.png)"
    echo
    sed "s|CASE|$c|g" report/text/continuum-caption.md | "$DATUM" -t -
    echo
done
