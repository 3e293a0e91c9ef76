#!/bin/sh
# The machine and the libraries that built the report's data, as a
# Markdown table: each version asked of the system (dpkg) or of the tool.
set -eu
. report/lookup.sh
pkg() { dpkg-query -W -f '${Version}' "$1" 2>/dev/null || echo "not installed"; }
echo "| component | version |"
echo "|---|---|"
say "| C compiler | $(${CC:-cc} --version 2>/dev/null | head -n 1) |"
say "| GSL (rk8pd, elliptic integrals) | $(pkg libgsl-dev) |"
say "| FFTW3 | $(pkg libfftw3-dev) |"
say "| SUNDIALS CVODE, built from Debian's source package | $(cat build/sundials/debian-version 2>/dev/null || echo unknown) |"
say "| LAPACKE | $(pkg liblapacke-dev) |"
say "| gnuplot | $(gnuplot --version 2>/dev/null || echo "not installed") |"
say "| pandoc | $(pandoc --version 2>/dev/null | head -n 1) |"
say "| machine | $(uname -srm), $(nproc) cores, $(sed -n 's/^model name[^:]*: //p' /proc/cpuinfo | sort -u | head -n 1) |"
echo
echo "The run time of each stage of the last build: [timings.html](timings.html)."
