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

# The figures read numbers from text through style.gp's num(), since
# gnuplot's real() refuses "5e-6" (an exponent after a mantissa without a
# point), as %g and parameter files write numbers: num() reads each form,
# and no figure script calls real() itself.
got=$(gnuplot -e "terminal = 'png'; output = '/dev/null'" -e 'load "figures/style.gp"; print sprintf("%g %g %g %g %g %g", num("5e-6"), num("1e-05"), num("-2E+3"), num("0.03"), num("7"), num("1.5e3"))' 2>&1)
[ "$got" = "5e-06 1e-05 -2000 0.03 7 1500" ] && pass "figures: num() reads 5e-6, 1e-05, -2E+3, 0.03, 7 and 1.5e3" ||
    fail "figures: num() of 5e-6 1e-05 -2E+3 0.03 7 1.5e3 gave '$got'"
direct=$(grep -l 'real(' figures/*.gp | grep -v '^figures/style.gp$')
[ -z "$direct" ] && pass "figures: no script but style.gp calls real()" || fail "figures: real() called in $direct"
