#!/bin/sh
# The report's atlas section: the atlas that exists (the default one when
# make atlas has built it, else the quick one, which make report builds),
# what it shows (the findings its own page generates from its tables),
# and a link to that page.  Usage: sh report/atlas-section.sh
set -eu
if [ -f report/atlas.md ]; then page=atlas name=default how="make atlas"
else page=atlas-quick name=quick how="make report"; fi
echo "## The numerical atlas"
echo
"${BIN:-bin}/datum" -t report/text/atlas-intro.md
echo
echo "This report shows the **$name** atlas, built by \`$how\`. Its page,"
echo "[$page.html]($page.html), gives the method, the grid, every point and the maps. What it shows,"
echo "generated from its tables:"
echo
sed -n '/^## What this atlas shows$/,/^## /p' "report/$page.md" | sed '1d;$d' | grep -v '^Generated from the family tables'
