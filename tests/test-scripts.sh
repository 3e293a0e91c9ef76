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

# A phone's copy of a figure breaks its titles (figures/wrap.awk through
# style.gp's wrapped()) only at ", ", "; " and ": " or before " (", into
# lines no longer than the width asked, counting what gnuplot shows of
# its markup, each line in the font group asked; the wide copy keeps the
# title whole.
title='Figure 2. Mass response, 1:2 IR, m = 1, s_{10} = 0.00001 (ours; {/Symbol s} = -0.0002)'
got=$(printf '%s\n' "$title" | awk -v width=30 -v open='{/*0.85 ' -v shut='}' -f figures/wrap.awk)
want='{/*0.85 Figure 2. Mass response,}
{/*0.85 1:2 IR, m = 1, s_{10} = 0.00001}
{/*0.85 (ours; {/Symbol s} = -0.0002)}'
[ "$got" = "$want" ] && pass "figures: wrap.awk breaks a title at its commas and before its parenthesis, by what gnuplot shows" ||
    fail "figures: wrap.awk gave '$got'"
got=$(printf '%s\n' "$title" | awk -v width=200 -f figures/wrap.awk)
[ "$got" = "$title" ] && pass "figures: wrap.awk keeps a title shorter than its width whole" || fail "figures: wrap.awk changed a short title to '$got'"
got=$(gnuplot -e "terminal = 'narrow'; output = '/dev/null'" -e "load 'figures/style.gp'; t = wrapped(\"it's: a, b\", 1); print sprintf('%d %s', breaks(t), t)" 2>&1)
wide=$(gnuplot -e "terminal = 'png'; output = '/dev/null'" -e "load 'figures/style.gp'; print wrapped(\"$title\", 1)" 2>&1)
[ "$got" = "0 it's: a, b" ] && [ "$wide" = "$title" ] && pass "figures: wrapped() passes a quote through the shell, and the wide copy keeps the title" ||
    fail "figures: wrapped() gave '$got' (narrow) and '$wide' (wide)"
