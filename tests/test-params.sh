#!/bin/sh
# Parameter files and the command line (solvers/core/params.c,
# vocabulary.c), and every program's own checks of its keys: exit status 2,
# a message naming file, line or key and the reason, and no output file
# (nor a temporary one) left behind; what must be accepted (a byte-order
# mark, another program's key in a shared file); one number rule; --help.
. tests/lib.sh

# expect NAME REGEX PROGRAM ARGS...: PROGRAM -o $dir/out ARGS... refuses.
expect() {
    name=$1 pattern=$2 prog=$3; shift 3
    refuses "$name" "$pattern" "$prog" -o "$dir/out" "$@"
    rm -f "$dir/out"*
}
par() { printf '%s\n' "$@" > "$dir/case.par"; }

F=fem-frequencies
par 'm = 1' 'se = 0.5'
expect "missing file is named" "nosuch.par: cannot open" $F "$dir/nosuch.par"
mkdir -p "$dir/adir.par"
expect "unreadable file (a directory) is named" "adir.par: not a regular file: a directory" $F "$dir/adir.par"
rmdir "$dir/adir.par"
expect "unknown option" "unknown option '-x'" $F -x "$dir/case.par"
expect "unknown key on the command line" "argument 1: key 'mass': unknown key" $F "$dir/case.par" mass=2
expect "vocabulary key the program does not use" "key 'sigma': not used by fem-frequencies" $F "$dir/case.par" sigma=0
expect "second positional argument" "unexpected argument" $F "$dir/case.par" other.par
par 'm = 1'
expect "missing required key" "required key 'se'.*missing" $F "$dir/case.par"
par 'm = 1' 'se = 0.5' 'colour = red'
expect "unknown key in a file names file and line" "case.par:3: key 'colour': unknown key" $F "$dir/case.par"
par 'm = 1' 'se = 0.5' 'm = 2'
expect "duplicate key names both lines" "case.par:3: key 'm': given twice \(first at line 1\)" $F "$dir/case.par"
expect "a key given twice on the command line names both arguments" "argument 2: key 'm': given twice \(first at argument 1\)" $F m=1 m=2 se=0.5
par 'm = 1' 'se'
expect "line without '='" "case.par:2: expected 'key = value'" $F "$dir/case.par"
par 'M = 1' 'se = 0.5'
expect "malformed key" "case.par:1: 'M' is not a valid key" $F "$dir/case.par"
for bad in '1e' 'nan' 'inf' '' '0.5x' '1e400' '1e-400' '0x'; do
    par "m = $bad" 'se = 0.5'
    case "$bad" in
        1e|0.5x) why="trailing characters";; 0x) why="not a decimal number";; nan|inf) why="not a finite number";;
        '') why="empty value";; 1e400) why="overflows";; 1e-400) why="underflows";;
    esac
    expect "malformed number '$bad'" "case.par:1: key 'm' = '$bad': $why" $F "$dir/case.par"
done
par 'm = 1' 'se = 0.5'
expect "negative mass" "key 'm' = '-1': out of range \[0," $F "$dir/case.par" m=-1
expect "s_e beyond the free end" "argument 1: key 'se' = '1.5': out of range \[0, 1\]" $F "$dir/case.par" se=1.5
expect "s_e before the clamp" "key 'se' = '-0.1': out of range" $F "$dir/case.par" se=-0.1
expect "fractional element count" "key 'elements' = '2.5': not a whole number" $F "$dir/case.par" elements=2.5
expect "zero elements" "key 'elements' = '0': out of range" $F "$dir/case.par" elements=0
expect "too many frequencies" "key 'frequencies' = '41': out of range" $F "$dir/case.par" frequencies=41
expect "fewer modes than frequencies" "key 'modes' = '2': .*at least as many modes" $F "$dir/case.par" modes=2
expect "too few elements for the frequencies" "key 'elements' = '1': .*fewer unknowns" $F "$dir/case.par" elements=1 frequencies=4
expect "unwritable output directory" "cannot take a file" $F "$dir/case.par" -o "$dir/no/such/dir/out"

P=perturb-elliptic
par 'm = 1' 'se = 0.5' 'sigma = -0.0002'
expect "perturb: both initial-value pairs" "give either p10, p20 or s0, vt0, not both" $P "$dir/case.par" p10=1e-5 p20=0.05 s0=0.5
expect "perturb: half a pair" "required key 'vt0' is missing" $P "$dir/case.par" s0=0.50001
expect "perturb: no initial values" "required key 'p10' is missing" $P "$dir/case.par"
expect "perturb: far from 1:2 resonance" "key 'sigma' = '2': .*too far from 1:2" $P "$dir/case.par" p10=1e-5 p20=0.05 sigma=2
expect "perturb: nu1 <= 0 (sigma < -2 omega1)" "key 'sigma' = '-6': .*too far from 1:2" $P "$dir/case.par" p10=1e-5 p20=0.05 sigma=-6
expect "perturb: m = 0" "key 'sigma' = .*m = 0: the beam does not feel the mass" $P "$dir/case.par" p10=1e-5 p20=0.05 m=0
expect "perturb: mass at the clamp" "s_e = 0: the mass sits at the clamp" $P "$dir/case.par" p10=1e-5 p20=0.05 se=0
expect "perturb: no motion" "p10 = p20 = 0: no motion" $P "$dir/case.par" p10=0 p20=0
expect "perturb: unknown run" "key 'run' = 'all': must be one of summary|history|sweep" $P "$dir/case.par" run=all
expect "perturb: unknown phases" "key 'phases' = 'paper': must be one of exact|eq41" $P "$dir/case.par" phases=paper
expect "perturb: sweep without its variable" "run = sweep needs 'sweep'" $P "$dir/case.par" p10=1e-5 p20=0.05 run=sweep m_list=1
expect "perturb: se sweep off the beam" "key 'sweep_max' = '1.2': s_e must stay on the beam" $P "$dir/case.par" p10=1e-5 p20=0.05 run=sweep sweep=se m_list=1 sweep_min=0.1 sweep_max=1.2
expect "perturb: sweep reaching invalid sigma" "key 'm_list' = '1': at m = 1, sigma = 3: .*too far" $P "$dir/case.par" p10=1e-5 p20=0.05 run=sweep sweep=sigma m_list=1 sweep_min=-0.1 sweep_max=3 sweep_points=2
expect "perturb: empty mass list" "key 'm_list' = '': empty value|key 'm_list' = '': empty list" $P "$dir/case.par" p10=1e-5 p20=0.05 run=sweep sweep=sigma m_list= sweep_min=0 sweep_max=0.1
expect "perturb: negative mass in the list" "key 'm_list' = '1, -1': out of range" $P "$dir/case.par" p10=1e-5 p20=0.05 run=sweep sweep=sigma "m_list=1, -1" sweep_min=0 sweep_max=0.1
expect "perturb: geometric sweep across zero" "key 'sweep_spacing' = 'geometric': geometric needs sweep_min and sweep_max nonzero and of one sign" $P "$dir/case.par" p10=1e-5 p20=0.05 run=sweep sweep=sigma m_list=1 sweep_min=-0.1 sweep_max=0.1 sweep_spacing=geometric
expect "perturb: geometric sweep from zero" "key 'sweep_spacing' = 'geometric': geometric needs" $P "$dir/case.par" p10=1e-5 p20=0.05 run=sweep sweep=sigma m_list=1 sweep_min=-0.1 sweep_max=0 sweep_spacing=geometric
# A refused sweep writes nothing, not even its header, to standard output.
out=$("$BIN/$P" -q -o - "$dir/case.par" p10=1e-5 p20=0.05 run=sweep sweep=sigma m_list=1 sweep_min=-0.1 sweep_max=0.1 sweep_spacing=geometric 2>/dev/null)
[ $? -ne 0 ] && [ -z "$out" ] && pass "perturb: a refused sweep writes nothing to -o -" || fail "perturb: a refused sweep wrote: $(printf '%s' "$out" | head -n 2)"
# A geometric sweep: its ends exactly as given, and each value the same
# ratio to the one before, to a few ulps (the ratio is one pow of the
# ends' ratio: an error of about an ulp of it a step).
"$BIN/$P" -q -o "$dir/geo.dat" "$dir/case.par" p10=1e-5 p20=0.05 run=sweep sweep=sigma m_list=1 sweep_min=-0.1 sweep_max=-1e-5 sweep_points=9 sweep_spacing=geometric &&
    "$BIN/datum" "$dir/geo.dat" sigma 1 | grep -qx -- '-0.10000000000000001' && "$BIN/datum" "$dir/geo.dat" sigma 9 | grep -qx -- '-1.0000000000000001e-05' &&
    awk '!/^#/ && $3 + 0 == $3 && NF { if (prev) { r = $3 / prev; if (!first) first = r; d = r / first - 1; if (d * d > (8 * 2^-52)^2) bad++ } prev = $3; n++ }
         END { exit !(n == 9 && !bad && first > 0.3161 && first < 0.3163) }' "$dir/geo.dat" &&
    pass "perturb: a geometric sweep, exact at its ends, one ratio between its values" ||
    fail "perturb: geometric sweep: $(grep -v '^#' "$dir/geo.dat" | awk '{ print $3 }' | paste -sd ' ')"
expect "perturb: non-positive dt_out" "key 'dt_out' = '0': out of range \(0," $P "$dir/case.par" p10=1e-5 p20=0.05 run=history dt_out=0

G=galerkin-integrate
par 'm = 1' 'se = 0.9' 's0 = 0.90001' 'vt0 = 0.1' 'omega_from = fem' 't_end = 1'
expect "galerkin: unknown model" "key 'model' = 'nm4': must be one of nm1\|nm\|lagrangian" $G "$dir/case.par" model=nm4
expect "galerkin: zero modes" "key 'modes' = '0': out of range \[1, 40\]" $G "$dir/case.par" modes=0
expect "galerkin: too many modes" "key 'modes' = '41': out of range" $G "$dir/case.par" modes=41
expect "galerkin: zero rtol" "key 'rtol' = '0': out of range" $G "$dir/case.par" rtol=0
expect "galerkin: negative atol" "key 'atol' = '-1e-12': out of range" $G "$dir/case.par" atol=-1e-12
expect "galerkin: s0 beyond the free end" "key 's0' = '1.2': out of range" $G "$dir/case.par" s0=1.2
expect "galerkin: s0 at the tip" "key 's0' = '1': the mass must start strictly inside" $G "$dir/case.par" s0=1
expect "galerkin: se at the clamp" "key 'se' = '0': the mass must rest strictly inside" $G "$dir/case.par" se=0
expect "galerkin: omega and omega_from" "give omega or omega_from, not both" $G "$dir/case.par" omega=3
expect "galerkin: dt_out beyond t_end" "key 'dt_out' = '2': longer than t_end" $G "$dir/case.par" dt_out=2
expect "galerkin: correction of eq. (9)" "key 'correction' = 'static': eq. \(9\) has one mode and no correction" $G "$dir/case.par" model=nm1 correction=static
expect "galerkin: correction with the plain Galerkin omega" "key 'correction' = 'static': omega_from = galerkin is the plain modes" $G "$dir/case.par" correction=static omega_from=galerkin
expect "galerkin: correction beyond the basis" "key 'modes' = '40': the correction is one more basis function: at most 39" $G "$dir/case.par" correction=static modes=40
expect "galerkin: unknown correction" "key 'correction' = 'dynamic': must be one of none\|static" $G "$dir/case.par" correction=dynamic
expect "galerkin: unknown method" "key 'method' = 'rk4': must be one of rk8pd\|adams\|bdf" $G "$dir/case.par" method=rk4
expect "galerkin: a column the model lacks" "key 'columns' = 's alpha5': no column 'alpha5' among this model's columns: t s sdot alpha1 alpha2 alpha3 alpha4 " $G "$dir/case.par" "columns=s alpha5"
expect "galerkin: a column named twice" "key 'columns' = 'tip s tip': column 'tip' named twice" $G "$dir/case.par" "columns=tip s tip"
expect "galerkin: t among the columns" "column 't' named twice \(t is always written\)" $G "$dir/case.par" "columns=t s"
par 'm = 1' 'se = 0.9' 's0 = 0.90001' 'vt0 = 0.1' 't_end = 1'
expect "galerkin: missing omega names the parameter file" "case.par: required key 'omega' is missing \(or omega_from" $G "$dir/case.par"
# Failures of the computation itself: exit status 1, a message, no file.
expect_runtime() {
    name=$1 pattern=$2; shift 2
    "$BIN/$G" -q -o "$dir/out" "$@" >"$dir/stdout" 2>"$dir/stderr"
    rc=$?
    left=$(ls "$dir" | grep '^out')
    if [ "$rc" -eq 1 ] && grep -Eq -- "$pattern" "$dir/stderr" && [ -z "$left" ]; then
        echo "PASS $name"
    else
        echo "FAIL $name: status $rc, files left: '${left}'"; sed 's/^/     /' "$dir/stderr"
    fi
    rm -f "$dir/out"*
}
expect_runtime "galerkin: the mass leaves the beam" "the mass left the beam \(s = 1(\.[0-9]*)?\) at t = " model=nm m=1 se=0.95 s0=0.999 vt0=0.3 omega=1 t_end=50
expect_runtime "galerkin: singular accelerations" "became singular .*reduce vt0" model=nm m=1 se=0.95 s0=0.999 vt0=0.9 omega=1 t_end=50
expect_runtime "galerkin: too much work (rk8pd)" "rk8pd stopped at t = .*more than max_steps steps .*raise max_steps" model=nm m=1 se=0.5 s0=0.5 vt0=0.1 omega=5 t_end=10 dt_out=10 max_steps=10
expect_runtime "galerkin: too much work (CVODE)" "CV_TOO_MUCH_WORK: more than max_steps steps .*raise max_steps" model=nm m=1 se=0.5 s0=0.5 vt0=0.1 omega=5 t_end=10 dt_out=10 max_steps=10 method=adams

# Data files for stft and sigma-match.
S=stft M=sigma-match
printf '# ok\nt tip\n' > "$dir/empty.dat"
printf 't tip\n0 1\n' > "$dir/one.dat"
printf 't tip\n0 1\n0.1 2\n0.25 3\n0.3 4\n' > "$dir/uneven.dat"
printf 't tip\n0 1\n0.1 nan\n' > "$dir/nan.dat"
printf 't tip\n0 1\n0.1 2 3\n' > "$dir/wide.dat"
printf 't tip\n0 1\n0.1\n' > "$dir/narrow.dat"
printf 't tip\n0 1\n0.1 x2\n' > "$dir/text.dat"
printf 'no column line, just a comment?\n' > "$dir/nocols.dat"
awk 'BEGIN { print "t tip"; for (i = 0; i < 100; i++) printf "%.17g %.17g\n", 0.1 * i, sin(i) }' > "$dir/short.dat"
expect "stft: missing input" "nosuch.dat: cannot open" $S in="$dir/nosuch.dat"
expect "stft: unreadable input (a directory)" "not a regular file: a directory" $S in="$dir"
expect "stft: no data rows" "empty.dat: no data rows" $S in="$dir/empty.dat"
expect "stft: a single row" "one.dat: a single row is not a time series" $S in="$dir/one.dat"
expect "stft: non-uniform time step" "uneven.dat: data row 3: t = 0.25 where the time step 0.1.* puts 0.2" $S in="$dir/uneven.dat" segment=8
expect "stft: NaN in the data" "nan.dat:3: column 'tip': nan in the data" $S in="$dir/nan.dat"
expect "stft: row too long" "wide.dat:3: more values than the 2 columns" $S in="$dir/wide.dat"
expect "stft: row too short" "narrow.dat:3: 1 values where the column line names 2" $S in="$dir/narrow.dat"
expect "stft: not a number" "text.dat:3: column 'tip': 'x2' is not a number" $S in="$dir/text.dat"
expect "stft: unknown column" "no column 'mass' \(the columns are: t, tip\)" $S in="$dir/short.dat" column=mass
expect "stft: segment longer than the series" "key 'segment' = '256': longer than the series \(100 points" $S in="$dir/short.dat"
expect "stft: window longer than the series" "key 'segments' = '16': a window of 16 segments is 512 points" $S in="$dir/short.dat" segment=32 mode=spectrogram
expect "stft: overlap as long as the segment" "key 'overlap' = '32': must be less than the segment" $S in="$dir/short.dat" segment=32 overlap=32
expect "stft: unknown mode" "key 'mode' = 'wavelet': must be one of psd\|spectrogram" $S in="$dir/short.dat" mode=wavelet
expect "sigma-match: too few beats" "short.dat: .*hardly crosses zero|short.dat: .*complete beat" $M in="$dir/short.dat" m=1 se=0.5 s0=0.50001 vt0=0.1
expect "sigma-match: NaN in the data" "nan.dat:3: column 'tip': nan in the data" $M in="$dir/nan.dat" m=1 se=0.5 s0=0.50001 vt0=0.1
expect "sigma-match: analysis does not apply" "does not apply: m = 0" $M in="$dir/short.dat" m=0 se=0.5 s0=0.50001 vt0=0.1
expect "sigma-match: unknown branch" "key 'branch' = 'left': must be one of" $M in="$dir/short.dat" m=1 se=0.5 s0=0.50001 vt0=0.1 branch=left

# A good run writes exactly the file, with no temporary left beside it.
"$BIN/$F" -o "$dir/good.dat" "$dir/case.par" 2>/dev/null
if [ -s "$dir/good.dat" ] && [ "$(ls "$dir" | grep -c 'good.dat')" -eq 1 ]; then
    echo "PASS a good run leaves exactly its output file"
else
    echo "FAIL a good run leaves exactly its output file: $(ls "$dir")"
fi
# --help is a success and lists every parameter the program takes.
if "$BIN/$F" --help | grep -q 'elements' && "$BIN/$F" --help >/dev/null; then
    echo "PASS --help lists the parameters and exits 0"
else
    echo "FAIL --help"
fi
# Messages name the input at fault (issue 21, item 8): values so large
# that their power overflows name the input file and column.
awk 'BEGIN { print "t x"; for (i = 0; i < 64; i++) print i * 0.1, (i == 3 ? 1e200 : 1) }' > "$dir/huge.dat"
expect "stft: values whose power overflows name the input and column" "column 'x' of .*huge.dat holds 1e\+200" $S in="$dir/huge.dat" column=x mode=psd segment=8

# Shared with the other checks below: a case for galerkin-integrate.
printf 'm = 1\nse = 0.9\ns0 = 0.90001\nvt0 = 0.1\nomega_from = fem\nt_end = 1\n' > "$dir/hcase.par"
# A UTF-8 byte-order mark is accepted in a parameter file.
printf '\357\273\277m = 1\nse = 0.5\n' > "$dir/bom.par"
"$BIN/fem-frequencies" -q -o "$dir/o" "$dir/bom.par" && pass "a byte-order mark in a parameter file" || fail "BOM in a parameter file"
# Ranges are what the programs honour, and the key at fault is named.
refuses "atol = 1e-300 (CVODE's weights overflow)" "key 'atol' = '1e-300': out of range" galerkin-integrate -o "$dir/o" "$dir/hcase.par" atol=1e-300
refuses "m = 1e300 in fem-frequencies" "key 'm' = '1e300': out of range" fem-frequencies -o "$dir/o" m=1e300 se=0.5
refuses "m = 1e300 in perturb-elliptic names m" "key 'm' = '1e300': out of range" perturb-elliptic -o "$dir/o" "$NM1_BEAM" m=1e300
refuses "elements = 2000" "key 'elements' = '2000': out of range" fem-frequencies -o "$dir/o" m=1 se=0.5 elements=2000

# Another program's key in a shared file is not checked here.
printf 'm = 1\nse = 0.5\nsegment = 4\n' > "$dir/shared.par"
"$BIN/fem-frequencies" -q -o "$dir/o" "$dir/shared.par" && pass "an unused key with a value only stft would refuse" || fail "an unused key in a file was checked"

# One number rule: decimal for every key; dt_out > t_end refused by both.
refuses "a hexadecimal real" "key 'sigma' = '0x1p-10': not a decimal number" perturb-elliptic -o "$dir/o" "$NM1_BEAM" sigma=0x1p-10
refuses "a hexadecimal integer" "key 'elements' = '0x14': not a decimal number" fem-frequencies -o "$dir/o" m=1 se=0.5 elements=0x14
refuses "perturb-elliptic: dt_out > t_end" "key 'dt_out' = '20': longer than t_end" perturb-elliptic -o "$dir/o" "$NM1_BEAM" t_end=10 dt_out=20

# The run's natural detuning, omega - 2 omega_1 with eq. (10)'s omega_1:
# zero where omega is derived from that omega_1 (to a few ulps of omega),
# and for a given omega the difference from fem-frequencies' omega_1 of
# the same eq. (10), another program's value of it, to the same.
printf 'm = 1\nse = 0.9\ns0 = 0.90001\nvt0 = 0.1\nt_end = 0.1\n' > "$dir/free-omega.par"
"$BIN/galerkin-integrate" -q -o "$dir/own.dat" "$dir/free-omega.par" omega_from=onemode &&
"$BIN/galerkin-integrate" -q -o "$dir/given.dat" "$dir/free-omega.par" omega=3.5 &&
"$BIN/fem-frequencies" -q -o "$dir/w1.dat" m=1 se=0.9 &&
awk -v own="$("$BIN/datum" "$dir/own.dat" '#natural_detuning')" -v given="$("$BIN/datum" "$dir/given.dat" '#natural_detuning')" \
    -v w1="$("$BIN/datum" "$dir/w1.dat" '#omega1_onemode')" \
    'BEGIN { ulps = 8 * 3.5 * 2^-52; d = given - (3.5 - 2 * w1); exit !(own * own <= ulps * ulps && d * d <= ulps * ulps) }' &&
    pass "galerkin-integrate's natural detuning: 0 at omega_from = onemode, omega - 2 x fem-frequencies' one-mode omega_1 at a given omega" ||
    fail "galerkin-integrate's natural detuning: $(grep natural_detuning "$dir/own.dat" "$dir/given.dat")"

# --help lists the word choices of each key and -o -.
"$BIN/galerkin-integrate" --help > "$dir/help"
grep -q 'model .*nm1|nm|lagrangian' "$dir/help" && grep -q 'method .*rk8pd|adams|bdf' "$dir/help" && grep -q -- '-o -' "$dir/help" &&
    pass "--help lists the word choices of each key and -o -" || fail "--help: $(grep -E 'model|method|-o' "$dir/help")"


# Derived values are checked as they take effect, and the output's place
# before any work (issue 32, item 8): the effective tolerance of every
# program that scales one, and -o on every program.
G=galerkin-integrate
expect "rtol x tolerance_scale above rtol's range" "rtol x tolerance_scale = 100: out of range" \
    $G "$NM1_BEAM" rtol=0.1 tolerance_scale=1000
expect "rtol x tolerance_scale below rtol's range" "rtol x tolerance_scale = 1e-16: out of range" \
    $G "$NM1_BEAM" rtol=1e-10 tolerance_scale=1e-6
expect "atol x tolerance_scale above atol's range" "atol x tolerance_scale = 1000: out of range" \
    $G "$NM1_BEAM" atol=1 tolerance_scale=1000
for p in fem-frequencies perturb-elliptic galerkin-integrate stft sigma-match envelope atlas-plan atlas-point atlas-collect; do
    "$BIN/$p" -o '' "$NM1_BEAM" > "$dir/stdout" 2> "$dir/stderr"; rc=$?
    [ $rc -eq 2 ] && grep -q 'option -o needs a file name' "$dir/stderr" && pass "$p -o '': refused before any work" ||
        fail "$p -o '': status $rc: $(cat "$dir/stderr")"
    # atlas-plan makes its output's directory, as it makes its points'.
    [ $p = atlas-plan ] && continue
    "$BIN/$p" -o "$dir/none/x.dat" "$NM1_BEAM" > "$dir/stdout" 2> "$dir/stderr"; rc=$?
    [ $rc -eq 2 ] && grep -q 'cannot take a file' "$dir/stderr" && pass "$p -o in a missing directory: refused before any work" ||
        fail "$p -o in a missing directory: status $rc: $(cat "$dir/stderr")"
done
