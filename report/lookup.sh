# Lookups shared by the report scripts (`. report/lookup.sh`).
# value FILE COLUMN [ROW]: a quantity of a data file; without ROW, or with
# ROW -, COLUMN is "#name" for its "# result name = value" line.
value() { awk -v column="$2" -v row="${3:--}" -f tests/lookup.awk "$1"; }
# published FILE COLUMN [ROW]: the published value that tests/published.tsv
# compares with that quantity, or nothing.
published() {
    awk -F '\t' -v f="$1" -v c="$2" -v r="${3:--}" \
        '$8 == f && $9 == c && $10 == r { print $4 }' tests/published.tsv
}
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
    elif v=$(value "$1" '#energy_variation' 2>/dev/null); then printf 'not conserved (varies %.2g)' "$v"
    else printf '-'; fi
}
