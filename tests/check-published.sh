#!/bin/sh
# Checks every row of tests/published.tsv against our outputs, at the
# precision printed in the paper.  A "reproduced" row must agree within its
# tolerance.  A "differs" row must differ by the difference it documents
# (its `documented` column, ours minus published, at the digits written
# there: within half a unit of its last digit), of a kind that says why (a
# slip of the paper, a property of the solver, a disagreement of the
# model), with a reason whose {{ }} values bin/datum can fill: if it now
# agrees, or differs by another amount, its reason is stale and the row
# must be revisited.  Prints one PASS/FAIL line a row.  With -t, prints the
# verdict table as Markdown instead (its quantities still to be filled by
# bin/datum -t).  PUBLISHED names another table (the tests' made-up ones).
table=${PUBLISHED:-tests/published.tsv}
mode=check
[ "$1" = "-t" ] && mode=table
if [ $mode = table ]; then
    # the status beside the id, so that a narrow screen shows both
    echo "| id | status | published | ours | difference | tolerance | source | quantity |"
    echo "|---|---|---|---|---|---|---|---|"
    words() { case $1 in slip) echo "differs: a slip of the paper";; solver) echo "differs: a property of the solver";;
              model) echo "differs: a disagreement of the model";; *) echo "$1";; esac; }
fi
# Fields split on a non-blank separator: tabs in IFS would merge empty fields.
us=$(printf '\037')
tail -n +2 "$table" | tr '\t' "$us" | while IFS=$us read -r id source quantity published digits tol status file column row reason kind printed documented class; do
    if ours=$("${BIN:-bin}/datum" "$file" "$column" "$row" 2>/dev/null); then :; else
        echo "FAIL $id: no value for column '$column' row $row in $file"; continue
    fi
    # The documented difference's half unit: of its last digit, in its
    # mantissa's decimals and its exponent.
    verdict=$(awk -v o="$ours" -v p="$published" -v t="$tol" -v d="$digits" -v doc="$documented" 'BEGIN {
        diff = o - p; within = (diff <= t && -diff <= t)
        as_doc = "none"
        if (doc != "") {
            n = split(doc, part, /[eE]/); dot = index(part[1], ".")
            half = 0.5 * 10 ^ ((n > 1 ? part[2] : 0) - (dot ? length(part[1]) - dot : 0))
            off = diff - doc; as_doc = (off <= half && -off <= half) ? "documented" : "undocumented"
        }
        printf "%s %.*f %+.2e %s\n", within ? "agrees" : "disagrees", d + 2, o, diff, as_doc }')
    set -- $verdict
    if [ $mode = table ]; then
        mark=$( [ "$status" = reproduced ] && echo '&#10004;' || echo '&#10008;')
        echo "| $id | <span class=\"status-$status\">$mark $(words "$kind")</span> | $published${printed:+ (printed $printed)} | $2 | $3 | $tol | $source | $quantity |"
        continue
    fi
    case "$status:$kind" in
    reproduced:reproduced|differs:slip|differs:solver|differs:model) ;;
    *) echo "FAIL $id: status '$status' with kind '$kind' (a difference is a slip, solver or model)";;
    esac
    if [ "$status" = differs ]; then
        printf '%s\n' "$reason" > "${TMPDIR:-/tmp}/reason.$$"
        "${BIN:-bin}/datum" -t "${TMPDIR:-/tmp}/reason.$$" >/dev/null 2>"${TMPDIR:-/tmp}/reason-err.$$" &&
            echo "PASS $id: its reason's values are all in the data" ||
            echo "FAIL $id: its reason: $(cat "${TMPDIR:-/tmp}/reason-err.$$")"
        rm -f "${TMPDIR:-/tmp}/reason.$$" "${TMPDIR:-/tmp}/reason-err.$$"
    fi
    case "$status:$1" in
    reproduced:agrees) echo "PASS $id: published $published, ours $2 (difference $3, tolerance $tol)";;
    differs:disagrees)
        case $4 in
        documented) echo "PASS $id: differs as documented: published $published, ours $2 (difference $3, documented $documented)";;
        none) echo "FAIL $id: a differing row with no documented difference (ours $2, difference $3)";;
        *) echo "FAIL $id: differs by $3, not by the documented $documented (ours $2): revisit its reason";;
        esac;;
    reproduced:disagrees) echo "FAIL $id: published $published, ours $2, difference $3 exceeds $tol";;
    differs:agrees) echo "FAIL $id: recorded as differing but now agrees (ours $2): revisit its status and reason";;
    *) echo "FAIL $id: unknown status '$status'";;
    esac
done
