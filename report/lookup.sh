# Lookups shared by the report scripts (`. report/lookup.sh`), all through
# bin/datum, the one reader of the project's files.
DATUM=${BIN:-bin}/datum
# value FILE KEY [ROW]: a quantity of a data file (KEY "#name" for its
# "# result name = value" line, or a column with ROW).
value() { "$DATUM" "$@"; }
# published FILE KEY [ROW]: the published value that tests/published.tsv
# compares with that quantity, or nothing.
published() { "$DATUM" tests/published.tsv published "file=$1&column=$2&row=${3:--}" 2>/dev/null || :; }
# figure_numbers CASE SEPARATOR: the numbers of the paper's figures that
# draw the case, as its file lists them (data/CASE-case.dat), joined by
# SEPARATOR: "2, 3" or "2-3".
figure_numbers() {
    value "data/$1-case.dat" @figures |
        awk -v sep="$2" '{ for (i = 1; i <= NF; i++) { n = $i; sub(/^fig0*/, "", n); printf "%s%s", (i > 1 ? sep : ""), n } }'
}
# case_of_figure FIGURE: the case a figure of the paper draws, from make's
# FIGURE_CASES (FIGURE=CASE ...); nothing for a figure of no case.
case_of_figure() { for fc in $FIGURE_CASES; do [ "${fc%%=*}" != "$1" ] || echo "${fc#*=}"; done; }
# certified MATCH: the certificate's verdict in words.
certified() {
    case "$(value "$1" '#certified' 2>/dev/null)" in
    1) printf 'certified, within %.2g' "$(value "$1" '#tau_allowed')";;
    0) printf '**not certified**: more than %.2g' "$(value "$1" '#tau_allowed')";;
    *) printf 'no certificate';;
    esac
}
# energy MATCH: the run's invariant drift, or the variation of a model that
# conserves none.
energy() {
    if d=$(value "$1" '#energy_drift' 2>/dev/null); then printf 'drift %.2g' "$d"
    elif v=$(value "$1" '#energy_variation' 2>/dev/null); then printf 'varies %.2g: the model conserves none' "$v"
    else printf '-'; fi
}
# continuum_fits CASE MODEL: whether the published sigma of the case fits
# the model's continuum limit (data/continuum/CASE-MODEL.dat): "yes" when
# it lies within its printed tolerance and the limit's error of the limit's
# sigma, nothing when not, "not a limit" when the extrapolation is not in
# its asymptotic range (the limit is then only the last value).
continuum_fits() {
    f=data/continuum/$1-$2.dat
    if [ "$(value "$f" '#asymptotic')" != 1 ]; then echo "not a limit"; return; fi
    echo "{{ abs($f:#sigma_limit - tests/published.tsv:published:file=data/$1-match.dat&column=#sigma) <= tests/published.tsv:tolerance:file=data/$1-match.dat&column=#sigma + $f:#sigma_limit_error ? yes : }}" | "$DATUM" -t -
}
# continuum_agrees CASE MODEL: whether the static correction's estimate
# (data/continuum/CASE-MODEL-static.dat: its limit, or its last value where
# not in range, with its error) meets the modes' limit within the sum of
# the two errors: "yes" or "no", or "-" where the modes have no limit.
continuum_agrees() {
    f=data/continuum/$1-$2.dat s=data/continuum/$1-$2-static.dat
    if [ "$(value "$f" '#asymptotic')" != 1 ]; then echo "-"; return; fi
    echo "{{ abs($s:#tau_limit - $f:#tau_limit) <= $s:#tau_limit_error + $f:#tau_limit_error ? yes : no }}" | "$DATUM" -t -
}
# continuum_built CASE...: whether every table of the study exists, and
# the static correction's of the cases that have one.  make passes the
# study's CONTINUUM_MODELS and CONTINUUM_STATIC_CASES (report/report.mk).
continuum_built() {
    for c; do for m in ${CONTINUUM_MODELS:?set by make}; do
        [ -f "data/continuum/$c-$m.dat" ] || return 1
        ! continuum_corrected "$c" || [ -f "data/continuum/$c-$m-static.dat" ] || return 1
    done; done
}
# continuum_one_mode CASE: whether the case's paper run is eq. (9), one
# mode: the study's N-mode runs keep its omega, so their sigma is another
# detuning, and the paper's mode count is not NM4.
continuum_one_mode() { [ "$(value "data/$1-numerical.dat" @model)" = nm1 ]; }
# continuum_rows TABLE COLUMN FORMAT: a column of a continuum table, its
# rows joined by commas.
continuum_rows() {
    awk -v c="$2" -v f="$3" '!/^#/ && $1 == "N" { for (i = 1; i <= NF; i++) if ($i == c) k = i; next }
        !/^#/ && k { printf "%s" f, sep, $k; sep = ", " }' "$1"
}
# continuum_limit TABLE: its limit and error, or its last value and error
# in brackets where that is not in the asymptotic range.
continuum_limit() {
    l=$(echo "{{ $1:#tau_limit | %.6g }} +- {{ $1:#tau_limit_error | %.2g }}" | "$DATUM" -t -)
    if [ "$(value "$1" '#asymptotic')" = 1 ]; then echo "$l"; else echo "[$l]"; fi
}
# continuum_corrected CASE: whether the study runs the case with the
# static correction too.
continuum_corrected() { case " ${CONTINUUM_STATIC_CASES?set by make} " in *" $1 "*) return 0;; esac; return 1; }
