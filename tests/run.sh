#!/bin/sh
# Runs every test and ends with the line "N passed, N failed"; each test's
# own line gives its time.
# Test binaries and scripts print one "PASS ..." or "FAIL ..." line a check.
# Usage: BIN=bin TESTBIN=build/release/tests sh tests/run.sh NAME...
# With COUNTS=FILE the totals are also appended to FILE.
: "${BIN:=bin}" "${TESTBIN:=build/release/tests}"
export BIN
log=$(mktemp)
trap 'rm -f "$log"' EXIT
status=0
for t in "$@"; do
    start=$(date +%s.%N)
    if [ -x "$TESTBIN/$t" ]; then
        "$TESTBIN/$t" >"$log" 2>&1
    elif [ "$t" = fuzz ]; then
        sh tests/fuzz.sh "$FUZZ_SECONDS" $FUZZERS >"$log" 2>&1
    else
        sh "tests/$t.sh" >"$log" 2>&1
    fi
    rc=$?
    grep -E '^FAIL' -A1 "$log" | grep -v '^--$'
    p=$(grep -c '^PASS' "$log"); f=$(grep -c '^FAIL' "$log")
    if [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then
        echo "FAIL $t exited with status $rc:"; tail -n 5 "$log"; f=1
    fi
    took=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
    echo "$t: $p passed, $f failed ($took s)"
    passed=$(( ${passed:-0} + p )); failed=$(( ${failed:-0} + f ))
done
echo "${passed:-0} passed, ${failed:-0} failed"
[ -n "$COUNTS" ] && echo "${passed:-0} ${failed:-0}" >> "$COUNTS"
[ "${failed:-0}" -eq 0 ]
