#!/bin/sh
# The recipes' own settings (SETTINGS: certificate scales, spans, windows,
# bands, lists), for every one of them without naming them (make
# settings-types lists each with its type):
#  - what is given to make is data: a value that would be code in a shell
#    or in make ('...'; touch FILE; echo '...', $(shell touch FILE)), or a
#    goal that would, is refused as make reads (exit 2, naming it), under
#    make -n, make -q and a real make: nothing runs, nothing is written;
#  - a value that is not of its setting's type (for each type, a value of
#    the kind the type excludes: a fraction for a count, a repeated or
#    halving list, a name given twice) is refused, naming the setting;
#  - a value of its type that differs from its stamp: make -n lists the
#    stamp and writes nothing, make -q answers 1, and a real make remakes
#    exactly the changed stamps, each holding its value byte for byte, and
#    none again when nothing changed;
#  - each setting's stamp is a prerequisite of an output (a setting that
#    changed an output without being its prerequisite would leave the
#    output stale).
SUITE=settings
. tests/lib.sh
# The work tree, not HEAD: make check tests the change being made.
: "${WORKTREE:=1}"
export WORKTREE
types=$(user_make -s settings-types) || { fail "make settings-types: $types"; exit 1; }
[ -n "$types" ] || { fail "make settings-types lists no setting"; exit 1; }
untyped=$(for t in $types; do [ -n "${t#*:}" ] || echo "${t%%:*}"; done)
[ -z "$untyped" ] && pass "each of the $(echo $types | wc -w) settings has a type" || fail "settings without a type: $untyped"
# A value of each type, and one the type excludes.
good() { case $1 in count) echo 7;; number) echo 0.5;; doubling) echo 2 4 8 16;; words) echo tip s;;
                    readings) echo nm-2 lagrangian-4;; assignments) echo tolerance_scale=0.5;; esac; }
bad_value() { case $1 in count) echo 4.5;; number) echo -1;; doubling) echo 1 2 4 4 8;; words) echo tip tip;;
                         readings) echo nm_2;; assignments) echo tolerance_scale=1 tolerance_scale=2;; esac; }

touch "$dir/stamp"; sleep 1
for t in $types; do
    v=${t%%:*} type=${t#*:}
    for value in "x'; touch $dir/ran-$v; echo '" "\$(shell touch $dir/ran-make-$v)" "$(bad_value "$type")"; do
        for mode in -n -q ""; do
            user_make $mode figures "$v=$value" > "$dir/out" 2>&1; rc=$?
            if [ $rc -ne 2 ] || ! grep -q "$v" "$dir/out"; then
                fail "$v='$value' (make $mode): status $rc, not refused by name: $(tail -n 2 "$dir/out")"; continue 2
            fi
        done
    done
    pass "$v ($type): code and a value of another type are refused by name under -n, -q and make"
done
user_make -n "fig01'; touch $dir/ran-goal; echo '" > "$dir/out" 2>&1; rc=$?
[ $rc -eq 2 ] && grep -q "the goal" "$dir/out" && pass "a goal that would be code is refused" ||
    fail "a goal that would be code: status $rc: $(tail -n 2 "$dir/out")"
ran=$(find "$dir" -name 'ran-*' | head -3)
written=$(find build data figures report -newer "$dir/stamp" ! -path 'build/fresh*' ! -path 'build/progress*' 2>/dev/null | head -5)
[ -z "$ran" ] && pass "no value ran as a command" || fail "a value ran as a command: $ran"
[ -z "$written" ] && pass "nothing was written while the values were refused" || fail "written: $written"

# Values of their types, all changed at once.
set --
stamps=
for t in $types; do v=${t%%:*}; set -- "$@" "$v=$(good "${t#*:}")"; stamps="$stamps build/settings/$v"; done
n=$(echo $types | wc -w)
touch "$dir/stamp"; sleep 1
# shellcheck disable=SC2086 # the stamps are words
user_make -n $stamps "$@" > "$dir/dry" 2>&1; rn=$?
user_make -q $stamps "$@" > /dev/null 2>&1; rq=$?
written=$(find build data figures report -newer "$dir/stamp" ! -path 'build/fresh*' 2>/dev/null | head -5)
listed=$(for s in $stamps; do grep -q "> $s.tmp" "$dir/dry" && echo "$s"; done | wc -l)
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
bad=$(for t in $types; do v=${t%%:*}; [ "$(cat "$dir/tree/build/settings/$v" 2>/dev/null)" = "$(good "${t#*:}")" ] || echo "$v"; done)
[ -z "$bad" ] && pass "each stamp holds its value byte for byte" || fail "stamps that do not hold their value: $bad"
touch "$dir/stamp"; sleep 1
(cd "$dir/tree" && user_make -s $stamps "$@") > /dev/null 2>&1
again=$(find "$dir/tree/build/settings" -newer "$dir/stamp" | head -3)
[ -z "$again" ] && pass "unchanged values remake no stamp" || fail "remade with the same values: $again"

# Each stamp is a prerequisite of an output: in make's database (make -p),
# a rule of data/, figures/ or report/ names it, as a file or through
# $(call setting,NAME).
user_make -pn figures report continuum histories readings > "$dir/db" 2>/dev/null
for t in $types; do
    v=${t%%:*}
    if grep -E "^(data|figures|report)/[^:]*:.*(build/settings/$v( |$)|setting,$v\))" "$dir/db" > /dev/null; then
        pass "$v: its stamp is a prerequisite of an output"
    else
        fail "$v: no output of data/, figures/ or report/ depends on its stamp"
    fi
done
