#!/bin/sh
# A certified measurement, by construction: PROGRAM (sigma-match or
# atlas-point) measures RUN with the certificate of TIGHT and SECOND, the
# same run at tighter tolerances and with the second integrator, which
# make has made.  When they disagree, the three runs are made again with
# every tolerance a tenth of what it was, and measured again, while the
# run's rtol stays above FLOOR.  No run's rtol goes below FLOOR: there the
# certificate's runs are clamped to it, so the last certificate is a run
# at ten times the floor against two at the floor.  OUT is the last
# measurement, whose rtol result says which tolerance certified it (or,
# at the floor, failed to); the refined runs are removed.
# Where PAR gives t_max (an atlas's point), a run too short for a beat
# period (no measured beat, t_end below t_max) is first made longer, twice
# its span at a time up to t_max, so that a beat inside t_max is reported.
# Usage: sh data/certified.sh PROGRAM OUT PAR RUN TIGHT SECOND [ARG...]
#   ARG: galerkin-integrate's arguments for a refined run beside PAR.
# Environment: BIN, LAUNCH, CERTIFICATE_TIGHT and CERTIFICATE_SECOND (the
# certificate's settings, data/cases.mk), FLOOR.
set -eu
: "${LAUNCH=}"
program=$1 out=$2 par=$3 run=$4 tight=$5 second=$6
shift 6
# The temporaries' names are fixed, since the refined runs' names are
# recorded in the measurement's header: two makes of one measurement at
# once take turns instead (flock on OUT.lock, in build/locks/), and each
# makes the whole of its own.
lock=build/locks/$(printf '%s' "$out" | tr '/' '_').lock
mkdir -p build/locks && exec 9> "$lock" && flock 9 || exit 2
try=$out.try
# Under the lock, a try or refined run already here is what a killed
# measurement left (kill -9 runs no trap): never read, removed.
rm -f "$try" "$out".refined-*
trap 'rm -f "$try" "$out".refined-*' EXIT
trap 'exit 1' HUP INT TERM
rtol=$("$BIN"/datum "$run" '#rtol') || exit 2
t_max=$(sed -n 's/^t_max *= *//p' "$par")

measure() { # RUN TIGHT SECOND
    $LAUNCH "$BIN/$program" -q -o "$try" "$par" in="$1" certify="$2,$3"
}
certified() { [ "$("$BIN"/datum "$try" '#certified')" = 1 ]; }
# The tolerance_scale of SETTINGS (1 if none) times FACTOR, but never
# taking rtol below FLOOR, as an argument; the other settings as they are.
scaled() { # FACTOR SETTINGS...
    by=$1
    shift
    printf '%s\n' "$@" | awk -v f="$by" -v rtol="$rtol" -v floor="$FLOOR" '
        sub(/^tolerance_scale=/, "") { scale = $0; next }
        NF { print }
        END { s = (scale == "" ? 1 : scale) * f; if (rtol * s < floor) s = floor / rtol
              printf "tolerance_scale=%.15g\n", s }'
}
span= # t_end=..., once a run has been made longer
# (sh has no local variables: the functions' own are named apart from the
# loops' factor and t.)
integrate() { # FILE FACTOR SETTINGS (words) ARG...
    file=$1 run_by=$2 settings=$3
    shift 3
    # shellcheck disable=SC2046,SC2086 # the settings and span are words by design
    $LAUNCH "$BIN"/galerkin-integrate -q -o "$file" "$par" "$@" $span $(scaled "$run_by" $settings)
}
again() { # FACTOR ARG...: the three runs and their measurement
    again_by=$1
    shift
    integrate "$out.refined-run" "$again_by" "" "$@" &&
        integrate "$out.refined-tight" "$again_by" "$CERTIFICATE_TIGHT" "$@" &&
        integrate "$out.refined-second" "$again_by" "$CERTIFICATE_SECOND" "$@" &&
        measure "$out.refined-run" "$out.refined-tight" "$out.refined-second"
}

measure "$run" "$tight" "$second" || exit
while [ -n "$t_max" ] && [ "$("$BIN"/datum "$try" '#measured')" = 0 ]; do
    t=$("$BIN"/datum "$try" '#t_end')
    awk -v t="$t" -v m="$t_max" 'BEGIN { exit !(t < 0.999999 * m) }' || break
    span=t_end=$(awk -v t="$t" -v m="$t_max" 'BEGIN { printf "%.17g", 2 * t < m ? 2 * t : m }')
    again 1 "$@" || exit
done
k=0
while ! certified; do
    k=$((k + 1)) factor=$(awk -v k=$k 'BEGIN { printf "%.15g", 10 ^ -k }')
    awk -v r="$rtol" -v f="$factor" -v floor="$FLOOR" 'BEGIN { exit !(r * f > floor * 1.000001) }' || break
    again "$factor" "$@" || exit
done
mv "$try" "$out"
