#!/bin/sh
# Runs each libFuzzer target for SECONDS on its corpus, then replays every
# input that ever crashed one (tests/fuzz/regressions/TARGET-*).  One PASS
# or FAIL line a run.  Usage: sh tests/fuzz.sh SECONDS TARGET...
seconds=$1; shift
log=$(mktemp)
trap 'rm -f "$log"' EXIT
for f in "$@"; do
    corpus=tests/fuzz/corpus-${f#fuzz-}
    work=build/fuzz/$f.corpus
    mkdir -p "$work"
    if [ ! -x build/fuzz/$f ]; then
        echo "FAIL $f: build/fuzz/$f is not built"
        continue
    fi
    if build/fuzz/$f -max_total_time="$seconds" -detect_leaks=0 -timeout=5 \
        -close_fd_mask=2 -artifact_prefix="tests/fuzz/regressions/$f-" \
        "$work" "$corpus" >"$log" 2>&1; then
        echo "PASS $f: $(grep -o 'Done [0-9]* runs' "$log") in ${seconds} s, no crash"
    else
        echo "FAIL $f: crashed; the input is kept in tests/fuzz/regressions:"
        grep -E 'ERROR|SUMMARY|Test unit' "$log" | head -5 | sed 's/^/     /'
    fi
    for crash in tests/fuzz/regressions/"$f"-*; do
        [ -e "$crash" ] || continue
        if build/fuzz/$f "$crash" >"$log" 2>&1; then
            echo "PASS $f replays $crash"
        else
            echo "FAIL $f still crashes on $crash"
        fi
    done
done
