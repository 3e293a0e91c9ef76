#!/bin/sh
# Writes the standard output of a report script to OUTPUT, through a
# temporary beside it, so that a script that fails leaves no page.
# Usage: sh report/markdown.sh OUTPUT SCRIPT [ARG...]
out=$1
shift
trap 'rm -f "$out.tmp"' EXIT
trap 'exit 129' HUP
trap 'exit 130' INT
trap 'exit 143' TERM
sh "$@" > "$out.tmp" && mv "$out.tmp" "$out"
