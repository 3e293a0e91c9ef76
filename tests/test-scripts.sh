#!/bin/sh
# The pipeline's scripts stop at the first failed call: every script of
# data/, report/, figures/ and solvers/ (each file that starts with #!)
# sets -e and -u before its first command; and data/continuum.sh, which
# reads every match of a table, refuses each kind of bad input (a match
# without a quantity, a missing match, rows that do not double or are too
# few, a paper N that is no row, a NEAR or PAPER that is no number) with
# exit 2 and a message, and writes no table.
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
# Matches of N = 1, 2, 4, 8, 16 whose values converge.
for n in 1 2 4 8 16; do
    awk -v n=$n 'BEGIN { printf "# sigma-match sources:0\n# result tau_measured = %.17g\n# result sigma = %.17g\n# result tau_change = 1e-9\n# result certified = 1\nbeat t_start t_end period\n1 0 1 1\n", 85 + 3 / n ^ 2, -0.0097 - 0.001 / n ^ 2 }' > "$dir/m$n.dat"
done
grep -v tau_measured "$dir/m4.dat" > "$dir/no-tau.dat"
rows() { for n in "$@"; do printf ' %s=%s' "${n%%:*}" "$dir/${n#*:}"; done; }
ok=$(rows 1:m1.dat 2:m2.dat 4:m4.dat 8:m8.dat 16:m16.dat)
table() { # NAME REGEX PAPER NEAR ROWS
    name=$1 pattern=$2 paper=$3 near=$4; shift 4
    # shellcheck disable=SC2086 # the rows are words
    sh data/continuum.sh x nm "$paper" "$near" $* > "$dir/table" 2> "$dir/err"; rc=$?
    if [ $rc -eq 2 ] && grep -Eq -- "$pattern" "$dir/err"; then pass "data/continuum.sh: $name refused ($(cat "$dir/err"))"
    else fail "data/continuum.sh: $name: status $rc: $(cat "$dir/err") $(head -n 2 "$dir/table")"; fi
}
sh data/continuum.sh x nm 4 0.01 $ok > "$dir/table" && grep -q '^# result tau_limit = 85$' "$dir/table" &&
    pass "data/continuum.sh: a good table extrapolates to its limit" || fail "data/continuum.sh on good rows: $(head -n 3 "$dir/table")"
table "a match without tau_measured" "lacks a quantity" 4 0.01 $(rows 1:m1.dat 2:m2.dat 4:no-tau.dat 8:m8.dat 16:m16.dat)
table "a missing match" "no match" 4 0.01 $(rows 1:m1.dat 2:m2.dat 4:none.dat 8:m8.dat 16:m16.dat)
table "rows falling" "not twice" 4 0.01 $(rows 16:m16.dat 8:m8.dat 4:m4.dat 2:m2.dat 1:m1.dat)
table "a row twice" "not twice" 4 0.01 $(rows 1:m1.dat 2:m2.dat 4:m4.dat 4:m4.dat 8:m8.dat)
table "counts that do not double" "not twice" 4 0.01 $(rows 1:m1.dat 4:m4.dat 8:m8.dat 16:m16.dat)
table "a negative count" "not a whole number" 4 0.01 $(rows -4:m4.dat 2:m2.dat 4:m4.dat 8:m8.dat)
table "two rows" "four N at least" 4 0.01 $(rows 8:m8.dat 16:m16.dat)
table "NEAR abc" "NEAR 'abc'" 4 abc $ok
table "NEAR empty" "NEAR ''" 4 '' $ok
table "PAPER 4.5" "PAPER '4.5'" 4.5 0.01 $ok
table "no row for the paper's N" "no row for the paper" 32 0.01 $ok
