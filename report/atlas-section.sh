#!/bin/sh
# The report's atlas section: the atlas that exists (the default one when
# make atlas has built it, else the quick one, which make report builds),
# what it shows (each family's findings, as bin/atlas-facts decided them:
# data/atlas/NAME/facts/FAMILY.dat), and a link to its page.
# Usage: sh report/atlas-section.sh
set -eu
. report/lookup.sh
if [ -f report/atlas.md ]; then page=atlas name=default how="make atlas"
else page=atlas-quick name=quick how="make report"; fi
dir=data/atlas/$name
echo "## The numerical atlas"
echo
"$DATUM" -t report/text/atlas-intro.md
echo
say "This report shows the **$name** atlas, built by \`$how\`. Its page,"
say "[$page.html]($page.html), gives the method, the grid, and each family's figure with a link to its points' data. What it shows:"
sh report/atlas-findings.sh "$dir"
