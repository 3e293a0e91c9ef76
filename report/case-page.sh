#!/bin/sh
# One case's page (make case; report/cases/NAME.html), in the paper's
# layout: what the case is, its natural frequencies, its results (the rows
# of Tables 2 and 4), the match's conditioning, its mass and tip figures as
# Figures 14-17 draw them, and where every number came from.  Verdicts on
# the paper only where tests/published.tsv has the case's published sigma.
# Every number is read from the case's data by bin/datum.
# Usage: CASE_DATA='FILE...' sh report/case-page.sh NAME FIGURE.png...
# (the figures after the name: "$@" is shared with the amplitude row)
# (CASE_DATA: the case's data files, as make lists them.)
set -eu
. report/lookup.sh
. report/case-rows.sh
c=$1
shift
pub=$(published "data/$c-match.dat" '#sigma')
[ -n "$pub" ] || PUBLISHED_ROWS=no
m=data/$c-match.dat
par=$(value "data/$c-case.dat" '@parameter file')
say "# Case $c"
echo
echo "A flexible cantilever carrying a mass that slides on a spring at s_e, tuned to the 1:2 internal resonance between the"
echo "mass and the beam's first mode (Siddiqui, Golnaraghi and Heppler, J. Sound Vib. 2000): its Galerkin model integrated"
echo "numerically, against the one-mode perturbation solution (PM1, the paper's Algorithm 3.1) at the detuning sigma whose"
echo "beat period matches the run's (Algorithm 4.1). Notation and methods: the [report](../report.html)."
echo
say "From \`$(value "data/$c-case.dat" '@parameter file')\`, checked by \`case-check\`" \
     "([data/$c-case.dat](../../data/$c-case.dat)); made by \`make case CASE=$(value "data/$c-case.dat" '@parameter file')\`$( [ -n "$pub" ] &&
     echo ", one of the paper's cases (the [report](../report.html) judges it against the paper)")."
p10=$(value "data/$c-case.dat" '#p10') p20=$(value "data/$c-case.dat" '#p20')
say "The start's amplitudes (eq. 19): p10 = s0 - s_e = $(printf '%.6g' "$p10"), p20 = v_t0 / 2 = $(printf '%.6g' "$p20")."
echo "The case's file:"
echo
echo '```'
cat "$par"
echo '```'
echo
echo "## Natural frequencies"
echo
say "Of the beam with the mass at rest at s_e ([data/$c-frequencies.dat](../../data/$c-frequencies.dat), \`fem-frequencies\`):" \
     "finite elements ($(value "data/$c-frequencies.dat" @elements) elements), the exact frequency equation, and the" \
     "$(value "data/$c-frequencies.dat" @modes)-mode Galerkin model, an upper bound; the one-mode omega_1 of eq. (10) is" \
     "$(printf '%.6f' "$(value "data/$c-frequencies.dat" '#omega1_onemode')")."
echo
echo "| n | FEM | exact | Galerkin |"
echo "|---|---|---|---|"
n=0
while [ "$n" -lt "$(value "data/$c-frequencies.dat" @frequencies)" ]; do
    n=$((n + 1))
    printf '| %s | %.6f | %.6f | %.6f |\n' "$n" "$(value "data/$c-frequencies.dat" fem "n=$n")" \
        "$(value "data/$c-frequencies.dat" exact "n=$n")" "$(value "data/$c-frequencies.dat" galerkin "n=$n")"
done
echo
echo "## Results"
echo
echo "The beat period of the numerical run, its certificate, and the sigma that Algorithm 4.1 matches to it" \
     "(\`sigma-match\`, [$m](../../$m)); the interval covers the spread of the periods and the certificate's change."
echo
say "| | Case $c |"
echo "|---|---|"
case_rows "$c"
pm1_row() { # LABEL SUMMARY
    printf '| %s | tau_b = %.6g; mass amplitude p1 from %.4g to %.4g, beam amplitude p2 from %.4g to %.4g |\n' "$1" \
        "$(value "$2" '#tau_b')" "$(value "$2" '#p1min')" "$(value "$2" '#p1max')" "$(value "$2" '#p2min')" "$(value "$2" '#p2max')"
}
pm1_row "perturbation solution at the matched sigma" "data/$c-matched-summary.dat"
[ -z "$pub" ] || pm1_row "perturbation solution at the published sigma" "data/$c-published-summary.dat"
F=data/$c-facts.dat
exchange_row() { # LABEL FORMAT QUANTITY: the exchange rule's QUANTITY (mass_QUANTITYrun, ...) of the run and PM1
    printf "| %s, numerical and PM1 | mass $2 and $2, tip $2 and $2 |\n" "$1" \
        "$(value "$F" "#case_exchange_mass_$3run")" "$(value "$F" "#case_exchange_mass_$3pm1")" \
        "$(value "$F" "#case_exchange_tip_$3run")" "$(value "$F" "#case_exchange_tip_$3pm1")"
}
exchange_row "largest amplitude at the matched sigma" %.4g ""
exchange_row "depth of the exchange (one less the ratio of the least amplitude to the greatest, each over one period of omega_1)" %.3g depth_
exchange_row "floor a depth must pass (how far sampling at the output step reads a crest low)" %.2g floor_
echo
echo "## Conditioning"
echo
printf 'The slope d tau_b / d sigma at the match is %.4g: a change of the beat period by its certificate'"'"'s tolerance, %.2g,\n' \
    "$(value "$m" '#dtau_dsigma')" "$(value "$m" '#tau_allowed')"
printf 'moves sigma by %.2g, against sigma = %.3g.\n' "$(value "$m" '#sigma_allowed')" "$(value "$m" '#sigma')"
echo
printf 'The condition of the match, |(tau / sigma) d sigma / d tau|, by which a relative change of the period is multiplied in sigma, is %.3g.\n' "$(value "$m" '#condition')"
if [ "$(value "$F" '@case_exchange_outcome')" = differs ]; then
    echo
    echo "**Warning: the matched perturbation solution does not move the energy as the run does**: its largest mass or tip" \
         "amplitude, or the depth of its exchange, differs from the run's by more than half (the rows above, and panel (a) of the figures). Only the beat" \
         "period is matched; this sigma does not describe the motion."
fi
if [ "$(value "$m" '#ill_conditioned')" = 1 ]; then
    echo
    echo "**Warning: the match is ill-conditioned** (\`sigma-match\`'s verdict): a change of the period within the" \
         "certificate's tolerance may move sigma by more than a hundredth of itself, more than the digits the paper prints."
fi
if [ "$(value "$m" '#beyond_separatrix')" = 1 ]; then
    echo
    printf '**Warning: the match lies beyond a separatrix** (`sigma-match`'"'"'s verdict): at sigma = %.6g, between 0 and the matched sigma,\n' \
        "$(value "$m" '#separatrix_sigma')"
    echo "the perturbation solution's beat period is infinite: the matched orbit lies past that orbit," \
         "on the far side from zero detuning, $(printf '%.2g' "$(value "$m" '#separatrix_percent')")% of" \
         "the way to the match. Its beat period is still the one the run has; what changes past the separatrix is the kind" \
         "of exchange, which the figures show."
fi
echo
echo "## Figures"
echo
echo "The last figure draws the match: PM1's beat period against sigma on the branch that the match takes, with the run's" \
     "beat period, whose crossing is the matched sigma (as the report's [match drawn](../report.html#the-match-drawn) does for the paper's cases)."
for f; do
    echo
    say "[![$f](../../$f)](../../$f)"
    echo
    say "Larger: [PNG](../../$f), [PDF](../../${f%.png}.pdf)."
done
echo
echo "## Provenance"
echo
for f in $CASE_DATA; do
    say "- [\`$f\`](../../$f): written by \`$(head -n 1 "$f" | sed 's/^# //')\`"
done
