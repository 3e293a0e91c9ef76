#!/bin/sh
# The README's first command, `make deps GOAL...`, on a machine that
# lacks a package: no step of the goals may start before deps has
# installed it, with or without -j (a figure drawn while apt-get was still
# installing gnuplot failed the first command on every fresh machine).
# In a new user's tree (tests/lib.sh's clean_tree) a stand-in apt-get,
# first on PATH, takes three seconds to "install" a package that is not
# installed and records when it is done; each goal's outputs must be newer
# than that, under -j4 and -j1: each step started (its output's time less
# the time it logged) after the install.  Then the cheap documented goals,
# GOALS_CHEAP, each build alone in a tree of its own (tests/goals-alone.sh;
# make check-goals runs the whole list).
SUITE=first-run
. tests/lib.sh
# The work tree, not HEAD: make check tests the change being made.
: "${WORKTREE:=1}"
export WORKTREE
mkdir -p "$dir/fake"
cat > "$dir/fake/apt-get" <<EOT
#!/bin/sh
[ "\$1" = update ] && exit 0
sleep 3
date +%s.%N > "$dir/installed"
EOT
chmod +x "$dir/fake/apt-get"
clean_tree "$dir/tree" || { fail "could not make a clean tree"; exit 1; }
for j in 4 1; do
    rm -f "$dir/installed" "$dir/tree/figures/fig01.png" "$dir/tree/report/table1.md"
    (cd "$dir/tree" && PATH=$dir/fake:$PATH user_make -j$j deps figures/fig01.png report/table1.md \
        DEBIAN_PACKAGES=no-such-package-of-this-test) > "$dir/log" 2>&1
    rc=$?
    if [ $rc -ne 0 ] || [ ! -f "$dir/installed" ]; then
        fail "make -j$j deps GOAL: status $rc, installed: $(cat "$dir/installed" 2>/dev/null): $(tail -n 3 "$dir/log")"
        continue
    fi
    # A step started at its output's time less the time it logged.  The
    # logged time runs on past the output's rename (to step.sh's clock
    # reading), so that estimate is early by that much: a few
    # milliseconds, more on a loaded machine (it once failed here so).
    # A step that did not wait for the install would start the fake
    # install's 3 s early; half a second of slack still catches it.
    early=
    for f in figures/fig01.png report/table1.md; do
        took=$(awk -v f="$f" '$2 == f { t = $3 } END { print t + 0 }' "$dir/tree/build/steps.log")
        awk -v a="$(cat "$dir/installed")" -v b="$(stat -c %.9Y "$dir/tree/$f")" -v t="$took" \
            'BEGIN { exit !(b - t > a - 0.5) }' || early="$early $f"
    done
    [ -z "$early" ] && pass "make -j$j deps GOAL: the goals' steps ran after the install" ||
        fail "make -j$j deps GOAL: made before the install had finished:$early"
done
sh tests/goals-alone.sh $GOALS_CHEAP
