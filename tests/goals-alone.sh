#!/bin/sh
# Every documented goal builds alone from a clean clone: for each GOAL, a
# new user's tree of its own (tests/lib.sh's clean_tree: a clone of HEAD,
# or the work tree's files with WORKTREE=1, the form make check uses so
# that it tests the change being made), `make -j2 GOAL` in it, and its
# status and time.  A goal that works only after another goal (a rule
# that does not name a program or file it uses) fails here.  Stops at the
# first goal that fails, with the end of its log.  Each make runs in its
# tree as a user runs it there (cd, not -C, whose directory lines a test
# of make's own output would count).
# Usage: sh tests/goals-alone.sh GOAL...   (prints PASS/FAIL lines)
SUITE=goals-alone
. tests/lib.sh
trap 'exit 130' INT
trap 'exit 143' TERM
for goal; do
    t=$dir/$(printf '%s' "$goal" | tr -c 'A-Za-z0-9_.-' _)
    clean_tree "$t" || { fail "make $goal: could not make a clean tree"; exit 1; }
    start=$(date +%s.%N)
    (cd "$t" && user_make -j2 "$goal") > "$t.log" 2>&1 < /dev/null
    rc=$?
    took=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.0f s", b - a }')
    if [ $rc -ne 0 ]; then
        fail "make $goal in a clean tree exited $rc after $took:"
        tail -n 8 "$t.log"
        exit 1
    fi
    pass "make $goal in a clean tree ($took)"
    rm -rf "$t"
done
