#!/bin/sh
# One case's page (make case; report/cases/NAME.html), in the paper's
# layout: what the case is, its natural frequencies, its results (the rows
# of Tables 2 and 4), the match's conditioning, its mass and tip figures as
# Figures 14-17 draw them, and where every number came from.  Verdicts on
# the paper only where tests/published.tsv has the case's published sigma.
# Every number is read from the case's data by bin/datum.
# Usage: CASE_DATA='FILE...' sh report/case-page.sh NAME FIGURE.png...
# (CASE_DATA: the case's data files, as make lists them.)
set -e
. report/lookup.sh
. report/case-rows.sh
c=$1
shift
pub=$(published "data/$c-match.dat" '#sigma')
[ -n "$pub" ] || PUBLISHED_ROWS=no
m=data/$c-match.dat
echo "# Case $c"
echo
echo "From \`$(value "data/$c-case.dat" '@parameter file')\`, checked by \`case-check\`" \
     "([data/$c-case.dat](../../data/$c-case.dat)); made by \`make case CASE=$(value "data/$c-case.dat" '@parameter file')\`$( [ -n "$pub" ] &&
     echo ", one of the paper's cases (the [report](../report.html) judges it against the paper)")."
p10=$(value "data/$c-case.dat" '#p10') p20=$(value "data/$c-case.dat" '#p20')
echo "The start's amplitudes (eq. 19): p10 = s0 - s_e = $(printf '%.6g' "$p10"), p20 = v_t0 / 2 = $(printf '%.6g' "$p20")."
echo
echo "## Natural frequencies"
echo
echo "Of the beam with the mass at rest at s_e ([data/$c-frequencies.dat](../../data/$c-frequencies.dat), \`fem-frequencies\`):" \
     "finite elements ($(value "data/$c-frequencies.dat" @elements) elements), the exact frequency equation, and the" \
     "$(value "data/$c-frequencies.dat" @modes)-mode Galerkin model, an upper bound; the one-mode omega_1 of eq. (10) is" \
     "$(printf '%.6f' "$(value "data/$c-frequencies.dat" '#omega1_onemode')")."
echo
echo "| n | FEM | exact | Galerkin |"
echo "|---|---|---|---|"
for n in $(awk '!/^#/ && $1 ~ /^[0-9]+$/ { print $1 }' "data/$c-frequencies.dat"); do
    printf '| %s | %.6f | %.6f | %.6f |\n' "$n" "$(value "data/$c-frequencies.dat" fem "$n")" \
        "$(value "data/$c-frequencies.dat" exact "$n")" "$(value "data/$c-frequencies.dat" galerkin "$n")"
done
echo
echo "## Results"
echo
echo "The beat period of the numerical run, its certificate, and the sigma that Algorithm 4.1 matches to it" \
     "(\`sigma-match\`, [$m](../../$m)); the interval covers the spread of the periods and the certificate's change."
echo
echo "| | Case $c |"
echo "|---|---|"
case_rows "$c"
printf '| perturbation solution at the matched sigma | tau_b = %.6g; p1 between %.4g and %.4g, p2 between %.4g and %.4g |\n' \
    "$(value "data/$c-matched-summary.dat" '#tau_b')" "$(value "data/$c-matched-summary.dat" '#p1max')" \
    "$(value "data/$c-matched-summary.dat" '#p1min')" "$(value "data/$c-matched-summary.dat" '#p2max')" \
    "$(value "data/$c-matched-summary.dat" '#p2min')"
echo
echo "## Conditioning"
echo
printf 'The slope d tau_b / d sigma at the match is %.4g: a change of the beat period by its certificate'"'"'s tolerance, %.2g,\n' \
    "$(value "$m" '#dtau_dsigma')" "$(value "$m" '#tau_allowed')"
printf 'moves sigma by %.2g, against |sigma| = %.3g.\n' \
    "$(echo "{{ abs($m:#tau_allowed / $m:#dtau_dsigma) }}" | "$DATUM" -t -)" "$(echo "{{ abs($m:#sigma) }}" | "$DATUM" -t -)"
echo
printf 'Its condition, the relative change of sigma a relative change of the period makes, is %.3g.\n' "$(value "$m" '#condition')"
if [ "$(value "$m" '#ill_conditioned')" = 1 ]; then
    echo
    echo "**Warning: the match is ill-conditioned** (\`sigma-match\`'s verdict): a change of the period within the" \
         "certificate's tolerance may move sigma by more than a hundredth of itself, more than the digits the paper prints."
fi
if [ "$(value "$m" '#beyond_separatrix')" = 1 ]; then
    echo
    printf '**Warning: the match lies beyond a separatrix** (`sigma-match`'"'"'s verdict): at sigma = %.6g, between 0 and the matched sigma,\n' \
        "$(value "$m" '#separatrix_sigma')"
    echo "the perturbation solution's beat period is infinite (m1 = 0 in eq. 39), so the matched orbit is not the one" \
         "that continues from zero detuning."
fi
echo
echo "## Figures"
for f; do
    echo
    echo "[![$f](../../$f)](../../$f)"
    echo
    echo "Larger: [PNG](../../$f), [PDF](../../${f%.png}.pdf)."
done
echo
echo "## Provenance"
echo
for f in $CASE_DATA; do
    echo "- [\`$f\`](../../$f): written by \`$(head -n 1 "$f" | sed 's/^# //')\`"
done
