#!/bin/sh
# Tables 2 and 4 as Markdown: for each case, our matched sigma with its
# uncertainty interval, the solver's mean step and the spectrogram
# settings, beside the published values of tests/published.tsv.
# Usage: sh report/cases-table.sh N "TITLE" CASE...
n=$1 title=$2; shift 2
. report/lookup.sh
param() { sed -n "s/^$2 *= *//p" "params/$1.par" | sed 's/#.*//; s/ *$//'; }
published_or_lost() { v=$(published "$1" "$2"); echo "${v:-(lost)}"; }
echo "# Table $n. $title"
echo
echo "Our values from the parameter files and the generated data; the"
echo "published ones from tests/published.tsv. sigma is matched by"
echo "Algorithm 4.1 (sigma-match) against the one-mode perturbation solution;"
echo "the interval covers both the spread of the measured beat periods carried"
echo "through d tau_b / d sigma and the convergence certificate: the change of"
echo "sigma when the run is repeated at a hundredth of its tolerances and with"
echo "CVODE Adams, an independent integrator, at a thousandth. The energy row is the drift of the"
echo "model's exact invariant (NM1: eq. 9's; eqs. 3-4 conserve none, so there"
echo "its variation is the model's). The natural detuning is omega - 2 omega_1"
echo "of the run, with the one-mode omega_1 of eq. (10)."
echo
echo "| | $(for c in "$@"; do printf 'Figures %s | ' "$(echo $c | sed 's/fig//; s/-/, /; s/^0//; s/, 0/, /')"; done)"
echo "|---|$(for c in "$@"; do printf -- '---|'; done)"
row() { label=$1; shift; printf '| %s |' "$label"; for c in "$@"; do printf ' %s |' "$(eval "$ROW")"; done; echo; }
ROW='echo "m = $(param $c m), s_e = $(param $c se), s_0 = $(param $c s0), v_t0 = $(param $c vt0)"'; row "case" "$@"
ROW='echo "$(param $c model)$( [ "$(param $c model)" = nm ] && echo ", $(param $c modes) modes"), omega = $(printf %.6f $(awk "/^# omega =/ {print \$4; exit}" data/$c-numerical.dat)) ($(param $c omega_from))"'; row "model" "$@"
ROW='printf "%.6f" $(value data/$c-match.dat "#tau_measured"); printf " +- %.2g (%s periods)" $(value data/$c-match.dat "#tau_spread") $(value data/$c-match.dat "#periods")'; row "beat period (numerical)" "$@"
ROW='printf "%.6g (%s)" $(value data/$c-match.dat "#tau_change") "$(certified data/$c-match.dat)"'; row "certificate: change of the period" "$@"
ROW='energy data/$c-match.dat'; row "energy" "$@"
ROW='printf "%.6f [%.6f, %.6f]" $(value data/$c-match.dat "#sigma") $(value data/$c-match.dat "#sigma_low") $(value data/$c-match.dat "#sigma_high")'; row "sigma, ours [interval]" "$@"
ROW='published_or_lost data/$c-match.dat "#sigma"'; row "sigma, published" "$@"
ROW='awk -v w=$(awk "/^# omega =/ {print \$4; exit}" data/$c-numerical.dat) -v w1=$(value data/$c-match.dat "#omega1_onemode") "BEGIN { printf \"%.5f\", w - 2 * w1 }"'; row "natural detuning" "$@"
ROW='printf "%.5f (rtol %s)" $(value data/$c-numerical.dat "#mean_step") $(param $c rtol)'; row "mean solver step, ours" "$@"
ROW='published_or_lost data/$c-numerical.dat "#mean_step"'; row "mean solver step, published" "$@"
ROW='echo "$(param $c segments) x $(param $c segment) points"'; row "spectrogram window, ours" "$@"
