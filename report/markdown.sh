#!/bin/sh
# Writes the standard output of a report script to OUTPUT, through a
# temporary beside it, so that a script that fails leaves no page; the
# temporary's name is this process's, so that two makes at once never
# write or remove each other's.
# Usage: sh report/markdown.sh OUTPUT SCRIPT [ARG...]
set -eu
out=$1
shift
. solvers/temporary.sh
temporary "$out"
sh "$@" > "$tmp" && mv "$tmp" "$out"
