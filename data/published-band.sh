#!/bin/sh
# The sigma range about a case's published sigma that the matching
# figure draws in equal steps: NEAR times its printed tolerance either
# side (tests/published.tsv), as perturb-elliptic's sweep_min and
# sweep_max.
# Usage: sh data/published-band.sh MATCH NEAR
#   MATCH: the case's data/CASE-match.dat, which tests/published.tsv
#   names beside the published sigma.
# Environment: BIN, where datum is.
set -eu
match=$1 near=$2
cell() { "$BIN/datum" tests/published.tsv "$1" "file=$match&column=#sigma" || exit 2; }
awk -v p="$(cell published)" -v t="$(cell tolerance)" -v near="$near" \
    'BEGIN { printf "sweep_min=%.17g sweep_max=%.17g\n", p - near * t, p + near * t }'
