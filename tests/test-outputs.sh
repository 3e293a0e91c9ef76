#!/bin/sh
# What the programs' outputs may be: an output never replaces an input,
# however spelt; devices and links are written through, never replaced;
# a directory, or a row count that overflows or would fill the disk, is
# refused before any work; a signal leaves no file; paths may hold blanks.
. tests/lib.sh
"$BIN/perturb-elliptic" -o "$dir/h.dat" "$NM1_BEAM" t_end=1000 dt_out=0.05
cp "$dir/h.dat" "$dir/h.orig"
printf 'm = 1\nse = 0.9\ns0 = 0.90001\nvt0 = 0.1\nomega_from = fem\nt_end = 1\n' > "$dir/case.par"
cp "$dir/case.par" "$dir/case.orig"


# An output that is an input, however spelt, is refused before any work.
refuses "stft -o its input" "h.dat: is the input .*h.dat" stft -o "$dir/h.dat" in="$dir/h.dat"
refuses "sigma-match -o its input, spelt another way" "is the input" sigma-match -o "$dir/./h.dat" "$NM1_BEAM" in="$dir/h.dat"
ln -s "$dir/h.dat" "$dir/link.dat"
refuses "stft -o a link to its input" "is the input" stft -o "$dir/link.dat" in="$dir/h.dat"
refuses "galerkin-integrate -o its parameter file" "case.par: is the input .*case.par" galerkin-integrate -o "$dir/case.par" "$dir/case.par"
refuses "perturb-elliptic -o its parameter file" "case.par: is the input" perturb-elliptic -o "$dir/case.par" "$dir/case.par" sigma=-0.001
refuses "fem-frequencies -o its parameter file" "case.par: is the input" fem-frequencies -o "$dir/case.par" "$dir/case.par"
cmp -s "$dir/h.dat" "$dir/h.orig" && cmp -s "$dir/case.par" "$dir/case.orig" &&
    pass "the inputs are intact after those refusals" || fail "an input was changed"

# Devices and links are written through, never replaced; -o - is stdout.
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

# Row counts that overflow or would fill the disk: exit 2 before work.
refuses "galerkin-integrate dt_out = 1e-19" "key 'dt_out' = '1e-19': t_end / dt_out gives 1e\+19 rows, more than max_rows" \
    galerkin-integrate -o "$dir/o" "$dir/case.par" dt_out=1e-19
refuses "perturb-elliptic dt_out = 1e-300" "key 'dt_out' = '1e-300': .*more than max_rows" \
    perturb-elliptic -o "$dir/o" "$NM1_BEAM" dt_out=1e-300
refuses "galerkin-integrate dt_out = 1e-12 (1e12 rows)" "more than max_rows = 10000000" \
    galerkin-integrate -o "$dir/o" "$dir/case.par" dt_out=1e-12
"$BIN/galerkin-integrate" -q -o "$dir/o" "$dir/case.par" dt_out=0.1 max_rows=11 &&
    pass "max_rows raises or lowers the limit (11 rows allowed)" || fail "max_rows = 11 refused 11 rows"
refuses "perturb-elliptic sweep over max_rows" "key 'sweep_points' = .*more than max_rows" \
    perturb-elliptic -o "$dir/o" params/pm1-sigma-beam.par max_rows=100

# -o a directory: refused before any work.
start=$(date +%s)
refuses "-o an existing directory" "elsewhere: is a directory" galerkin-integrate -o "$dir/elsewhere" "$dir/case.par" t_end=1e4 dt_out=0.1
[ $(( $(date +%s) - start )) -lt 5 ] && pass "-o a directory fails at once, not after the run" || fail "-o a directory took $(( $(date +%s) - start )) s"

# SIGQUIT leaves no temporary; paths may hold blanks.
"$BIN/galerkin-integrate" -q -o "$dir/quit.dat" model=nm modes=8 m=1 se=0.9 s0=0.90001 vt0=0.1 omega=3.5 t_end=1e6 dt_out=0.01 max_rows=1000000000 &
pid=$!; sleep 1; kill -QUIT $pid; wait $pid; rc=$?
[ $rc -eq 131 ] && [ -z "$(find "$dir" -name 'quit.dat*')" ] && pass "SIGQUIT: status 131, no file left" || fail "SIGQUIT: status $rc, left $(ls "$dir" | grep quit)"
cp "$dir/h.dat" "$dir/with blank.dat"
"$BIN/stft" -q -o "$dir/o" "in=$dir/with blank.dat" && pass "in= takes a path with a blank" || fail "in= with a blank"
