# Lookups shared by the report scripts (`. report/lookup.sh`), all through
# bin/datum, the one reader of the project's files.
DATUM=${BIN:-bin}/datum
# say TEXT...: a line of text as it is; dash's echo would read backslash
# escapes in it ($\tau_b$ became a TAB).
say() { printf '%s\n' "$*"; }
# picture PATH ALT: the figure PATH.png at the column's width, linked to
# itself; on a narrow screen its phone copy PATH-narrow.png
# (figures/style.gp), whose text stays readable at that width.
picture() {
    say "<div class=\"figure\"><a href=\"$1.png\"><picture><source media=\"(max-width: 40rem)\"" \
        "srcset=\"$1-narrow.png\"><img src=\"$1.png\" alt=\"$2\"></picture></a></div>"
}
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
case_of_figure() { for fc in $FIGURE_CASES; do [ "${fc%%=*}" != "$1" ] || say "${fc#*=}"; done; }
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
