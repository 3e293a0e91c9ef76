#!/bin/sh
# make under hostile input, and make's own answers.  An atlas file's name
# chooses where the atlas writes, so a name that is not plain, that is
# another atlas's, or a path make cannot handle is refused (exit 2, naming
# the file and why) before anything is made; make -n and -q change
# nothing; a second make atlas on an atlas that is being made refuses at
# once; stale points are failed, not computed; a one-point grid works end
# to end.  Every refusal is checked to leave data/, figures/ and report/ as
# they were.  And an up-to-date tree has nothing to do.
SUITE=make
. tests/lib.sh
T=$dir
snapshot() { find data figures report -newer "$T/stamp" -print 2>/dev/null | sort; }
tiny() { cat <<EOT
families = params/pm1-sigma-beam.par
models = nm1
m_list = 0.4
sigma_min = -0.02
sigma_max = 0.02
sigma_points = 2
se_min = 0.2
se_max = 0.8
se_points = 2
beat_periods = 6
t_max = 3000
EOT
}
mkdir -p "$T/other"
tiny > "$T/atlas-...par"; tiny > "$T/other/atlas-quick.par"; tiny > "$T/default.par"
tiny > "$T/my atlas.par"; tiny > "$T/-x.par"
touch "$T/stamp"; sleep 1
refuse() { # what, expected message, ATLAS value
    make --no-print-directory atlas ATLAS="$3" >"$T/out" 2>&1; rc=$?
    changed=$(snapshot)
    if [ $rc -eq 2 ] && grep -q -- "$2" "$T/out" && [ -z "$changed" ]; then
        pass "refuses $1: $(grep -o '\*\*\* .*' "$T/out" | head -c 120)"
    else
        fail "$1: status $rc, changed '$changed': $(tail -2 "$T/out")"
    fi
}
refuse "the name '..'" "the atlas name '..'" "$T/atlas-...par"
refuse "another atlas's name (quick) from another folder" "is that of the atlas params/atlas-quick.par" "$T/other/atlas-quick.par"
refuse "the default atlas's name from a file of one's own" "is that of the atlas params/atlas.par" "$T/default.par"
refuse "a path with a blank" "must not hold blanks" "$T/my atlas.par"
refuse "a name starting with '-'" "must be letters, digits" "$T/-x.par"
refuse "a missing atlas file" "no atlas file" "nonesuch"

# make -n and -q on an atlas file of one's own: nothing planned or written.
tiny > "$T/atlas-probe.par"
touch "$T/stamp"; sleep 1
make --no-print-directory -n atlas ATLAS="$T/atlas-probe.par" >"$T/out" 2>&1; rn=$?
make --no-print-directory -q atlas ATLAS="$T/atlas-probe.par" >/dev/null 2>&1; rq=$?
make --no-print-directory -q atlas-tables ATLAS="$T/atlas-probe.par" >/dev/null 2>&1
changed=$(snapshot)
[ $rn -eq 0 ] && [ $rq -eq 1 ] && [ -z "$changed" ] && [ ! -e data/atlas/probe ] &&
    pass "make -n (status 0) and -q (status 1) atlas and -q atlas-tables write nothing" ||
    fail "make -n/-q: statuses $rn $rq, changed: $changed"

# The lock: while one make atlas holds data/atlas/NAME.lock, a second
# refuses at once and the first is not disturbed.
mkdir -p data/atlas
flock data/atlas/probe.lock sleep 5 &
i=0 # until the lock is held, however busy the machine
while flock -n data/atlas/probe.lock true 2>/dev/null && [ $i -lt 100 ]; do sleep 0.1; i=$((i + 1)); done
make --no-print-directory atlas ATLAS="$T/atlas-probe.par" >"$T/out" 2>&1; rc=$?
wait
[ $rc -ne 0 ] && grep -q "is being made by another make" "$T/out" && [ ! -e data/atlas/probe ] &&
    pass "a second make atlas on a locked atlas refuses at once: $(head -n 1 "$T/out")" ||
    fail "the lock: status $rc: $(tail -2 "$T/out")"
rm -f data/atlas/probe.lock

# A computed atlas whose points then fail (a key added that every run
# refuses): the old point files are stale, and the tables and the summary
# say the points failed, not that they were computed.  The family file,
# given with a comment and indented, is the plan's prerequisite as
# atlas-plan read it (plan.d).
sed 's/^families = .*/  families = FAMILY # the beam-started sweep/' "$T/atlas-probe.par" |
    sed "s|FAMILY|$T/fam.par|" > "$T/atlas-stale.par"
cp params/pm1-sigma-beam.par "$T/fam.par"
clean() { rm -rf data/atlas/stale data/atlas/stale.lock figures/atlas/stale report/atlas-stale.md report/atlas-stale.html; }
clean
if make --no-print-directory atlas ATLAS="$T/atlas-stale.par" >"$T/out" 2>&1; then
    grep -q "atlas stale: 2 points to compute" "$T/out" && grep -q "atlas stale: 2 of 2, " "$T/out" &&
        pass "make atlas counts the points it is to compute, and each one as it is done" ||
        fail "the count of points: $(grep 'to compute\| of ' "$T/out")"
    grep -q "$T/fam.par" data/atlas/stale/plan.d &&
        pass "an indented families line with a comment: the plan depends on the family file (plan.d)" ||
        fail "plan.d: $(cat data/atlas/stale/plan.d 2>&1)"
    echo "dt_out = 1e-7" >> "$T/atlas-stale.par"
    make --no-print-directory atlas ATLAS="$T/atlas-stale.par" >"$T/out" 2>&1; rc=$?
    [ $rc -ne 0 ] && grep -q "2 points: 0 computed, 2 failed, 0 skipped" "$T/out" &&
        [ "$("${BIN:-bin}/datum" data/atlas/stale/fam.dat '#missing')" = 2 ] &&
        pass "points whose rerun fails are failed, not computed: $(grep ' points: ' "$T/out")" ||
        fail "stale points: status $rc: $(grep ' points: ' "$T/out")"
else
    fail "the stale atlas's first run: $(tail -3 "$T/out")"
fi
clean

# A plan cut short (three lines left) is not taken for an atlas of no
# points: make atlas exits 2 and names it.
clean() { rm -rf data/atlas/cutp data/atlas/cutp.lock figures/atlas/cutp report/atlas-cutp.md report/atlas-cutp.html; }
clean
cp "$T/atlas-probe.par" "$T/atlas-cutp.par"
if make --no-print-directory atlas ATLAS="$T/atlas-cutp.par" >"$T/out" 2>&1; then
    head -n 3 data/atlas/cutp/plan.dat > "$T/plan" && mv "$T/plan" data/atlas/cutp/plan.dat
    make --no-print-directory atlas ATLAS="$T/atlas-cutp.par" >"$T/out" 2>&1; rc=$?
    [ $rc -eq 2 ] && grep -q "plan.dat is incomplete" "$T/out" &&
        pass "a cut plan exits 2 naming it: $(grep -o 'make atlas: .*' "$T/out" | head -n 1)" ||
        fail "a cut plan: status $rc: $(tail -2 "$T/out")"
else
    fail "the cut-plan atlas's first run: $(tail -3 "$T/out")"
fi
clean

# A degenerate grid, one point in each family (equal bounds), works end
# to end: points, tables, curves, figures and page.
sed 's/^sigma_min = .*/sigma_min = 0.01/; s/^sigma_max = .*/sigma_max = 0.01/; s/^sigma_points = .*/sigma_points = 1/' \
    "$T/atlas-probe.par" > "$T/atlas-onept.par"
clean() { rm -rf data/atlas/onept data/atlas/onept.lock figures/atlas/onept report/atlas-onept.md report/atlas-onept.html; }
clean
make --no-print-directory atlas ATLAS="$T/atlas-onept.par" >"$T/out" 2>&1; rc=$?
[ $rc -eq 0 ] && [ -s report/atlas-onept.html ] && grep -q "1 points: 1 computed, 0 failed" "$T/out" &&
    pass "a one-point grid works end to end: $(grep ' points: ' "$T/out")" ||
    fail "one-point grid: status $rc: $(grep -v warning "$T/out" | tail -3)"
clean

# make: an up-to-date tree has nothing to do; table1 has a rule.
san=; case "$BIN" in *sanitize*) san=SANITIZE=1;; esac
make -q all $san; rc=$?
[ $rc -eq 0 ] && pass "make -q all answers 0 on built programs" || fail "make -q all answered $rc"
n=$(make -n all $san | grep -vc "Nothing to be done")
[ "$n" -eq 0 ] && pass "make -n all lists nothing to do" || fail "make -n all lists $n commands"
make -n table1 >/dev/null 2>&1 && pass "make table1 has a rule" || fail "make table1: no rule"
make -n clean | grep -q 'data/\*\.tmp\.\*' && pass "make clean removes data/*.tmp.*" || fail "make clean leaves data/*.tmp.*"
# The quick atlas's make is a user's at every make level that builds the
# report (make check builds it in a sub-make): as_top_level is defined at
# every level, not only where make counts its progress.
line=$(MAKELEVEL=1 make -n -B report/atlas-quick.html 2>/dev/null | grep 'atlas ATLAS=quick' | head -n 1)
case $line in
"env -u MAKEFLAGS -u MAKELEVEL"*) pass "the quick atlas's make drops the parent's MAKEFLAGS in a sub-make too" ;;
*) fail "the quick atlas's make in a sub-make: '$line'" ;;
esac
