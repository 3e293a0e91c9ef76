#!/bin/sh
# Draws one figure: the gnuplot SCRIPT to OUTPUT in TERMINAL (png or pdf),
# with VARIABLE=VALUE pairs passed to the script as strings.  A PDF's
# creation date is pinned (pin-pdf-date.sh), so reruns are byte-identical.
# Usage: sh figures/plot.sh TERMINAL OUTPUT SCRIPT [VARIABLE=VALUE ...]
# Drawn into a temporary of this process's own and renamed, so that a
# failed or interrupted plot leaves no figure and two makes at once never
# write into one file.
set -eu
terminal=$1 output=$2 script=$3
shift 3
. solvers/temporary.sh
temporary "$output"
vars="terminal='$terminal'; output='$tmp'"
for a; do vars="$vars; ${a%%=*}='${a#*=}'"; done
SOURCE_DATE_EPOCH=0 gnuplot -e "$vars" "$script" || exit 1
[ "$terminal" != pdf ] || sh figures/pin-pdf-date.sh "$tmp"
mv "$tmp" "$output"
