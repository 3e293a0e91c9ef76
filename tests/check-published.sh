#!/bin/sh
# Checks every row of tests/published.tsv against our outputs, at the
# precision printed in the paper.  A "reproduced" row must agree within its
# tolerance.  A "differs" row must differ by the difference it documents
# (its `documented` column, ours minus published, at the digits written
# there: within half a unit of its last digit), of a kind that says why
# (the kinds and their words are solvers/core/published.c's), with a
# reason whose {{ }} values bin/datum can fill: if it now agrees, or
# differs by another amount, its reason is stale and the row must be
# revisited.  Whether a row agrees, and whether its difference is
# the documented one, is decided by bin/report-facts (claims=none: the
# published rows alone), the rule the report states; this script compares
# those decisions with the row's status.  Prints one PASS/FAIL line a row.
# With -t, prints the verdict table as Markdown instead (its quantities
# still to be filled by bin/datum -t).  PUBLISHED names another table (the
# tests' made-up ones).
table=${PUBLISHED:-tests/published.tsv}
DATUM=${BIN:-bin}/datum
mode=check
[ "${1-}" = "-t" ] && mode=table
facts=${TMPDIR:-/tmp}/published-facts.$$
reason=${TMPDIR:-/tmp}/reason.$$
trap 'rm -f "$facts" "$reason" "$reason.err"' EXIT
if ! "${BIN:-bin}/report-facts" -q -o "$facts" claims=none published="$table" 2> "$reason.err"; then
    echo "FAIL published: $(cat "$reason.err")"
    exit 0
fi
fact() { "$DATUM" "$facts" "$1"; }
if [ $mode = table ]; then
    # the status and what the id stands for beside it, so that a narrow
    # screen shows them first
    echo "| id | status | quantity | published | ours | difference | tolerance | source |"
    echo "|---|---|---|---|---|---|---|---|"
    words() { [ "$1" = reproduced ] && echo "$1" || echo "differs: $(fact "@kind_$1")"; }
fi
r=0 rows=$(fact '#published_rows')
while [ "$r" -lt "$rows" ]; do
    r=$((r + 1))
    cell() { "$DATUM" "$table" "$1" "$r"; }
    id=$(cell id) status=$(cell status) kind=$(cell kind) published=$(cell published) tol=$(cell tolerance)
    ours=$(fact "@${id}_ours_printed") diff=$(fact "@${id}_difference_printed")
    if [ $mode = table ]; then
        printed=$(cell printed)
        mark=$( [ "$status" = reproduced ] && echo '&#10004;' || echo '&#10008;')
        echo "| $id | <span class=\"status-$status\">$mark $(words "$kind")${printed:+, once a garbled digit is read}</span> | $(cell quantity) | $published${printed:+ (printed $printed)} | $ours | $diff | $tol | $(cell source) |"
        continue
    fi
    case "$status:$kind" in
    reproduced:reproduced) ;;
    differs:*) case " $(fact @kinds) " in *" $kind "*) ;; *) echo "FAIL $id: kind '$kind' is none of $(fact @kinds)";; esac;;
    *) echo "FAIL $id: status '$status' with kind '$kind' (a difference is one of $(fact @kinds))";;
    esac
    if [ "$status" = differs ]; then
        cell reason > "$reason"
        "$DATUM" -t "$reason" >/dev/null 2>"$reason.err" &&
            echo "PASS $id: its reason's values are all in the data" ||
            echo "FAIL $id: its reason: $(cat "$reason.err")"
    fi
    case "$status:$(fact "@${id}_agrees")" in
    reproduced:yes) echo "PASS $id: published $published, ours $ours (difference $diff, tolerance $tol)";;
    differs:no)
        case $(fact "@${id}_documented") in
        documented) echo "PASS $id: differs as documented: published $published, ours $ours (difference $diff, documented $(cell documented))";;
        none) echo "FAIL $id: a differing row with no documented difference (ours $ours, difference $diff)";;
        *) echo "FAIL $id: differs by $diff, not by the documented $(cell documented) (ours $ours): revisit its reason";;
        esac;;
    reproduced:no) echo "FAIL $id: published $published, ours $ours, difference $diff exceeds $tol";;
    differs:yes) echo "FAIL $id: recorded as differing but now agrees (ours $ours): revisit its status and reason";;
    *) echo "FAIL $id: unknown status '$status'";;
    esac
done
