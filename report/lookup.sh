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
