#!/bin/sh
# make check must leave the pipeline's outputs (data/, figures/, report/)
# as they were: `snapshot FILE` records every file's name, size and
# modification time; `compare FILE` checks them again, prints a PASS or
# FAIL line on standard error and "passed failed" counts on standard output.
list() { find data figures report -type f ! -name '*.tmp.*' -printf '%p %s %T@\n' | sort; }
case "$1" in
snapshot) list > "$2" ;;
compare)
    if list | cmp -s - "$2"; then
        echo "PASS make check left data/, figures/ and report/ as they were" >&2; echo "1 0"
    else
        echo "FAIL make check changed the pipeline's outputs:" >&2
        list | diff "$2" - | head -n 10 >&2; echo "0 1"
    fi ;;
*) echo "usage: $0 snapshot|compare FILE" >&2; exit 2 ;;
esac
