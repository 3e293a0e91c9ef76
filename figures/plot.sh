#!/bin/sh
# Draws one figure: the gnuplot SCRIPT to OUTPUT in TERMINAL (png or pdf),
# with VARIABLE=VALUE pairs passed to the script as strings.  A PDF's
# creation date is pinned (pin-pdf-date.sh), so reruns are byte-identical.
# Usage: sh figures/plot.sh TERMINAL OUTPUT SCRIPT [VARIABLE=VALUE ...]
terminal=$1 output=$2 script=$3
shift 3
vars="terminal='$terminal'; output='$output'"
for a; do vars="$vars; ${a%%=*}='${a#*=}'"; done
SOURCE_DATE_EPOCH=0 gnuplot -e "$vars" "$script" || exit 1
[ "$terminal" != pdf ] || sh figures/pin-pdf-date.sh "$output"
