#!/bin/sh
# Our CVODE (built from Debian's source package with CMake's Release type,
# solvers/sundials.sh) against Debian's own libsundials (the same version,
# built at -O0): galerkin-integrate linked against each, on the
# certificate's second runs (CERTIFICATE_SECOND, as the pipeline runs
# them) of every case and of the N = 8 energy-conserving reading of a
# mass-started four-mode case (Figures 16-17), must write the same bytes: the optimisation changes the
# speed, not one digit.  The runs are shortened to t_end = 300 (about 3.5
# beat periods of Figures 14-15, thousands of CVODE steps) to keep the
# test in seconds.
# BIN: our programs; DEBIAN_CVODE_BIN: galerkin-integrate linked against
# Debian's libraries (make check-suite builds both).
: "${BIN:=bin}" "${DEBIAN_CVODE_BIN:=build/release/debian-cvode/galerkin-integrate}"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
[ -x "$DEBIAN_CVODE_BIN" ] || { echo "FAIL $DEBIAN_CVODE_BIN is missing (make check-suite builds it)"; exit 0; }
if ldd "$DEBIAN_CVODE_BIN" | grep -q 'libsundials_cvode.so'; then
    echo "PASS $DEBIAN_CVODE_BIN is linked against Debian's shared libsundials_cvode"
else
    echo "FAIL $DEBIAN_CVODE_BIN does not load Debian's libsundials_cvode"
fi
ldd "$BIN/galerkin-integrate" | grep -q libsundials &&
    echo "FAIL $BIN/galerkin-integrate loads a shared libsundials" ||
    echo "PASS $BIN/galerkin-integrate has CVODE linked in statically"
second=$(cat build/settings/CERTIFICATE_SECOND 2>/dev/null) || second="method=adams tolerance_scale=0.001"
compare() { # name, arguments...
    name=$1; shift
    "$BIN/galerkin-integrate" -q -o "$T/ours" "$@" $second t_end=300 &&
        "$DEBIAN_CVODE_BIN" -q -o "$T/debian" "$@" $second t_end=300 ||
        { echo "FAIL $name: a run failed"; return; }
    rows=$(grep -vc '^#' "$T/ours")
    if cmp -s "$T/ours" "$T/debian"; then
        echo "PASS $name ($second t_end=300): $rows rows byte-identical with Debian's CVODE"
    else
        echo "FAIL $name: the rows differ from Debian's CVODE: $(diff "$T/ours" "$T/debian" | head -n 3)"
    fi
}
for c in params/cases/*.par; do
    compare "$(basename "$c" .par) certificate run" "$c"
done
# A mass-started four-mode case, the reading that costs CVODE most.
mass=$(for c in params/cases/*.par; do grep -Eq '^vt0 *= *0\.00001' "$c" && grep -Eq '^modes *= *4' "$c" && echo "$c"; done | head -n 1)
compare "$(basename "$mass" .par) lagrangian N = 8 reading" "$mass" model=lagrangian modes=8
