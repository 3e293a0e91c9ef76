#!/bin/sh
# A case's outputs do not depend on the goal that makes them: a case put
# in the registry (params/cases/) of a new user's tree, made by `make case
# CASE=NAME`, and made again inside `make figures` (which draws every
# registry case) after its outputs are removed, gives the same bytes in
# every file of its data, figures and page.  In make check-all, for its
# time: make figures makes the paper's cases too.
SUITE=case-identity
. tests/lib.sh
: "${WORKTREE:=1}"
export WORKTREE
clean_tree "$dir/tree" || { fail "could not make a clean tree"; exit 1; }
cat > "$dir/tree/params/cases/ownbeam.par" <<'EOT'
# A case of a test's own in the registry: energy in the beam, two modes.
m = 0.5
se = 0.7
s0 = 0.70001
vt0 = 0.1
model = nm
modes = 2
omega_from = fem
t_end = 1000
dt_out = 0.05
EOT
outputs() { (cd "$dir/tree" && ls data/ownbeam-*.dat figures/cases/ownbeam-* report/cases/ownbeam.* 2>/dev/null); }
(cd "$dir/tree" && user_make case CASE=ownbeam) > "$dir/case.log" 2>&1 ||
    { fail "make case CASE=ownbeam: $(tail -n 3 "$dir/case.log")"; exit 0; }
mkdir -p "$dir/first"
for f in $(outputs); do mkdir -p "$dir/first/$(dirname "$f")" && mv "$dir/tree/$f" "$dir/first/$f"; done
(cd "$dir/tree" && user_make figures report/cases/ownbeam.html) > "$dir/figures.log" 2>&1 ||
    { fail "make figures: $(tail -n 3 "$dir/figures.log")"; exit 0; }
n=0 differ=
for f in $(cd "$dir/first" && find . -type f | sed 's|^\./||'); do
    n=$((n + 1))
    cmp -s "$dir/first/$f" "$dir/tree/$f" || differ="$differ $f"
done
[ "$n" -gt 0 ] && [ -z "$differ" ] && [ "$(outputs | wc -l)" -eq "$n" ] &&
    pass "a registry case made by make case and inside make figures: its $n files byte-identical" ||
    fail "make case against make figures: $n files, differing:$differ; now $(outputs | wc -l)"
