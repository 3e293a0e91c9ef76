#!/bin/sh
# The Makefile's settings that the report states, as a data file that
# bin/datum reads: one "# result NAME = VALUE" line each.
# Usage: sh data/settings.sh NAME=VALUE... > data/settings.dat
set -eu
echo "# make settings (data/cases.mk, data/readings.mk)"
for setting; do printf '# result %s = %s\n' "${setting%%=*}" "${setting#*=}"; done
