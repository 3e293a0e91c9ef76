#!/bin/sh
# The recipes' own settings (SETTINGS: certificate scales, spans, windows,
# bands) against make -n and -q, for every one of them, without naming
# them (make settings-names lists them): given values that would be code
# in a shell ('...'; touch FILE; echo '...') or that differ from their
# stamps, make -n and make -q read the Makefile and answer without writing
# anything (no stamp rewritten, no file touched by the value), -n lists
# each changed stamp and -q answers 1; a real make then remakes exactly
# the stamps whose values changed, and holds each value byte for byte.
SUITE=settings
. tests/lib.sh
# The work tree, not HEAD: make check tests the change being made.
: "${WORKTREE:=1}"
export WORKTREE
names=$(user_make -s settings-names) || { fail "make settings-names: $names"; exit 1; }
[ -n "$names" ] || { fail "make settings-names lists no setting"; exit 1; }
probe() { printf "x'; touch %s/ran-%s; echo '" "$dir" "$1"; }
set --
stamps=
for v in $names; do set -- "$@" "$v=$(probe "$v")"; stamps="$stamps build/settings/$v"; done
n=$(echo $names | wc -w)
touch "$dir/stamp"; sleep 1
# shellcheck disable=SC2086 # the stamps are words
user_make -n $stamps "$@" > "$dir/dry" 2>&1; rn=$?
user_make -q $stamps "$@" > /dev/null 2>&1; rq=$?
written=$(find build data figures report -newer "$dir/stamp" ! -path 'build/fresh*' 2>/dev/null | head -5)
ran=$(find "$dir" -name 'ran-*' | head -3)
listed=$(for s in $stamps; do grep -q "> $s.tmp" "$dir/dry" && echo "$s"; done | wc -l)
[ -z "$ran" ] && pass "no value of the $n settings ran as a command under make -n or -q" ||
    fail "a setting's value ran as a command: $ran"
[ -z "$written" ] && pass "make -n and -q with all $n settings changed wrote nothing" ||
    fail "make -n/-q wrote: $written"
[ $rn -eq 0 ] && [ "$listed" -eq "$n" ] && pass "make -n lists each of the $n changed stamps" ||
    fail "make -n: status $rn, $listed of $n stamps listed: $(head -n 3 "$dir/dry")"
[ $rq -eq 1 ] && pass "make -q answers 1 with the settings changed" || fail "make -q answered $rq"
# A real make of the stamps alone, in a tree of its own: each holds its
# value, and an unchanged value is not remade.
clean_tree "$dir/tree" || { fail "no clean tree"; exit 1; }
# shellcheck disable=SC2086
(cd "$dir/tree" && user_make -s $stamps "$@") > "$dir/out" 2>&1 || fail "make of the stamps: $(tail -n 3 "$dir/out")"
bad=$(for v in $names; do [ "$(cat "$dir/tree/build/settings/$v")" = "$(probe "$v")" ] || echo "$v"; done)
[ -z "$bad" ] && [ -z "$(find "$dir" -name 'ran-*')" ] && pass "each stamp holds its value byte for byte, and none ran" ||
    fail "stamps that do not hold their value: $bad"
touch "$dir/stamp"; sleep 1
(cd "$dir/tree" && user_make -s $stamps "$@") > /dev/null 2>&1
again=$(find "$dir/tree/build/settings" -newer "$dir/stamp" | head -3)
[ -z "$again" ] && pass "unchanged values remake no stamp" || fail "remade with the same values: $again"
