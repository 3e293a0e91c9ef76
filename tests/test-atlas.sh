#!/bin/sh
# The atlas programs (solvers/core/atlas.h): the grid's expansion into
# point files (names, values, spans against perturb-elliptic and
# fem-frequencies, untouched files on a rerun), bad grid keys (exit 2,
# naming file, line and key, nothing written), the point measurement on
# a closed-form beating signal, and the collector, which reports a
# missing point as a row instead of dropping it, and the refinement of a
# point that misses its certificate (data/certified.sh).
SUITE=atlas
. tests/lib.sh
BIN_ABS=$(cd "$BIN" && pwd)
cp params/pm1-sigma-beam.par params/pm1-se-mass.par "$dir/"
cat > "$dir/a.par" <<EOF2
families = $dir/pm1-sigma-beam.par, $dir/pm1-se-mass.par
models = nm1, nm-2
m_list = 0.4, 1.0
sigma_min = -0.05
sigma_max = 0.05
sigma_points = 3
se_min = 0.3
se_max = 0.6
se_points = 2
beat_periods = 6
t_max = 2000
EOF2
"$BIN/atlas-plan" -q -o "$dir/x/plan.dat" "$dir/a.par" 2>"$dir/err" || fail "plan: $(cat "$dir/err")"
n=$(grep -c '^ATLAS_POINTS += ' "$dir/x/points.mk")
files=$(find "$dir/x/points" -name '*.par' | wc -l)
[ "$n" = 20 ] && [ "$files" = 20 ] && grep -q '^# result points = 20$' "$dir/x/plan.dat" &&
    pass "2 families x 2 models x 2 masses x (3 sigma or 2 se) = 20 points, files and include lines" ||
    fail "expansion: $n include lines, $files files"
p="$dir/x/points/pm1-sigma-beam/nm1/m0.4_sigma-0.05.par"
q="$dir/x/points/pm1-se-mass/nm-2/m1_se0.6.par"
[ -f "$p" ] && [ -f "$q" ] && pass "point names FAMILY/MODEL/mM_XV" || fail "point names: $(ls "$dir/x/points"/*/*)"
val() { sed -n "s/^$2 = //p" "$1"; }
tau=$("$BIN/perturb-elliptic" -q m=0.4 se=0.5 sigma=-0.05 p10=1e-5 p20=0.05 | awk '$3 == "tau_b" { print $5 }')
w1=$("$BIN/fem-frequencies" -q m=0.4 se=0.5 | awk '$3 == "omega1_onemode" { print $5 }')
awk -v tau="$tau" -v w1="$w1" -v s0="$(val "$p" s0)" -v vt0="$(val "$p" vt0)" -v om="$(val "$p" omega)" \
    -v t="$(val "$p" t_end)" 'function near(x, y, tol) { return (x > y ? x - y : y - x) <= tol }
    BEGIN { e = 2.2e-16
    ok = s0 == 0.5 + 1e-5 && vt0 == 0.1 && near(om, 2 * w1 - 0.05, 8 * e * om) &&
         near(t, 6 * tau, 8 * e * t); exit !ok }' &&
    pass "NM1 point: s0 = se + p10, vt0 = 2 p20, omega = 2 omega_1(eq. 10) - 0.05 and t_end = 6 tau_b, to 8 eps" ||
    fail "NM1 point values: $(cat "$p")"
w1x=$("$BIN/fem-frequencies" -q m=1 se=0.6 frequencies=1 modes=1 | awk '!/^#/ && $1 == 1 { print $3 }')
awk -v w1="$w1x" -v om="$(val "$q" omega)" -v t="$(val "$q" t_end)" -v modes="$(val "$q" modes)" \
    'function near(x, y, tol) { return (x > y ? x - y : y - x) <= tol }
    BEGIN { ok = near(om, 2 * w1 - 0.0085, 8 * 2.2e-16 * om) && t <= 2000 && modes == 2; exit !ok }' &&
    pass "N-mode point: omega = 2 x the exact fundamental + sigma, modes = 2, t_end within t_max" ||
    fail "N-mode point: $(cat "$q")"
[ "$(val "$dir/x/curves/pm1-se-mass.par" m_list)" = "0.4, 1.0" ] && [ "$(val "$dir/x/curves/pm1-se-mass.par" sweep_min)" = 0.3 ] &&
    pass "curve file: the family's PM1 sweep over the atlas's range and masses" || fail "curves: $(cat "$dir/x/curves/pm1-se-mass.par")"
touch -d '2000-01-01' "$p" "$q"
"$BIN/atlas-plan" -q -o "$dir/x/plan.dat" "$dir/a.par"
[ -z "$(find "$p" "$q" -newermt '2001-01-01')" ] && pass "a rerun of the plan leaves unchanged point files untouched" ||
    fail "plan rerun rewrote unchanged point files"

# Bad grid keys: status 2, the place and the key named, no plan written.
bad() { # 'KEY = VALUE' replacing the key's line, appended last; the message;
         # where it is reported (by default the file's last line)
    sed "/^$(echo "$1" | cut -d' ' -f1) *=/d" "$dir/a.par" > "$dir/b.par"; echo "$1" >> "$dir/b.par"
    where=${3:-"b.par:$(wc -l < "$dir/b.par"): "}
    "$BIN/atlas-plan" -q -o "$dir/y/plan.dat" "$dir/b.par" 2>"$dir/err"; rc=$?
    if [ $rc -eq 2 ] && grep -q "$where.*$2" "$dir/err" && [ ! -e "$dir/y/plan.dat" ]; then
        pass "bad '$1' exits 2: $(cat "$dir/err" | cut -c1-110)"
    else fail "bad '$1': status $rc, $(cat "$dir/err")"; fi
}
bad "sigma_points = 0" "key 'sigma_points' = '0': out of range"
bad "sigma_points = 2.5" "key 'sigma_points' = '2.5': not a whole number"
bad "sigma_max = -0.06" "key 'sigma_max' = '-0.06': must exceed sigma_min"
bad "se_max = 1" "key 'se_max' = '1': the mass must be inside the beam"
bad "models = nm1, foo" "key 'models' = 'nm1, foo': 'foo': expected nm1"
bad "models = nm-0" "'nm-0': the modes after '-' must be 1 to 12"
bad "models = nm1, nm1" "model 'nm1' given twice"
bad "m_list = 0.4, 0.4" "'0.4, 0.4': 0.4 given twice"
bad "families = $dir/nosuch.par" "nosuch.par': cannot open" "b.par:[0-9]*: key 'families'"
bad "t_max = -1" "key 't_max' = '-1': out of range"
bad "sigma_step = 0.01" "key 'sigma_step': unknown key"
bad "m_list = 0.4, 1e300" "key 'm_list' = '0.4, 1e300': out of range"
bad "m_list = 0.4, 0.40000000000001" "0.40000000000001001 after 0.40000000000000002: the same value at the precision outputs name it"
bad "sigma_max = 1.7e308" "key 'sigma_max' = '1.7e308': sigma = .* is outside PM1's domain"
sed 's/^p20 .*/p20 = 0/' params/pm1-sigma-beam.par > "$dir/still.par"
bad "families = $dir/still.par" "key 'p20' = '0': must not be 0 in an atlas family" "still.par:[0-9]*: "
# Keys bounded together: a finite sigma_min and sigma_max whose range
# overflows (issue 21: GSL aborted with status 134).
sed '/^sigma_m/d' "$dir/a.par" > "$dir/b.par"; printf 'sigma_min = -1e308\nsigma_max = 1e308\n' >> "$dir/b.par"
"$BIN/atlas-plan" -q -o "$dir/y/plan.dat" "$dir/b.par" 2>"$dir/err"; rc=$?
[ $rc -eq 2 ] && grep -q "b.par:.*key 'sigma_max' = '1e308': sigma_max - sigma_min overflows" "$dir/err" &&
    [ -z "$(find "$dir/y" -name '*.tmp.*' 2>/dev/null)" ] &&
    pass "a sigma range that overflows exits 2 naming sigma_max, no temporary left" ||
    fail "overflowing range: status $rc, $(cat "$dir/err")"
# No -o: nothing is written into the current directory.
mkdir -p "$dir/cwd"
(cd "$dir/cwd" && "$BIN_ABS/atlas-plan" -q "$dir/a.par") 2>"$dir/err"; rc=$?
[ $rc -eq 2 ] && grep -q -- "-o PLAN is needed" "$dir/err" && [ -z "$(ls "$dir/cwd")" ] &&
    pass "without -o atlas-plan exits 2 and writes nothing where it runs" ||
    fail "no -o: status $rc, wrote $(ls "$dir/cwd"): $(cat "$dir/err")"
# Interrupted while it writes a large plan: no temporary is left (every
# output open at once is guarded, not only the last).
sed 's/^sigma_points.*/sigma_points = 4000/; s/^se_points.*/se_points = 4000/' "$dir/a.par" > "$dir/big.par"
"$BIN/atlas-plan" -q -o "$dir/z/plan.dat" "$dir/big.par" 2>/dev/null & pid=$!
sleep 0.5; kill -INT $pid 2>/dev/null; wait $pid; rc=$?
[ -z "$(find "$dir/z" -name '*.tmp.*' 2>/dev/null)" ] && [ ! -e "$dir/z/plan.dat" -o $rc -eq 0 ] &&
    pass "SIGINT during a large plan (status $rc) leaves no temporary and no plan half written" ||
    fail "SIGINT: status $rc, left: $(find "$dir/z" -name '*.tmp.*' | head -3)"
sed '/^se_/d' "$dir/a.par" > "$dir/b.par"
"$BIN/atlas-plan" -q -o "$dir/y/plan.dat" "$dir/b.par" 2>"$dir/err"; rc=$?
[ $rc -eq 2 ] && grep -q "b.par: required key 'se_min' is missing (a family sweeps se)" "$dir/err" &&
    pass "a family's swept grid missing exits 2" || fail "missing se grid: $rc $(cat "$dir/err")"
sed '/^p10/d' params/pm1-sigma-beam.par > "$dir/pm1-sigma-beam.par"
"$BIN/atlas-plan" -q -o "$dir/y/plan.dat" "$dir/a.par" 2>"$dir/err"; rc=$?
[ $rc -eq 2 ] && grep -q "pm1-sigma-beam.par: required key 'p10'" "$dir/err" &&
    pass "a family file without p10 exits 2 naming that file" || fail "family without p10: $rc $(cat "$dir/err")"
cp params/pm1-sigma-beam.par "$dir/"

# The measurement, on s = se + c(t) + A(t) cos(w t), alpha1 = B(t) cos(w t
# / 2), tip = 2 alpha1, A, B and the centre c modulated with period T =
# 200: the beat period is T and the extremes those of A and B.  A half
# rise between extrema half a cycle apart also carries the centre's drift
# over that half cycle, at most |c'| pi / (2 w) = 2.3e-5 here: the
# amplitudes' tolerance is 3e-5.
awk 'BEGIN { print "# a closed-form beating signal"; print "t s alpha1 tip"; pi = atan2(0, -1); w = 6.4; T = 200
    for (i = 0; i <= 40000; i++) { t = 0.03 * i; ph = 2 * pi * t / T
        A = 0.02 + 0.01 * cos(ph); B = 0.04 + 0.01 * sin(ph / 2) ^ 2 * (-2) + 0.01
        printf "%.17g %.17g %.17g %.17g\n", t, 0.5 + 0.003 * sin(ph) + A * cos(w * t), B * cos(w * t / 2), 2 * B * cos(w * t / 2) } }' > "$dir/h.dat"
"$BIN/atlas-point" -q -o "$dir/pt.dat" in="$dir/h.dat" m=0.4 se=0.5 sigma=-0.05 p10=1e-5 p20=0.05 2>"$dir/err" ||
    fail "atlas-point: $(cat "$dir/err")"
r() { "$BIN/datum" "$1" "#$2"; }
awk -v tau="$(r "$dir/pt.dat" tau)" -v a="$(r "$dir/pt.dat" p1max)" -v b="$(r "$dir/pt.dat" p1min)" \
    -v c="$(r "$dir/pt.dat" p2max)" -v d="$(r "$dir/pt.dat" p2min)" 'function near(x, y, tol) { return (x > y ? x - y : y - x) <= tol }
    BEGIN {
    ok = near(tau, 200, 200 * 1e-4) && near(a, 0.03, 3e-5) && near(b, 0.01, 3e-5) &&
         near(c, 0.05, 3e-5) && near(d, 0.03, 3e-5); exit !ok }' &&
    pass "point: beat period 200 to 1e-4 and amplitude extremes 0.03, 0.01, 0.05, 0.03 to 3e-5 under a drifting centre" ||
    fail "point measurement: tau $(r "$dir/pt.dat" tau) p1 $(r "$dir/pt.dat" p1max) $(r "$dir/pt.dat" p1min) p2 $(r "$dir/pt.dat" p2max) $(r "$dir/pt.dat" p2min)"
head -n 8000 "$dir/h.dat" > "$dir/short.dat"
"$BIN/atlas-point" -q -o "$dir/pt2.dat" in="$dir/short.dat" m=0.4 se=0.5 sigma=-0.05 p10=1e-5 p20=0.05 certify="$dir/h.dat" 2>"$dir/err"; rc=$?
[ $rc -eq 0 ] && [ "$(r "$dir/pt2.dat" measured)" = 0 ] && [ "$(r "$dir/pt2.dat" certified)" = 0 ] &&
    grep -q "^# no beat within t_end = 239.9" "$dir/pt2.dat" && [ -z "$(r "$dir/pt2.dat" tau 2>/dev/null)" ] &&
    pass "a run shorter than three beats is the result 'no beat within t_end', not certified against one that beats" ||
    fail "no beat: status $rc, $(cat "$dir/err") $(grep result "$dir/pt2.dat")"

# The collector: two point files present (made from their points'
# parameter files, as make atlas makes them), the rest missing.
pts="$dir/x/points/pm1-sigma-beam/nm1"
"$BIN/atlas-point" -q -o "$pts/m0.4_sigma-0.05.dat" "$pts/m0.4_sigma-0.05.par" in="$dir/h.dat" 2>"$dir/err" ||
    fail "atlas-point from the point's file: $(cat "$dir/err")"
"$BIN/atlas-point" -q -o "$pts/m0.4_sigma0.dat" "$pts/m0.4_sigma0.par" in="$dir/short.dat" certify="$dir/h.dat" 2>"$dir/err" ||
    fail "atlas-point from the point's file: $(cat "$dir/err")"
"$BIN/atlas-collect" -q -o "$dir/x/pm1-sigma-beam.dat" "$dir/a.par" family=pm1-sigma-beam 2>"$dir/err"; rc=$?
awk '!/^#/ && NF > 4 && $1 + 0 == $1 { n++; c += $4; if ($4 == 0 && $7 != "NaN") bad++ }
     END { exit !(n == 12 && c == 2 && !bad) }' "$dir/x/pm1-sigma-beam.dat" && [ $rc -eq 0 ] &&
    [ "$(r "$dir/x/pm1-sigma-beam.dat" missing)" = 10 ] && [ "$(grep -c 'missing: the point was not computed' "$dir/err")" = 10 ] &&
    pass "collector: 12 rows for 12 points, 2 computed, the 10 missing reported on stderr and as rows of NaN" ||
    fail "collector: status $rc, $(grep -v '^#' "$dir/x/pm1-sigma-beam.dat" | head -3) $(head -2 "$dir/err")"
awk '!/^#/ && $1 == 0.40000000000000002 && $2 == -0.050000000000000003 { exit !($5 == 1 && $7 > 199.98 && $7 < 200.02) }' \
    "$dir/x/pm1-sigma-beam.dat" && pass "collector: a computed point's row carries its measurement" ||
    fail "collector row: $(grep -v '^#' "$dir/x/pm1-sigma-beam.dat" | head -2)"
# A point file is a result only when it is complete and made from its
# parameter file as it is now (issue 21: a stale point was reported as
# computed, an empty one stopped the collector).
cp "$pts/m0.4_sigma-0.05.dat" "$dir/keep.dat"
echo "# edited after the run" >> "$pts/m0.4_sigma-0.05.par"
head -n 12 "$pts/m0.4_sigma0.dat" > "$dir/cut.dat" && mv "$dir/cut.dat" "$pts/m0.4_sigma0.dat"
"$BIN/atlas-collect" -q -o "$dir/x/pm1-sigma-beam.dat" "$dir/a.par" family=pm1-sigma-beam 2>"$dir/err"; rc=$?
[ $rc -eq 0 ] && [ "$(r "$dir/x/pm1-sigma-beam.dat" missing)" = 12 ] &&
    grep -q "m0.4_sigma-0.05.dat: stale: made from another version" "$dir/err" &&
    grep -q "m0.4_sigma0.dat: incomplete" "$dir/err" &&
    pass "collector: a stale point file and a cut one are rows with computed = 0, each named with why" ||
    fail "collector stale/cut: status $rc, missing $(r "$dir/x/pm1-sigma-beam.dat" missing): $(grep -v 'missing: the point' "$dir/err" | head -3)"
: > "$pts/m0.4_sigma0.dat"
"$BIN/atlas-collect" -q -o "$dir/x/pm1-sigma-beam.dat" "$dir/a.par" family=pm1-sigma-beam 2>"$dir/err"; rc=$?
[ $rc -eq 0 ] && grep -q "m0.4_sigma0.dat: incomplete" "$dir/err" &&
    pass "collector: an empty point file is not a result, and the table is still written" ||
    fail "collector empty point: status $rc: $(grep -v 'missing: the point' "$dir/err" | head -2)"
"$BIN/atlas-collect" -q -o "$dir/x/t.dat" "$dir/a.par" family=nosuch 2>"$dir/err"; rc=$?
[ $rc -eq 2 ] && grep -q "family' = 'nosuch': not one of the atlas's families" "$dir/err" &&
    pass "collector: an unknown family exits 2" || fail "collector unknown family: $rc $(cat "$dir/err")"
awk '!/^#/ { print $1, $2, $4 }' "$dir/h.dat" | sed '1i # no alpha1' > "$dir/noalpha.dat"
"$BIN/atlas-point" -q -o "$dir/pt3.dat" in="$dir/noalpha.dat" m=0.4 se=0.5 sigma=-0.05 p10=1e-5 p20=0.05 2>"$dir/err"; rc=$?
[ $rc -eq 2 ] && grep -q "no column 'alpha1'" "$dir/err" && [ ! -e "$dir/pt3.dat" ] &&
    pass "point: a history without alpha1 exits 2 naming the column, nothing written" ||
    fail "point without alpha1: $rc $(cat "$dir/err")"
for p in atlas-plan atlas-point atlas-collect; do
    "$BIN/$p" --help > "$dir/help" && grep -q "m_list\|p20" "$dir/help" && pass "$p --help exits 0 and lists its keys" ||
        fail "$p --help"
done
# Each run keeps its own reason: the run's window is its own, not that of a
# certificate run measured after it.
head -n 400 "$dir/h.dat" > "$dir/tiny.dat"
"$BIN/atlas-point" -q -o "$dir/pt4.dat" in="$dir/short.dat" m=0.4 se=0.5 sigma=-0.05 p10=1e-5 p20=0.05 \
    certify="$dir/h.dat,$dir/tiny.dat" 2>"$dir/err"
grep -q '^# no beat within t_end = 239.91: only 1 complete beat in t = \[15.9, 224.01\]' "$dir/pt4.dat" &&
    grep -q 'tiny.dat: only 0 complete beats in t = \[4.53, 7.38\]' "$dir/pt4.dat" &&
    pass "point: the run and each certificate run keep their own reason for no beat" ||
    fail "no-beat reasons: $(grep 'no beat\|certificate run' "$dir/pt4.dat")"
# atlas-point shares sigma-match's certificate list: its own run is refused.
"$BIN/atlas-point" -q -o "$dir/pt5.dat" in="$dir/h.dat" m=0.4 se=0.5 sigma=-0.05 p10=1e-5 p20=0.05 certify="$dir/h.dat" 2>"$dir/err"; rc=$?
[ $rc -eq 2 ] && grep -q "certifies nothing" "$dir/err" && [ ! -e "$dir/pt5.dat" ] &&
    pass "point: a certificate run that is the run itself is refused" ||
    fail "point certify=in: status $rc: $(cat "$dir/err")"
# The refinement (data/certified.sh): a certified point keeps its rtol; a
# point that misses its certificate is made again at a tenth of every
# tolerance while the run's rtol stays above FLOOR (here 1e-12, so that
# the test is quick), and records the rtol of the runs it kept; the
# refined runs are removed.  A tau_tolerance of 1e-15 (below what any run
# can reach) forces the refinement to the floor: the run at 1e-11, ten
# times it.
refine() { # POINT-FILE: its three runs, then data/certified.sh
    mkdir -p "$dir/r"
    r=$dir/r/$(basename "$1" .par)
    "$BIN/galerkin-integrate" -q -o "$r.run.dat" "$1" columns='s alpha1 tip' &&
        "$BIN/galerkin-integrate" -q -o "$r.tight.dat" "$1" columns='s alpha1 tip' tolerance_scale=0.01 &&
        "$BIN/galerkin-integrate" -q -o "$r.second.dat" "$1" columns='s alpha1 tip' method=adams tolerance_scale=0.001 &&
        BIN=$BIN LAUNCH= CERTIFICATE_TIGHT=tolerance_scale=0.01 CERTIFICATE_SECOND='method=adams tolerance_scale=0.001' \
            FLOOR=1e-12 sh data/certified.sh atlas-point "$dir/r/out.dat" "$1" "$r.run.dat" "$r.tight.dat" "$r.second.dat" columns='s alpha1 tip'
}
sed 's/^t_end = .*/t_end = 1200/' "$dir/x/points/pm1-sigma-beam/nm1/m1_sigma0.par" > "$dir/ok.par"
refine "$dir/ok.par" 2>"$dir/err"
[ "$("$BIN/datum" "$dir/r/out.dat" '#certified')" = 1 ] && [ "$("$BIN/datum" "$dir/r/out.dat" '#rtol')" = 1e-10 ] &&
    pass "refinement: a point certified at its own tolerance keeps rtol 1e-10" ||
    fail "refinement, certified point: $(cat "$dir/err"; grep 'certified\|rtol' "$dir/r/out.dat")"
sed 's/^rtol = .*/&\ntau_tolerance = 1e-15/' "$dir/ok.par" > "$dir/strict.par"
refine "$dir/strict.par" 2>"$dir/err"
[ "$("$BIN/datum" "$dir/r/out.dat" '#certified')" = 0 ] &&
    awk '$2 == "result" && $3 == "rtol" { ok = $5 > 0.99e-11 && $5 < 1.01e-11 } END { exit !ok }' "$dir/r/out.dat" &&
    [ -z "$(ls "$dir/r" | grep 'refined\|\.try')" ] &&
    pass "refinement: a point never certified is refined to the floor (its run at rtol 1e-11, the certificate's at the floor 1e-12) and says it is not certified; no refined run or temporary is left" ||
    fail "refinement, strict point: $(cat "$dir/err"; grep 'certified\|rtol' "$dir/r/out.dat"; ls "$dir/r")"
# A run that ends before a beat period is made longer, twice at a time up
# to the point's t_max, so that a beat inside t_max is reported: the same
# point cut to t_end = 150 (fewer than three beats) with t_max = 1200; and
# without a t_max line it stays "no beat".
sed 's/^t_end = .*/t_end = 150/; s/^t_max = .*/t_max = 1200/' "$dir/ok.par" > "$dir/short.par"
refine "$dir/short.par" 2>"$dir/err"
[ "$("$BIN/datum" "$dir/r/out.dat" '#measured')" = 1 ] && [ "$("$BIN/datum" "$dir/r/out.dat" '#certified')" = 1 ] &&
    awk -v t="$("$BIN/datum" "$dir/r/out.dat" '#t_end')" 'BEGIN { exit !(t > 150 && t <= 1200) }' &&
    pass "a run too short for a beat is made longer, up to t_max: measured, certified, t_end $("$BIN/datum" "$dir/r/out.dat" '#t_end')" ||
    fail "longer run: $(cat "$dir/err"; grep 'measured\|t_end\|no beat' "$dir/r/out.dat")"
sed '/^t_max = /d' "$dir/short.par" > "$dir/short2.par"
refine "$dir/short2.par" 2>"$dir/err"
[ "$("$BIN/datum" "$dir/r/out.dat" '#measured')" = 0 ] &&
    pass "without t_max a short run stays 'no beat within t_end'" ||
    fail "short run without t_max: $(cat "$dir/err"; grep 'measured' "$dir/r/out.dat")"

