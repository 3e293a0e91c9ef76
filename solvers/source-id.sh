#!/bin/sh
# The source id of each program: the first 12 hex digits of the SHA-256 of
# the build flags, the SHA-256 of the core's sources and headers, and the
# program's source (for `tests`, the test sources), which every output of the program
# records in its first line.  DIR/id/NAME.id is rewritten only when the id
# changes, and DIR/flags.stamp only when the flags do, so that make
# rebuilds exactly what a change reaches.
# Usage: sh solvers/source-id.sh DIR FLAGS NAME...   (make runs it as it
# reads the Makefile)
dir=$1 flags=$2
shift 2
mkdir -p "$dir/id" || exit 1
update() { # FILE CONTENT
    printf '%s\n' "$2" | cmp -s - "$1" || printf '%s\n' "$2" > "$1"
}
update "$dir/flags.stamp" "$flags"
core=$(cat solvers/core/*.c solvers/core/*.h | sha256sum)
for name; do
    case $name in
    tests) own="tests/*.c tests/*.h" ;;
    *) own=solvers/$name.c ;;
    esac
    # shellcheck disable=SC2086
    id=$({ printf '%s\n%s\n' "$flags" "$core"; cat $own; } | sha256sum)
    update "$dir/id/$name.id" "${id%"${id#????????????}"}"
done
