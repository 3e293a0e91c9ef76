#!/bin/sh
# The data-file reader (solvers/core/table.c) on what it must refuse or
# accept: a column named twice and a missing row, each named where it is;
# a UTF-8 byte-order mark.
. tests/lib.sh
"$BIN/perturb-elliptic" -o "$dir/h.dat" "$NM1_BEAM" t_end=1000 dt_out=0.05
# Duplicate column names.
printf 't tip tip\n0 1 2\n0.1 2 3\n' > "$dir/dup.dat"
refuses "stft: a column named twice" "dup.dat:1: column 'tip' is named twice" stft -o "$dir/o" in="$dir/dup.dat"
refuses "sigma-match: a column named twice" "dup.dat:1: column 'tip' is named twice" sigma-match -o "$dir/o" "$NM1_BEAM" in="$dir/dup.dat"

# A missing row is named where it is missing.
awk '!/^#/ && ++n == 1001 { next } { print }' "$dir/h.dat" > "$dir/gap.dat"
refuses "a missing data row is named at its place" "gap.dat: data row 1000: t = 50 where .* puts 49.95" \
    stft -o "$dir/o" in="$dir/gap.dat"

# A UTF-8 byte-order mark is accepted in a data file.
printf '\357\273\277' | cat - "$dir/h.dat" > "$dir/bom.dat"
"$BIN/stft" -q -o "$dir/o" in="$dir/bom.dat" && pass "a byte-order mark in a data file" || fail "BOM in a data file"
