#!/bin/sh
# Tables 2 and 4 as Markdown: for each case, our matched sigma with its
# uncertainty interval, the solver's mean step and the spectrogram
# settings, beside the published values of tests/published.tsv.
# Usage: sh report/cases-table.sh N "TITLE" CASE...
set -eu # a template that cannot be filled fails the table
n=$1 title=$2; shift 2
. report/lookup.sh
. report/case-rows.sh
say "# Table $n. $title"
echo
# The rows' explanation once, under Table 2; Table 4 points to it.
if [ "$n" = 2 ]; then "$DATUM" -t report/text/cases-table.md; else echo "The rows are those of Table 2, which says how each is computed."; fi
echo
say "| | $(for c in "$@"; do printf 'Figures %s | ' "$(figure_numbers "$c" ', ')"; done)"
say "|---|$(for c in "$@"; do printf -- '---|'; done)"
case_rows "$@"
