#!/bin/sh
# The pipeline's scripts stop at the first failed call: every script of
# data/, report/, figures/ and solvers/ (each file that starts with #!)
# sets -e and -u before its first command.
SUITE=scripts
. tests/lib.sh
for f in data/*.sh report/*.sh figures/*.sh solvers/*.sh; do
    head -n 1 "$f" | grep -q '^#!' || continue
    first=$(grep -v -e '^#' -e '^[[:space:]]*$' "$f" | head -n 1)
    case $first in
    "set -eu"*) pass "$f: set -eu before its first command" ;;
    *) fail "$f: its first command is not set -eu: $first" ;;
    esac
done
