#!/bin/sh
# Cases as data: a case is one parameter file (params/cases/NAME.par, or a
# user's for `make case CASE=FILE`), read as make parses by one process
# (data/registry.awk) and checked first by bin/case-check.  Checked here:
#  - no case's name is typed outside the registry (make, scripts, figures,
#    tests, sources): each is read from params/cases/;
#  - `make -n figures report` in a new user's tree spawns at most
#    PARSE_PROCESSES processes (strace), none of them per case or figure,
#    and writes nothing;
#  - each class of bad case (a key unknown, of another program or missing,
#    m <= 0, s_e or s0 off the beam, a start without motion, a mode list
#    that does not double or is short, a name that is no plain word or is a registry case's, a file
#    that is no case's, a key only the registry may give) exits 2 with
#    the file, line and key where there is one, and writes nothing in
#    data/, figures/ or report/;
#  - a case of our own (beam-started, four modes) through `make case` in a
#    new user's tree: exit 0, certified, its figures and page, and no file
#    written but its own.
SUITE=cases
. tests/lib.sh
: "${WORKTREE:=1}"
export WORKTREE
PARSE_PROCESSES=30
cases=$(for f in params/cases/*.par; do basename "$f" .par; done)

# Names: every file make, the scripts and the tests read, but the registry.
sources=$(git ls-files --cached --others --exclude-standard |
    grep -E '(\.(mk|sh|gp|awk|c|h|lua|pl)|(^|/)Makefile)$' | grep -v '^params/')
for c in $cases; do
    found=$(printf '%s\n' "$sources" | xargs grep -lF -- "$c" 2>/dev/null | paste -sd ' ')
    [ -z "$found" ] && pass "the name $c is typed only in the registry" ||
        fail "the name $c is typed outside params/cases/: $found"
done

# Processes while make parses: the dry run runs no recipe, so every
# process but make itself is the parse's.
clean_tree "$dir/tree" || { fail "could not make a clean tree"; exit 1; }
if command -v strace >/dev/null; then
    touch "$dir/trace.start"
    sleep 0.01
    (cd "$dir/tree" && strace -f -qq -e trace=execve -o "$dir/trace" env -u MAKEFLAGS -u MAKELEVEL make -n figures report) \
        > "$dir/dry" 2>&1
    written=$(cd "$dir/tree" && find . -newer "$dir/trace.start" -type f ! -path './build/sundials/*' | head -n 3 | paste -sd ' ')
    [ -z "$written" ] && pass "make -n figures report in a clean tree writes nothing (no source id, stamp or progress file)" ||
        fail "make -n figures report in a clean tree wrote: $written"
    n=$(grep -c 'execve(' "$dir/trace")
    n=$((n - 2)) # env and make
    [ "$n" -le $PARSE_PROCESSES ] && pass "make -n figures report in a clean tree: $n processes as make parses (at most $PARSE_PROCESSES)" ||
        fail "make -n figures report in a clean tree: $n processes as make parses, more than $PARSE_PROCESSES: $(grep -o 'execve("[^"]*"' "$dir/trace" | sort | uniq -c | sort -rn | head -n 5 | paste -sd ' ')"
else
    fail "strace is not installed (make test-deps installs it)"
fi

# Bad cases, in this tree (built): each refused, nothing written.
mkdir -p "$dir/bad"
good='m = 1.0\nse = 0.5\ns0 = 0.50001\nvt0 = 0.1\nmodel = nm\nmodes = 2\nt_end = 100\nomega_from = fem\n'
bad() { # NAME REGEX CASE-FILE-TEXT (printf format), or NAME REGEX -- MAKE ARGS
    name=$1 pattern=$2; shift 2
    touch "$dir/marker"
    sleep 0.01
    if [ "$1" = -- ]; then
        shift
        user_make "$@" > "$dir/out" 2>&1
    else
        file=$dir/bad/$name.par
        printf "$1" > "$file"
        user_make case CASE="$file" > "$dir/out" 2>&1
    fi
    rc=$?
    written=$(find data figures report -newer "$dir/marker" -type f 2>/dev/null | head -n 3 | paste -sd ' ')
    if [ $rc -eq 2 ] && grep -Eq -- "$pattern" "$dir/out" && [ -z "$written" ]; then
        pass "bad case $name: refused ($(grep -E -- "$pattern" "$dir/out" | head -n 1 | sed 's/^.*error: //; s/^make: //'))"
    else
        fail "bad case $name: status $rc, written: '$written', output: $(tail -n 3 "$dir/out")"
    fi
}
bad unknown-key "unknown-key.par:9: key 'colour': unknown key" "${good}colour = red\n"
bad other-programs-key "other-programs-key.par:9: key 'in': no step of a case reads it" "${good}in = x.dat\n"
bad missing-m "missing-m.par: required key 'm' .*is missing" 'se = 0.5\ns0 = 0.50001\nvt0 = 0.1\nmodel = nm1\nt_end = 100\nomega_from = onemode\n'
bad missing-modes "missing-modes.par: required key 'modes' is missing" 'm = 1\nse = 0.5\ns0 = 0.50001\nvt0 = 0.1\nmodel = nm\nt_end = 100\nomega_from = fem\n'
bad missing-omega "missing-omega.par: required key 'omega' is missing \\(or omega_from" 'm = 1\nse = 0.5\ns0 = 0.50001\nvt0 = 0.1\nmodel = nm1\nt_end = 100\n'
bad two-omegas "two-omegas.par:9: key 'omega' = '5.8': given with omega_from" "${good}omega = 5.8\n"
bad m-zero "m-zero.par:1: key 'm' = '0': a case needs the mass" "$(echo "$good" | sed 's/m = 1.0/m = 0/')"
bad m-negative "m-negative.par:1: key 'm' = '-1'" "$(echo "$good" | sed 's/m = 1.0/m = -1/')"
bad se-at-clamp "se-at-clamp.par:2: key 'se' = '0': .*must be positive" "$(echo "$good" | sed 's/se = 0.5/se = 0/')"
bad se-off-beam "se-off-beam.par:2: key 'se' = '1.5'" "$(echo "$good" | sed 's/se = 0.5/se = 1.5/')"
bad s0-off-beam "s0-off-beam.par:3: key 's0' = '1.2'" "$(echo "$good" | sed 's/s0 = 0.50001/s0 = 1.2/')"
bad s0-below "s0-below.par:3: key 's0' = '-0.1'" "$(echo "$good" | sed 's/s0 = 0.50001/s0 = -0.1/')"
bad no-motion "no-motion.par:4: key 'vt0' = '0': with s0 = s_e the start has no motion" 'm = 1\nse = 0.5\ns0 = 0.5\nvt0 = 0\nmodel = nm1\nt_end = 100\nomega_from = onemode\n'
bad modes-falling "modes-falling.par:9: key 'continuum_modes' = '8 4 2 1': 4 after 8: each item must exceed the one before" "${good}continuum_modes = 8 4 2 1\n"
bad modes-repeated "modes-repeated.par:9: key 'continuum_modes' = '1 2 4 4 8': 4 given twice" "${good}continuum_modes = 1 2 4 4 8\n"
bad modes-gap "modes-gap.par:9: key 'continuum_modes' = '1 4 8 16': 4 after 1: each count must be twice" "${good}continuum_modes = 1 4 8 16\n"
bad modes-few "modes-few.par:9: key 'continuum_static' = '4 8': fewer than four" "${good}continuum_static = 4 8\n"
bad modes-fraction "modes-fraction.par:9: key 'continuum_modes' = '2.5': 2.5 is not a whole number" "${good}continuum_modes = 2.5\n"
bad key-twice "key-twice.par:9: key 'm': given twice" "${good}m = 2\n"
bad figures-key "figures-key.par:9: key 'figures': only a case of the registry" "${good}figures = fig14\n"
printf "$good" > "$dir/bad/has.dot.par"
bad not-a-word "has.dot.par: a case's file is NAME.par" -- case CASE="$dir/bad/has.dot.par"
first=$(echo "$cases" | head -n 1)
printf "$good" > "$dir/bad/$first.par"
bad registry-name "$first.par: named like the case $first of the registry \\(params/cases/$first.par\\)" -- case CASE="$dir/bad/$first.par"
printf "$good" > "$dir/bad/case.txt"
bad not-par "case.txt: a case's file is NAME.par" -- case CASE="$dir/bad/case.txt"
bad two-words "CASE 'a b': a case's name or file is one word" -- case "CASE=a b"
bad quote "CASE holds ''': what is given to make is data" -- case "CASE=it's"
bad no-such-name "CASE 'nosuch': no case of that name in params/cases/" -- case CASE=nosuch
bad escapes "CASE '../$first': no such file" -- case CASE="../$first"
bad directory "a directory, not a case's file" -- case CASE="$dir/bad"
bad no-case "make case: which case\\?" -- case
bad continuum-word "CONTINUUM 'yes': 1 adds" -- case CASE="$first" CONTINUUM=yes

# A case of our own, from a clean tree: beam-started, four modes.
cat > "$dir/beam4.par" <<'EOT'
# A case of a test's own: energy in the beam, four modes.
m = 0.5
se = 0.7
s0 = 0.70001
vt0 = 0.1
model = nm
modes = 4
omega_from = fem
t_end = 2000
dt_out = 0.05
EOT
touch "$dir/marker"
sleep 0.01
start=$(date +%s.%N)
(cd "$dir/tree" && user_make case CASE="$dir/beam4.par") > "$dir/case.log" 2>&1
rc=$?
took=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.0f", b - a }')
t=$dir/tree
if [ $rc -eq 0 ] && [ "$("$t/bin/datum" "$t/data/beam4-match.dat" '#certified')" = 1 ]; then
    pass "make case on a case of our own, in a clean tree: certified, $took s with the build"
else
    fail "make case CASE=beam4.par: status $rc: $(tail -n 5 "$dir/case.log")"
fi
tail -n 1 "$dir/case.log" | grep -qx 'case beam4: report/cases/beam4.html' &&
    pass "make case ends by naming the page it wrote" || fail "make case's last line: $(tail -n 1 "$dir/case.log")"
grep -q '^case beam4: .*core-seconds\|^case beam4: no estimate' "$dir/case.log" &&
    grep -Eq '^\[ *1/[0-9]+\]' "$dir/case.log" &&
    pass "make case prints its cost first and its progress" || fail "make case's cost or progress: $(head -n 3 "$dir/case.log")"
missing=
for f in report/cases/beam4.html figures/cases/beam4-mass.png figures/cases/beam4-tip.png figures/cases/beam4-mass.pdf \
         figures/cases/beam4-matching.png data/beam4-pm1-tau.dat \
         data/beam4-frequencies.dat data/beam4-psd-tip.dat data/beam4-perturbation-envelope.dat; do
    [ -s "$t/$f" ] || missing="$missing $f"
done
[ -z "$missing" ] && grep -q 'beam4-mass.png' "$t/report/cases/beam4.html" && grep -q 'beam4-matching.png' "$t/report/cases/beam4.html" &&
    pass "the case's page, figures and data are written, the page shows its figures" || fail "missing:$missing"
others=$(cd "$t" && find data figures report -newer "$dir/marker" -type f | grep -v -E '^(data/beam4-[a-z0-9-]+\.dat|figures/cases/beam4-(mass|tip|matching)\.(png|pdf)|report/cases/beam4\.(md|html))$' | head -n 5 | paste -sd ' ')
[ -z "$others" ] && pass "make case wrote no file but the case's own" || fail "make case wrote others: $others"

# The optional studies of make case are its goals (a list read before the
# rules that define it would leave them out, or make them intermediate
# files, removed once made): READINGS=... lists those readings' matches,
# CONTINUUM=1 the case's continuum tables and figure.
(cd "$t" && user_make -n case CASE="$dir/beam4.par" READINGS='nm-1 lagrangian-2' CONTINUUM=1) > "$dir/optional" 2>&1
missing=
for f in data/beam4-reading-nm-1-match.dat data/beam4-reading-lagrangian-2-match.dat data/continuum/beam4-nm.dat \
         data/continuum/beam4-arclength.dat figures/continuum/beam4.png; do
    grep -q " $f " "$dir/optional" || grep -q " $f\$" "$dir/optional" || missing="$missing $f"
done
(cd "$t" && user_make -pn case-goals CASE="$dir/beam4.par" CONTINUUM=1 2>/dev/null) |
    grep -A3 '^data/continuum/beam4-nm.dat:' | grep -q 'intermediate' && missing="$missing (the tables are intermediate)"
[ -z "$missing" ] && pass "make case READINGS=... CONTINUUM=1 makes those readings and the continuum study, and keeps them" ||
    fail "make case READINGS=... CONTINUUM=1 leaves out:$missing"
