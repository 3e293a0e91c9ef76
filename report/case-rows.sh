# The rows of a comparison of cases (Tables 2 and 4, and a case's page),
# `. report/case-rows.sh` after report/lookup.sh: case_rows CASE... prints
# one Markdown table row a quantity, a column a case; the published rows
# only where PUBLISHED_ROWS is not "no".
param() { value "data/$1-numerical.dat" "@$2"; }
published_or_lost() { v=$(published "$1" "$2"); say "${v:-(lost)}"; }
case_rows() {
    row() { label=$1; shift; printf '| %s |' "$label"; for c in "$@"; do printf ' %s |' "$(eval "$ROW")"; done; echo; }
    ROW='say "m = $(param $c m), \$s_e\$ = $(param $c se), \$s_0\$ = $(param $c s0), \$v_{t0}\$ = $(param $c vt0)"'; row "case" "$@"
    ROW='say "$(param $c model)$( [ "$(param $c model)" = nm ] && say ", $(param $c modes) modes"), \$\\omega\$ = $(printf %.6f $(param $c omega)) ($(param $c omega_from 2>/dev/null || echo given))"'; row "model" "$@"
    ROW='printf "%.6f" $(value data/$c-match.dat "#tau_measured"); printf " +- %.2g (%s periods)" $(value data/$c-match.dat "#tau_spread") $(value data/$c-match.dat "#periods")'; row "beat period (numerical)" "$@"
    ROW='printf "%.6g (%s)" $(value data/$c-match.dat "#tau_change") "$(certified data/$c-match.dat)"'; row "certificate: change of the period" "$@"
    ROW='energy data/$c-match.dat'; row "energy" "$@"
    ROW='printf "%.8g " $(value data/$c-match.dat "#sigma"); say "{{ interval(data/$c-match.dat:#sigma_low, data/$c-match.dat:#sigma_high) }}" | "$DATUM" -t -'; row "\$\\sigma\$, ours [interval]" "$@"
    [ "${PUBLISHED_ROWS:-}" = no ] || { ROW='published_or_lost data/$c-match.dat "#sigma"'; row "\$\\sigma\$, published" "$@"; }
    ROW='printf "%.5f" $(value data/$c-numerical.dat "#natural_detuning")'; row "natural detuning" "$@"
    ROW='printf "%.5f (rtol %s)" $(value data/$c-numerical.dat "#mean_step") $(param $c rtol)'; row "mean solver step, ours" "$@"
    [ "${PUBLISHED_ROWS:-}" = no ] || { ROW='published_or_lost data/$c-numerical.dat "#mean_step"'; row "mean solver step, published" "$@"; }
    ROW='say "$(value data/$c-spectrogram-mass.dat @segments) x $(value data/$c-spectrogram-mass.dat @segment) points"'; row "spectrogram window, ours" "$@"
}
