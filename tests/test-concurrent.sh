#!/bin/sh
# Two makes at once in one tree, of overlapping goals that both must
# remake (a script of theirs touched before each try): TRIES tries, and
# after each every output is there, byte for byte as a make alone made it,
# and no temporary is left.  The goals cover each way a step writes: a
# report script's page (report/markdown.sh), a figure in both terminals
# (figures/plot.sh), and an HTML page (report/html-page.sh).
SUITE=concurrent
. tests/lib.sh
: "${TRIES:=20}" "${WORKTREE:=1}"
export WORKTREE
goals="report/table1.md report/table3.md figures/fig01.png figures/fig01.pdf report/reading-notes.html"
inputs="report/table1.sh report/table3.sh figures/fig01.gp report/reading-notes.md"
clean_tree "$dir/tree" || { fail "no clean tree"; exit 1; }
cd "$dir/tree" || exit 1
# shellcheck disable=SC2086 # the goals are words
user_make -s $goals > "$dir/log" 2>&1 || { fail "the reference make: $(tail -n 3 "$dir/log")"; exit 1; }
mkdir "$dir/reference"
for g in $goals; do cp "$g" "$dir/reference/$(echo "$g" | tr / _)"; done
bad=0 k=0
while [ $k -lt "$TRIES" ]; do
    k=$((k + 1))
    # shellcheck disable=SC2086
    touch $inputs
    # shellcheck disable=SC2086
    user_make -s $goals > "$dir/a" 2>&1 & a=$!
    # shellcheck disable=SC2086
    user_make -s $goals > "$dir/b" 2>&1 & b=$!
    wait $a; ra=$?; wait $b; rb=$?
    lost=
    for g in $goals; do cmp -s "$g" "$dir/reference/$(echo "$g" | tr / _)" || lost="$lost $g"; done
    left=$(find . -name '*.tmp.*' | head -3)
    if [ $ra -ne 0 ] || [ $rb -ne 0 ] || [ -n "$lost" ] || [ -n "$left" ]; then
        bad=$((bad + 1))
        [ $bad -eq 1 ] && echo "try $k: statuses $ra $rb, lost or changed:$lost, left: $left; $(tail -n 2 "$dir/a" "$dir/b")"
    fi
done
[ $bad -eq 0 ] && pass "$TRIES tries of two makes at once: every output kept, byte for byte, no temporary left" ||
    fail "$bad of $TRIES tries of two makes at once lost or changed an output"
