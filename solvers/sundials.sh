#!/bin/sh
# Builds SUNDIALS' CVODE, with its serial vector and dense matrix and
# linear solver, from Debian's own source package of the version Debian
# ships, optimised and static, into the prefix PREFIX.
#
# Why not Debian's libsundials: its debian/rules (6.4.1) passes
# -DCMAKE_C_FLAGS=-fcommon, which replaces the -O2 of dpkg-buildflags, so
# the libraries are built at -O0 and CVODE, the certificates' second
# integrator, runs about three times slower than the same code built with
# CMake's Release type.  tests/test-sundials.sh shows that the two give the
# same rows.
#
# The source package is fetched without touching the system's apt setup:
# a private source list with a deb-src entry of the system's own Debian
# mirror, suite and key, and private package lists.
#
# Usage: sh solvers/sundials.sh PREFIX   (a log goes to PREFIX.log)
set -eu
[ $# -eq 1 ] || { echo "usage: sh solvers/sundials.sh PREFIX" >&2; exit 2; }
prefix=$1
work=$(mktemp -d)
trap 'rm -rf "$work" "$prefix.tmp"' EXIT
trap 'exit 130' INT
trap 'exit 143' TERM
log=$prefix.log
mkdir -p "$(dirname "$prefix")"
: > "$log"
fail() { echo "sundials.sh: $1 (log: $log)" >&2; tail -n 5 "$log" >&2; exit 1; }

# The system's Debian entry (deb822 or one-line format), as deb-src.
mkdir -p "$work/sources" "$work/lists/partial"
{
    for f in /etc/apt/sources.list.d/*.sources; do
        [ -f "$f" ] && awk 'BEGIN { RS = ""; FS = "\n" }
            /(^|\n)Types:[^\n]*deb/ && /(^|\n)URIs:[^\n]*\/debian\/?(\n|$)/ {
                for (i = 1; i <= NF; i++)
                    if ($i ~ /^(URIs|Suites|Components|Signed-By):/) {
                        if ($i ~ /^Suites:/) { split($i, s, " "); $i = "Suites: " s[2] }
                        print $i
                    }
                exit }' "$f"
    done
    [ -f /etc/apt/sources.list ] && awk '$1 == "deb" && $0 !~ /security/ {
        i = 2; opts = ""
        if ($2 ~ /^\[/) { opts = $2; i = 3 }
        key = ""
        if (match(opts, /signed-by=[^] ]*/)) key = substr(opts, RSTART + 10, RLENGTH - 10)
        print "URIs: " $i; print "Suites: " $(i + 1); print "Components: main"
        if (key != "") print "Signed-By: " key
        exit }' /etc/apt/sources.list
} | awk 'NR <= 4' > "$work/entry"
[ -s "$work/entry" ] || fail "no Debian entry found in /etc/apt/sources.list(.d)"
{ echo "Types: deb-src"; cat "$work/entry"; } > "$work/sources/debian-src.sources"
apt_private="-o Dir::Etc::SourceList=/dev/null -o Dir::Etc::SourceParts=$work/sources
    -o Dir::State::Lists=$work/lists -o APT::Sandbox::User=root"

echo "sundials: fetching Debian's source package"
# shellcheck disable=SC2086
(cd "$work" && apt-get $apt_private -q update && apt-get $apt_private -q source --download-only sundials) \
    >> "$log" 2>&1 || fail "could not fetch Debian's sundials source package"
dsc=$(ls "$work"/sundials_*.dsc)
dpkg-source -x "$dsc" "$work/src" >> "$log" 2>&1 || fail "could not unpack $dsc"
version=$(sed -n 's/^Version: //p' "$dsc")

echo "sundials: building CVODE $version (Release, static)"
cmake -S "$work/src" -B "$work/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_FLAGS=-fcommon \
    -DCMAKE_INSTALL_PREFIX="$(pwd)/$prefix.tmp" -DCMAKE_INSTALL_LIBDIR=lib \
    -DBUILD_SHARED_LIBS=OFF -DBUILD_STATIC_LIBS=ON -DCMAKE_POSITION_INDEPENDENT_CODE=ON \
    -DBUILD_CVODE=ON -DBUILD_ARKODE=OFF -DBUILD_CVODES=OFF -DBUILD_IDA=OFF \
    -DBUILD_IDAS=OFF -DBUILD_KINSOL=OFF -DBUILD_FORTRAN_MODULE_INTERFACE=OFF \
    -DEXAMPLES_ENABLE_C=OFF -DEXAMPLES_ENABLE_CXX=OFF -DEXAMPLES_INSTALL=OFF \
    -DENABLE_MPI=OFF -DENABLE_OPENMP=OFF -DENABLE_PTHREAD=OFF >> "$log" 2>&1 \
    || fail "cmake could not configure SUNDIALS"
cmake --build "$work/build" -j "$(nproc 2>/dev/null || echo 1)" >> "$log" 2>&1 || fail "SUNDIALS did not build"
cmake --install "$work/build" >> "$log" 2>&1 || fail "SUNDIALS did not install"
echo "$version" > "$prefix.tmp/debian-version"
rm -rf "$prefix"
mv "$prefix.tmp" "$prefix"
echo "sundials: CVODE $version in $prefix"
