#!/bin/sh
# Table 3 as Markdown: our frequencies for each case, beside the published
# values of tests/published.tsv (the one place they are kept).
# Usage: sh report/table3.sh data/table3-*.dat > report/table3.md
set -eu # a template that cannot be filled fails the table
. report/lookup.sh

echo "# Table 3. Beam frequencies by finite elements and the one-mode equation"
echo
"$DATUM" -t report/text/table3.md
for f in "$@"; do
    m=$(value "$f" @m) se=$(value "$f" @se) modes=$(value "$f" @modes)
    echo
    say "## m = $m, \$s_e\$ = $se ($f)"
    echo
    say "| n | FEM | exact | Galerkin ($modes modes) | published | FEM - published |"
    echo "|---|---|---|---|---|---|"
    awk '!/^#/' "$f" | tail -n +2 | while read -r n fem exact gal; do
        p=$(published "$f" fem "$n")
        if [ -n "$p" ]; then
            d=$(awk -v a="$fem" -v b="$p" 'BEGIN { printf "%+.1e", a - b }')
        else
            p="(not printed)"; d=""
        fi
        printf '| %s | %.6f | %.6f | %.6f | %s | %s |\n' "$n" "$fem" "$exact" "$gal" "$p" "$d"
    done
    w=$(value "$f" '#omega1_onemode' -)
    p=$(published "$f" '#omega1_onemode' -)
    d=$(awk -v a="$w" -v b="$p" 'BEGIN { printf "%+.1e", a - b }')
    echo
    printf 'One-mode $\\omega_1$, eq. (10): %.6f (published %s, difference %s).\n' "$w" "$p" "$d"
done
