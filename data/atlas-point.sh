#!/bin/sh
# One atlas point, certified by construction: atlas-point compares the
# point's run with its certificate's two runs (STEM.run.dat, .tight.dat,
# .second.dat, which make has made); when they disagree, the three runs
# are made again with every tolerance a tenth of what it was, and compared
# again, while the run's rtol stays above FLOOR.  No run's rtol goes below
# FLOOR: there the certificate's runs are clamped to it, so the last
# certificate is a run at ten times the floor against two at the floor.
# The point file is the last comparison, whose rtol result says which
# tolerance certified it (or, at the floor, failed to); the refined runs
# are removed.
# Usage: sh data/atlas-point.sh OUT PAR STEM
# Environment: BIN, LAUNCH, COLUMNS (the runs' columns), TIGHT and SECOND
# (the certificate's settings, as CERTIFICATE_TIGHT and _SECOND), FLOOR.
out=$1 par=$2 stem=$3
try=$out.try
trap 'rm -f "$try" "$stem".refined.*' EXIT
trap 'exit 1' HUP INT TERM
rtol=$(sed -n 's/^rtol *= *//p' "$par")
[ -n "$rtol" ] || { echo "atlas-point.sh: $par: no rtol line" >&2; exit 2; }

compare() { # RUN TIGHT SECOND
    $LAUNCH "$BIN"/atlas-point -q -o "$try" "$par" in="$1" certify="$2,$3"
}
certified() { [ "$("$BIN"/datum "$try" '#certified')" = 1 ]; }
# SETTINGS with its tolerance_scale (1 if none) times FACTOR, but never
# taking rtol below FLOOR.
scaled() { # FACTOR SETTINGS...
    factor=$1
    shift
    printf '%s\n' "$@" | awk -v f="$factor" -v rtol="$rtol" -v floor="$FLOOR" '
        sub(/^tolerance_scale=/, "") { scale = $0; next }
        { print }
        END { s = (scale == "" ? 1 : scale) * f; if (rtol * s < floor) s = floor / rtol
              printf "tolerance_scale=%.15g\n", s }'
}
integrate() { # FILE FACTOR SETTINGS...
    file=$1 factor=$2
    shift 2
    # shellcheck disable=SC2046 # the settings are words by design
    $LAUNCH "$BIN"/galerkin-integrate -q -o "$file" "$par" columns="$COLUMNS" $(scaled "$factor" "$@")
}

compare "$stem.run.dat" "$stem.tight.dat" "$stem.second.dat" || exit
k=0
while ! certified; do
    k=$((k + 1)) factor=$(awk -v k=$k 'BEGIN { printf "%.15g", 10 ^ -k }')
    awk -v r="$rtol" -v f="$factor" -v floor="$FLOOR" 'BEGIN { exit !(r * f > floor * 1.000001) }' || break
    # shellcheck disable=SC2086 # likewise
    integrate "$stem.refined.run.dat" "$factor" &&
        integrate "$stem.refined.tight.dat" "$factor" $TIGHT &&
        integrate "$stem.refined.second.dat" "$factor" $SECOND &&
        compare "$stem.refined.run.dat" "$stem.refined.tight.dat" "$stem.refined.second.dat" || exit
done
mv "$try" "$out"
