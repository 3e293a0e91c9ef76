#!/bin/sh
# Writes the standard output of a report script to OUTPUT, through a
# temporary beside it, so that a script that fails leaves no page; the
# temporary's name is this process's, so that two makes at once never
# write or remove each other's.
# Usage: sh report/markdown.sh OUTPUT SCRIPT [ARG...]
out=$1
shift
tmp=$out.tmp.$$
trap 'rm -f "$tmp"' EXIT
trap 'exit 129' HUP
trap 'exit 130' INT
trap 'exit 143' TERM
sh "$@" > "$tmp" && mv "$tmp" "$out"
