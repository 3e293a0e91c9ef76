#!/bin/sh
# The source id of a program: the first 12 hex digits of the SHA-256 of
# the build flags, the SHA-256 of the core's sources and headers, and the
# program's own sources (for `tests`, the test sources), which every output
# of the program records in its first line.  OUT is rewritten only when
# the id changes, so that make rebuilds exactly what a change reaches
# (make reads OUT's time again after this runs).
# Usage: sh solvers/source-id.sh OUT FLAGS SOURCE...   (make's rule for OUT)
set -eu
out=$1 flags=$2
shift 2
core=$(cat solvers/core/*.c solvers/core/*.h | sha256sum)
id=$({ printf '%s\n%s\n' "$flags" "$core"; cat "$@"; } | sha256sum)
id=${id%"${id#????????????}"}
mkdir -p "$(dirname "$out")"
printf '%s\n' "$id" | cmp -s - "$out" 2>/dev/null && exit 0
printf '%s\n' "$id" > "$out.tmp.$$"
mv "$out.tmp.$$" "$out"
