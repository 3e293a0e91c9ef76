#!/bin/sh
# The second round of adversarial inputs (issue 12): outputs that would
# replace an input or write through a link or device, row counts that
# overflow, duplicate columns, byte-order marks, ranges the programs cannot
# honour, one number rule, keys in a shared file, interrupted runs, --help
# and make's own answers.  Each check failed before its fix.
: "${BIN:=bin}"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
pass() { echo "PASS $*"; }
fail() { echo "FAIL $*"; }
# bad NAME REGEX PROGRAM ARGS...: exit 2, the message, no temporary left
bad() {
    name=$1 pattern=$2 prog=$3; shift 3
    "$BIN/$prog" "$@" >"$dir/stdout" 2>"$dir/stderr"
    rc=$?
    left=$(find "$dir" -name '*.tmp.*')
    if [ "$rc" -eq 2 ] && grep -Eq -- "$pattern" "$dir/stderr" && [ -z "$left" ]; then
        pass "$name"
    else
        fail "$name: status $rc, left '$left', stderr: $(cat "$dir/stderr")"
    fi
}
"$BIN/perturb-elliptic" -o "$dir/h.dat" params/fig02-03.par t_end=1000 dt_out=0.05
cp "$dir/h.dat" "$dir/h.orig"
printf 'm = 1\nse = 0.9\ns0 = 0.90001\nvt0 = 0.1\nomega_from = fem\nt_end = 1\n' > "$dir/case.par"
cp "$dir/case.par" "$dir/case.orig"

# 2. An output that is an input, however spelt, is refused before any work.
bad "stft -o its input" "h.dat: is the input .*h.dat" stft -o "$dir/h.dat" in="$dir/h.dat"
bad "sigma-match -o its input, spelt another way" "is the input" sigma-match -o "$dir/./h.dat" params/fig02-03.par in="$dir/h.dat"
ln -s "$dir/h.dat" "$dir/link.dat"
bad "stft -o a link to its input" "is the input" stft -o "$dir/link.dat" in="$dir/h.dat"
bad "galerkin-integrate -o its parameter file" "case.par: is the input .*case.par" galerkin-integrate -o "$dir/case.par" "$dir/case.par"
bad "perturb-elliptic -o its parameter file" "case.par: is the input" perturb-elliptic -o "$dir/case.par" "$dir/case.par" sigma=-0.001
bad "fem-frequencies -o its parameter file" "case.par: is the input" fem-frequencies -o "$dir/case.par" "$dir/case.par"
cmp -s "$dir/h.dat" "$dir/h.orig" && cmp -s "$dir/case.par" "$dir/case.orig" &&
    pass "the inputs are intact after those refusals" || fail "an input was changed"

# 3. Devices and links are written through, never replaced; -o - is stdout.
"$BIN/fem-frequencies" -q -o /dev/null "$dir/case.par" &&
    [ -c /dev/null ] && pass "-o /dev/null writes through (still a device)" ||
    fail "-o /dev/null: $(ls -l /dev/null)"
out=$("$BIN/fem-frequencies" -q -o /dev/stdout "$dir/case.par" | grep -c '^# fem-frequencies')
[ "$out" = 1 ] && pass "-o /dev/stdout prints the data" || fail "-o /dev/stdout printed $out headers"
out=$("$BIN/fem-frequencies" -q -o - "$dir/case.par" | grep -c '^# fem-frequencies')
[ "$out" = 1 ] && pass "-o - is standard output" || fail "-o - printed $out headers"
mkdir "$dir/elsewhere"; : > "$dir/elsewhere/target.dat"; ln -s "$dir/elsewhere/target.dat" "$dir/out-link.dat"
"$BIN/fem-frequencies" -q -o "$dir/out-link.dat" "$dir/case.par" &&
    [ -L "$dir/out-link.dat" ] && grep -q '^# fem-frequencies' "$dir/elsewhere/target.dat" &&
    pass "-o a link writes its target and keeps the link" || fail "-o a link: $(ls -l "$dir"/out-link.dat)"

# 4. Row counts that overflow or would fill the disk: exit 2 before work.
bad "galerkin-integrate dt_out = 1e-19" "key 'dt_out' = '1e-19': t_end / dt_out gives 1e\+19 rows, more than max_rows" \
    galerkin-integrate -o "$dir/o" "$dir/case.par" dt_out=1e-19
bad "perturb-elliptic dt_out = 1e-300" "key 'dt_out' = '1e-300': .*more than max_rows" \
    perturb-elliptic -o "$dir/o" params/fig02-03.par dt_out=1e-300
bad "galerkin-integrate dt_out = 1e-12 (1e12 rows)" "more than max_rows = 10000000" \
    galerkin-integrate -o "$dir/o" "$dir/case.par" dt_out=1e-12
"$BIN/galerkin-integrate" -q -o "$dir/o" "$dir/case.par" dt_out=0.1 max_rows=11 &&
    pass "max_rows raises or lowers the limit (11 rows allowed)" || fail "max_rows = 11 refused 11 rows"
bad "perturb-elliptic sweep over max_rows" "key 'sweep_points' = .*more than max_rows" \
    perturb-elliptic -o "$dir/o" params/pm1-sigma-beam.par max_rows=100

# 5. Duplicate column names.
printf 't tip tip\n0 1 2\n0.1 2 3\n' > "$dir/dup.dat"
bad "stft: a column named twice" "dup.dat:1: column 'tip' is named twice" stft -o "$dir/o" in="$dir/dup.dat"
bad "sigma-match: a column named twice" "dup.dat:1: column 'tip' is named twice" sigma-match -o "$dir/o" params/fig02-03.par in="$dir/dup.dat"

# 6. A missing row is named where it is missing.
awk '!/^#/ && ++n == 1001 { next } { print }' "$dir/h.dat" > "$dir/gap.dat"
bad "a missing data row is named at its place" "gap.dat: data row 1000: t = 50 where .* puts 49.95" \
    stft -o "$dir/o" in="$dir/gap.dat"

# 7. sigma-match writes periods, none of them zero.
"$BIN/sigma-match" -o "$dir/m.dat" params/fig02-03.par in="$dir/h.dat"
zeros=$(awk '/^beat /{ p = 1; for (i = 1; i <= NF; i++) if ($i == "period") c = i; next } p && $c <= 0' "$dir/m.dat" | wc -l)
rows=$(awk '/^beat /{ p = 1; next } p' "$dir/m.dat" | wc -l)
[ "$zeros" -eq 0 ] && [ "$rows" -ge 2 ] && pass "sigma-match: $rows periods, none zero" || fail "sigma-match periods: $zeros of $rows not positive"

# 8. A UTF-8 byte-order mark is accepted in parameter and data files.
printf '\357\273\277m = 1\nse = 0.5\n' > "$dir/bom.par"
"$BIN/fem-frequencies" -q -o "$dir/o" "$dir/bom.par" && pass "a byte-order mark in a parameter file" || fail "BOM in a parameter file"
printf '\357\273\277' | cat - "$dir/h.dat" > "$dir/bom.dat"
"$BIN/stft" -q -o "$dir/o" in="$dir/bom.dat" && pass "a byte-order mark in a data file" || fail "BOM in a data file"

# 9. Ranges are what the programs honour, and the key at fault is named.
bad "atol = 1e-300 (CVODE's weights overflow)" "key 'atol' = '1e-300': out of range" galerkin-integrate -o "$dir/o" "$dir/case.par" atol=1e-300
bad "m = 1e300 in fem-frequencies" "key 'm' = '1e300': out of range" fem-frequencies -o "$dir/o" m=1e300 se=0.5
bad "m = 1e300 in perturb-elliptic names m" "key 'm' = '1e300': out of range" perturb-elliptic -o "$dir/o" params/fig02-03.par m=1e300
bad "elements = 2000" "key 'elements' = '2000': out of range" fem-frequencies -o "$dir/o" m=1 se=0.5 elements=2000

# 10. -o a directory: refused before any work.
start=$(date +%s)
bad "-o an existing directory" "elsewhere: is a directory" galerkin-integrate -o "$dir/elsewhere" "$dir/case.par" t_end=1e4 dt_out=0.1
[ $(( $(date +%s) - start )) -lt 5 ] && pass "-o a directory fails at once, not after the run" || fail "-o a directory took $(( $(date +%s) - start )) s"

# 11. Another program's key in a shared file is not checked here.
printf 'm = 1\nse = 0.5\nsegment = 4\n' > "$dir/shared.par"
"$BIN/fem-frequencies" -q -o "$dir/o" "$dir/shared.par" && pass "an unused key with a value only stft would refuse" || fail "an unused key in a file was checked"

# 12. One number rule: decimal for every key; dt_out > t_end refused by both.
bad "a hexadecimal real" "key 'sigma' = '0x1p-10': not a decimal number" perturb-elliptic -o "$dir/o" params/fig02-03.par sigma=0x1p-10
bad "a hexadecimal integer" "key 'elements' = '0x14': not a decimal number" fem-frequencies -o "$dir/o" m=1 se=0.5 elements=0x14
bad "perturb-elliptic: dt_out > t_end" "key 'dt_out' = '20': longer than t_end" perturb-elliptic -o "$dir/o" params/fig02-03.par t_end=10 dt_out=20

# 13. SIGQUIT leaves no temporary; paths with blanks; --help.
"$BIN/galerkin-integrate" -q -o "$dir/quit.dat" model=nm modes=8 m=1 se=0.9 s0=0.90001 vt0=0.1 omega=3.5 t_end=1e6 dt_out=0.01 max_rows=1000000000 &
pid=$!; sleep 1; kill -QUIT $pid; wait $pid; rc=$?
[ $rc -eq 131 ] && [ -z "$(find "$dir" -name 'quit.dat*')" ] && pass "SIGQUIT: status 131, no file left" || fail "SIGQUIT: status $rc, left $(ls "$dir" | grep quit)"
cp "$dir/h.dat" "$dir/with blank.dat"
"$BIN/stft" -q -o "$dir/o" "in=$dir/with blank.dat" && pass "in= takes a path with a blank" || fail "in= with a blank"
"$BIN/galerkin-integrate" --help > "$dir/help"
grep -q 'model .*nm1|nm|lagrangian' "$dir/help" && grep -q 'method .*rk8pd|adams|bdf' "$dir/help" && grep -q -- '-o -' "$dir/help" &&
    pass "--help lists the word choices of each key and -o -" || fail "--help: $(grep -E 'model|method|-o' "$dir/help")"

# 14, 15. make: an up-to-date tree has nothing to do; table1 has a rule.
san=; case "$BIN" in *sanitize*) san=SANITIZE=1;; esac
make -q all $san; rc=$?
[ $rc -eq 0 ] && pass "make -q all answers 0 on built programs" || fail "make -q all answered $rc"
n=$(make -n all $san | grep -vc "Nothing to be done")
[ "$n" -eq 0 ] && pass "make -n all lists nothing to do" || fail "make -n all lists $n commands"
make -n table1 >/dev/null 2>&1 && pass "make table1 has a rule" || fail "make table1: no rule"
make -n clean | grep -q 'data/\*\.tmp\.\*' && pass "make clean removes data/*.tmp.*" || fail "make clean leaves data/*.tmp.*"
