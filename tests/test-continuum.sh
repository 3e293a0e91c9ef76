#!/bin/sh
# The continuum study's extrapolation (bin/continuum-limit) on match files
# whose beat periods follow a closed form: tau_N = 100 + 30 / N^2 has the
# limit 100 and order 2 exactly (Richardson is exact for one power), and
# the step before predicts N = 16 exactly; differences that change sign
# are not in the asymptotic range, nor is a last triple after one whose
# differences do, and the limit is then the last value;
# where the limit moves from one triple of N to the next by more than the
# last correction, that move is its error; the paper's N is within, not
# within or undecided against the margin near as its distance from the
# limit with the limit's error is; bad rows are input errors.
# Tolerances: a few units in the last place of the limit (the arithmetic
# of three subtractions and a division on numbers near 100).
SUITE=continuum
. tests/lib.sh
match() { # N tau sigma
    printf '# sigma-match\n# result tau_measured = %s\n# result sigma = %s\n# result tau_change = 1e-9\n# result certified = 1\n' "$2" "$3" > "$dir/m$1.dat"
}
for n in 1 2 4 8 16; do
    match $n "$(awk -v n=$n 'BEGIN { printf "%.17g", 100 + 30 / (n * n) }')" "$(awk -v n=$n 'BEGIN { printf "%.17g", -0.001 - 0.01 / (n * n) }')"
done
args=$(for n in 1 2 4 8 16; do printf ' %s=%s' $n "$dir/m$n.dat"; done)
"$BIN/continuum-limit" rows="$args" paper_modes=4 near=0.01 > "$dir/t.dat"
r() { "$BIN/datum" "$dir/t.dat" "#$1"; }
awk -v l="$(r tau_limit)" -v o="$(r order)" -v p="$(r predicted_tau)" -v s="$(r sigma_limit)" \
    'BEGIN { exit !(l - 100 < 1e-12 && 100 - l < 1e-12 && o - 2 < 1e-12 && 2 - o < 1e-12 &&
                    p - 100.1171875 < 1e-12 && 100.1171875 - p < 1e-12 && s + 0.001 < 1e-15 && -0.001 - s < 1e-15) }' &&
    [ "$(r asymptotic)" = 1 ] && [ "$(r prediction_holds)" = 1 ] &&
    pass "tau_N = 100 + 30/N^2: limit $(r tau_limit), order $(r order), N = 16 predicted as $(r predicted_tau)" ||
    fail "power law: limit $(r tau_limit), order $(r order), predicted $(r predicted_tau), sigma $(r sigma_limit)"
awk -v r="$(r paper_relative)" 'BEGIN { e = 30 / 16 / 100; exit !(r - e < 1e-14 && e - r < 1e-14) }' &&
    [ "$("$BIN/datum" "$dir/t.dat" @paper_near)" = "not within" ] && [ "$(r paper_modes)" = 4 ] &&
    pass "N = 4 is 30/16/100 = 1.9% from the limit ($(r paper_relative)): not within 1%" ||
    fail "paper's N: relative $(r paper_relative), near $("$BIN/datum" "$dir/t.dat" @paper_near)"
[ "$(r sigma_asymptotic)" = 1 ] && pass "sigma_N = -0.001 - 0.01/N^2: its own range, in range" ||
    fail "sigma's range: $(r sigma_asymptotic)"
"$BIN/continuum-limit" rows="$args" paper_modes=4 near=0.02 > "$dir/t.dat"
[ "$("$BIN/datum" "$dir/t.dat" @paper_near)" = within ] &&
    pass "the same 1.9% with its error of 1e-11 is within 2%" || fail "within 2%: $("$BIN/datum" "$dir/t.dat" @paper_near)"
# Bad input, each kind an input error (exit 2) with a message that names
# it, and no table written: a match without a quantity or missing, rows
# that do not double (falling, repeated, a gap), a count that is no whole
# number, too few rows, a paper N that is no row, a near or paper_modes
# that is no number.
for n in 1 2 4 8 16; do
    awk -v n=$n 'BEGIN { printf "# sigma-match\n# result tau_measured = %.17g\n# result sigma = %.17g\n# result tau_change = 1e-9\n# result certified = 1\n", 85 + 3 / n ^ 2, -0.0097 - 0.001 / n ^ 2 }' > "$dir/g$n.dat"
done
grep -v tau_measured "$dir/g4.dat" > "$dir/no-tau.dat"
rows() { for n in "$@"; do printf ' %s=%s' "${n%%:*}" "$dir/${n#*:}"; done; }
ok=$(rows 1:g1.dat 2:g2.dat 4:g4.dat 8:g8.dat 16:g16.dat)
"$BIN/continuum-limit" rows="$ok" > "$dir/t.dat" && [ "$(r tau_limit)" = 85 ] &&
    pass "a good table extrapolates 85 + 3/N^2 to 85" || fail "good rows: $(r tau_limit)"
refused() { # WHAT PATTERN ARGS...
    what=$1 pattern=$2; shift 2
    rm -f "$dir/bad.dat"
    "$BIN/continuum-limit" -o "$dir/bad.dat" "$@" > /dev/null 2> "$dir/err"; rc=$?
    [ $rc -eq 2 ] && grep -Eq -- "$pattern" "$dir/err" && [ ! -e "$dir/bad.dat" ] &&
        pass "$what: exit 2 ($(cat "$dir/err")), no table" || fail "$what: exit $rc, $(cat "$dir/err")"
}
refused "a match without tau_measured" "no-tau.dat has no result 'tau_measured'" rows="$(rows 1:g1.dat 2:g2.dat 4:no-tau.dat 8:g8.dat 16:g16.dat)"
refused "a missing match" "none.dat: cannot open" rows="$(rows 1:g1.dat 2:g2.dat 4:none.dat 8:g8.dat 16:g16.dat)"
refused "rows falling" "not twice" rows="$(rows 16:g16.dat 8:g8.dat 4:g4.dat 2:g2.dat 1:g1.dat)"
refused "a row twice" "not twice" rows="$(rows 1:g1.dat 2:g2.dat 4:g4.dat 4:g4.dat 8:g8.dat)"
refused "counts that do not double" "not twice" rows="$(rows 1:g1.dat 4:g4.dat 8:g8.dat 16:g16.dat)"
refused "a negative count" "is not N=MATCH" rows="$(rows -4:g4.dat 2:g2.dat 4:g4.dat 8:g8.dat)"
refused "a count that is a word" "is not N=MATCH" rows="$(rows 1:g1.dat two:g2.dat 4:g4.dat 8:g8.dat)"
refused "two rows" "four N at least" rows="$(rows 8:g8.dat 16:g16.dat)"
refused "near abc" "key 'near' = 'abc'" rows="$ok" near=abc
refused "near empty" "key 'near' = ''" rows="$ok" near=
refused "paper_modes 4.5" "key 'paper_modes' = '4.5'" rows="$ok" paper_modes=4.5
refused "no row for the paper's N" "no row for the paper's N = 32" rows="$ok" paper_modes=32
match 16 100.6 -0.00104
"$BIN/continuum-limit" rows="$args" paper_modes=4 near=0.01 > "$dir/t.dat"
[ "$(r asymptotic)" = 0 ] && awk -v l="$(r tau_limit)" 'BEGIN { exit !(l == 100.6) }' &&
    [ "$("$BIN/datum" "$dir/t.dat" @paper_near)" = "no limit" ] &&
    pass "differences that change sign: not in the asymptotic range, the limit is the last value, nothing to be near" ||
    fail "sign change: asymptotic $(r asymptotic), limit $(r tau_limit)"
# The last triple alone is not enough: tau = 100, 103, 102, 101.5 at
# N = 2 to 16 has differences +3, -1, -0.5, so (4, 8, 16) would
# extrapolate while (2, 4, 8) changes sign; the limit is the last value.
for n in 2 4 8 16; do
    match $n "$(awk -v n=$n 'BEGIN { print (n == 2 ? 100 : n == 4 ? 103 : n == 8 ? 102 : 101.5) }')" -0.001
done
"$BIN/continuum-limit" rows="$args" paper_modes=4 near=0.01 > "$dir/t.dat"
[ "$(r asymptotic)" = 0 ] && awk -v l="$(r tau_limit)" -v e="$(r tau_limit_error)" 'BEGIN { exit !(l == 101.5 && e - 1 < 2e-9 && e - 1 > 0) }' &&
    pass "an in-range last triple after one that changes sign: not in the asymptotic range, the last value with the larger of the last two changes (1, and the certificate's 1e-9) as its error" ||
    fail "last triple alone: asymptotic $(r asymptotic), limit $(r tau_limit)"
# The error is the larger of the correction and the limit's change: with
# tau = 110, 104, 102, 101.5 at N = 2 to 16 the triple (2, 4, 8) gives the
# limit 101 and (4, 8, 16) gives 101.5 - 0.5 / 3 = 101.3333, a change of
# 1/3 against a correction of 1/6; the error is 1/3 and the certificate's
# 1e-9 (to the rounding of a few operations near 100).
for n in 2 4 8 16; do
    match $n "$(awk -v n=$n 'BEGIN { print (n == 2 ? 110 : n == 4 ? 104 : n == 8 ? 102 : 101.5) }')" -0.001
done
"$BIN/continuum-limit" rows="$args" paper_modes=4 near=0.01 > "$dir/t.dat"
awk -v e="$(r tau_limit_error)" -v l="$(r tau_limit)" 'BEGIN { x = 1 / 3 + 1e-9; y = 101.5 - 0.5 / 3
    exit !(e - x < 1e-12 && x - e < 1e-12 && l - y < 1e-12 && y - l < 1e-12) }' &&
    pass "the limit's error is its change from the triple before ($(r tau_limit_error)) where that exceeds the correction" ||
    fail "error from the triple before: limit $(r tau_limit), error $(r tau_limit_error)"
# Undecided: N = 4 (tau 104) is 2.63% from that limit, whose error is
# 1/3 of 101.33, 0.33%: 2.6% lies between 2.63 - 0.33 and 2.63 + 0.33.
"$BIN/continuum-limit" rows="$args" paper_modes=4 near=0.026 > "$dir/t.dat"
[ "$("$BIN/datum" "$dir/t.dat" @paper_near)" = undecided ] &&
    pass "2.63% +- 0.33% against 2.6%: undecided, the limit's error spans the margin" ||
    fail "undecided: $("$BIN/datum" "$dir/t.dat" @paper_near), relative $(r paper_relative) +- $(r paper_relative_error)"
