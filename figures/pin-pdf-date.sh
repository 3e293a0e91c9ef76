#!/bin/sh
# Cairo stamps each PDF with its creation time.  Overwrite the digits of the
# date in place (same length, so the xref offsets stay valid) to make reruns
# byte-identical.
set -eu
for f in "$@"; do
    LC_ALL=C sed -i -E 's/\/CreationDate \(D:[0-9]{14}/\/CreationDate (D:20000101000000/' "$f"
done
