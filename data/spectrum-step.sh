#!/bin/sh
# How finely a case's power spectra are sampled.  A history sampled at
# step h holds no frequency above pi / h (its Nyquist frequency): a
# line above it folds back below it, on top of the true lines.  At the
# case's own output step the beam's upper modes can lie above it (at
# 0.05 the fourth mode of Figures 14-17, near 69 omega_1, folds to near
# 2.8 omega_1), so the spectra are taken from a run of its own, at
# h = dt_out / R with R the least whole number for which pi / h is at
# least twice the model's highest linear frequency: the mass's omega, or
# the FEM frequency of its last beam mode (one for NM1).  The Welch
# segment is R times as many points, so that it spans the same time and
# the spectrum keeps its resolution.
# Prints R, or with `step` the step h (to 15 digits, which a decimal step
# such as 0.0125 keeps).
# Usage: sh data/spectrum-step.sh NUMERICAL FREQUENCIES [step]
#   NUMERICAL: the case's run (its @dt_out, @omega, @model, @modes);
#   FREQUENCIES: its data/CASE-frequencies.dat (column fem).
# Environment: BIN, where datum is.
set -eu
numerical=$1 frequencies=$2 what=${3:-factor}
datum() { "$BIN/datum" "$@" || exit 2; }
dt=$(datum "$numerical" @dt_out)
omega=$(datum "$numerical" @omega)
modes=$(datum "$numerical" @modes)
[ "$(datum "$numerical" @model)" != nm1 ] || modes=1
beam=$(datum "$frequencies" fem "$modes")
awk -v dt="$dt" -v omega="$omega" -v beam="$beam" -v what="$what" 'BEGIN {
    top = omega > beam ? omega : beam
    r = 1; while (3.141592653589793 * r / dt < 2 * top) r++
    if (what == "step") printf "%.15g\n", dt / r; else print r }'
