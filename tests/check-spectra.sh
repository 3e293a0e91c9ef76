#!/bin/sh
# No power spectrum of the pipeline is aliased by its sampling: each is
# taken at a step whose Nyquist frequency pi / h is at least twice the
# highest linear frequency of its case's model (data/spectrum-step.sh),
# with the resolution of PSD_SEGMENT points at the case's own step.
# First data/spectrum-step.sh itself, on made-up runs: the least whole
# factor R that satisfies the bound, for a four-mode model whose last
# mode lies above the case's own Nyquist frequency (Figures 14-17's
# 0.05, fourth mode at 120.76) and for NM1, whose highest frequency is
# the mass's omega; a missing file is refused.  Then every spectrum of
# data/, against its case's frequencies and run.
. tests/lib.sh
made_up() { # FILE MODEL MODES OMEGA DT
    printf '# galerkin-integrate (made up)\n# model = %s  (made up)\n# modes = %s  (made up)\n# omega = %s  (made up)\n# dt_out = %s  (made up)\nt s tip\n0 0 0\n' \
        "$2" "$3" "$4" "$5" > "$1"
}
printf '# fem-frequencies (made up)\nn fem\n1 1.7587\n2 19.538\n3 60.470\n4 120.763\n' > "$dir/f.dat"
step() { BIN=$BIN sh data/spectrum-step.sh "$dir/n.dat" "$dir/f.dat" "$@"; }
made_up "$dir/n.dat" nm 4 3.5174 0.05
# pi R / 0.05 >= 2 x 120.763 first at R = 4 (pi 3 / 0.05 = 188.5 < 241.5 <= 251.3)
[ "$(step)" = 4 ] && [ "$(step step)" = 0.0125 ] &&
    pass "spectrum-step: a fourth mode at 120.76 above the Nyquist 62.8 of the step 0.05 asks a step four times finer, 0.0125" ||
    fail "spectrum-step: four modes at 0.05: factor $(step), step $(step step), want 4 and 0.0125"
made_up "$dir/n.dat" nm 2 3.5174 0.05
[ "$(step)" = 1 ] && pass "spectrum-step: two modes (19.5 under half of 62.8) keep the case's step" ||
    fail "spectrum-step: two modes at 0.05: factor $(step), want 1"
# NM1's beam mode is its first: the bound is the mass's omega, 5.8 (and
# at a step of 0.6, pi / 0.6 = 5.2 < 11.6 <= 3 pi / 0.6 = 15.7: R = 3)
made_up "$dir/n.dat" nm1 4 5.8176 0.02
[ "$(step)" = 1 ] && made_up "$dir/n.dat" nm1 4 5.8176 0.6 && [ "$(step)" = 3 ] &&
    pass "spectrum-step: NM1 is bounded by the mass's omega, not by the FEM's fourth mode" ||
    fail "spectrum-step: NM1: factor $(step) at 0.6, want 3"
BIN=$BIN sh data/spectrum-step.sh "$dir/none.dat" "$dir/f.dat" >"$dir/out" 2>"$dir/err"; rc=$?
[ "$rc" = 2 ] && grep -q "none.dat" "$dir/err" && pass "spectrum-step: a missing run is refused, naming it" ||
    fail "spectrum-step: a missing run: status $rc, $(cat "$dir/err")"

# The pipeline's spectra: each one's last omega is its Nyquist frequency.
checked=0
for f in data/*-psd-mass.dat data/*-psd-tip.dat; do
    [ -f "$f" ] || continue
    c=${f#data/}; c=${c%-psd-*.dat}
    top=$("$BIN/datum" "$f" omega last) h=$("$BIN/datum" "$f" '#dt')
    omega=$("$BIN/datum" "data/$c-numerical.dat" @omega) modes=$("$BIN/datum" "data/$c-numerical.dat" @modes)
    [ "$("$BIN/datum" "data/$c-numerical.dat" @model)" != nm1 ] || modes=1
    beam=$("$BIN/datum" "data/$c-frequencies.dat" fem "$modes")
    if awk -v top="$top" -v h="$h" -v w="$omega" -v b="$beam" 'BEGIN { m = w > b ? w : b
            d = top - 3.141592653589793 / h; if (d < 0) d = -d
            exit !(d <= 1e-9 * top && top >= 2 * m) }'; then
        checked=$((checked + 1))
    else
        fail "$f: its top omega is $top at the step $h, under twice its model's highest frequency max($omega, $beam)"
    fi
done
[ "$checked" -ge 8 ] && pass "the pipeline's $checked power spectra each reach at least twice their model's highest frequency" ||
    fail "only $checked power spectra checked"
