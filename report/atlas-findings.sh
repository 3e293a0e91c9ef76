#!/bin/sh
# What an atlas shows, family by family in its plan's order, as Markdown:
# each family's findings as bullets, as bin/atlas-facts decided them
# (DATADIR/facts/FAMILY.dat).  Only lookups.
# Usage: sh report/atlas-findings.sh DATADIR
set -eu
. report/lookup.sh
for file in $(value "$1/plan.dat" @families | tr ',' ' '); do
    f=$(basename "$file" .par)
    echo
    say "**Family $f.**"
    echo
    i=1 n=$(value "$1/facts/$f.dat" '#findings')
    while [ "$i" -le "$n" ]; do
        say "- $(value "$1/facts/$f.dat" "@finding_$i")"
        i=$((i + 1))
    done
done
