#!/bin/sh
# A figure's verdict restated against the continuum limit, as
# solvers/continuum-facts.c decides it (CONTINUUM_FACTS, from make, where
# make continuum has built the study): for the case's N-mode models, the
# limits of the matched sigma, whether the published sigma fits them, and
# how near the paper's mode count is; or, for a case of eq. (9), why the
# limit does not restate it.  Only lookups.
# Usage: sh report/continuum-verdict.sh CASE
set -eu
. report/lookup.sh
printf '**Against the continuum limit** (`make continuum`), case `%s`: ' "$1"
"$DATUM" -t "report/text/continuum-verdict-$(value "$CONTINUUM_FACTS" "@${1}_verdict_kind").md" case="$1" facts="$CONTINUUM_FACTS"
