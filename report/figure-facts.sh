#!/bin/sh
# The numbers that decide the report's figure verdicts, computed from the
# data that the figures draw, as "# result NAME = VALUE" lines for
# bin/datum (report/judgements/ reads them).  Each block below is one
# check of a claim the paper makes for a figure; its comment says what it
# measures.  Usage: sh report/figure-facts.sh > data/figure-facts.dat
set -eu
. report/lookup.sh
echo "# figure-facts (report/figure-facts.sh)"
result() { printf '# result %s = %s\n' "$1" "$2"; }

# The sweeps hold one block of rows per mass, in increasing m.  Per block:
# the width of the swept range where xi3 - xi2 exceeds a half (strong
# coupling, Figures 6-7), the least xi3 - xi2 at the ends of the sweep,
# whether the width grows with m, and the sweep's ends.
coupling() { # file prefix
    awk -v p="$2" '
    function finish() { if (m == "") return; w = hi - lo; width[++k] = (seen ? w : 0); seen = 0 }
    /^#/ || NF == 0 { next }
    !h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next }
    $(c["m"]) != m { finish(); m = $(c["m"]) }
    {   g = $(c["xi3"]) - $(c["xi2"]); x = $(c["sigma"])
        if (g > 0.5) { if (!seen) lo = x; hi = x; seen = 1 }
        # the ends of the sweep, keyed by their text (a number would be
        # rounded to CONVFMT as a subscript)
        if (xmin == "" || x < xmin + 0) { xmin = x; kmin = x "" }
        if (xmax == "" || x > xmax + 0) { xmax = x; kmax = x "" }
        key = x ""  # (not a[k] = (k in a) ... : the target exists before the test)
        if (!(key in lo_g) || g < lo_g[key]) lo_g[key] = g
        if (!(key in hi_g) || g > hi_g[key]) hi_g[key] = g }
    END { finish(); grow = 1; for (i = 2; i <= k; i++) if (width[i] <= width[i - 1]) grow = 0
        e = lo_g[kmin] < lo_g[kmax] ? lo_g[kmin] : lo_g[kmax]
        emax = hi_g[kmin] > hi_g[kmax] ? hi_g[kmin] : hi_g[kmax]
        printf "# result %s_width_first = %.3g\n# result %s_width_last = %.3g\n", p, width[1], p, width[k]
        printf "# result %s_widths_grow = %d\n# result %s_edge_gap_min = %.3g\n# result %s_edge_gap_max = %.3g\n", p, grow, p, e, p, emax
        printf "# result %s_sweep_end = %.3g\n", p, xmax }' "$1"
}
coupling data/pm1-sigma-beam.dat fig06
coupling data/pm1-sigma-mass.dat fig07

# Figure 8: p2min's floor as a fraction of p20, its value at the clamp end,
# and the (s_e, next heavier m) pairs where p1max does not fall with m.
p20=$("$DATUM" data/pm1-se-beam.dat @p20)
awk -v p20="$p20" '
    /^#/ || NF == 0 { next }
    !h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next }
    {   se = $(c["se"]) ""; v = $(c["p2min"]); a = $(c["p1max"])
        if (floor == "" || v < floor + 0) floor = v
        if (semin == "" || se + 0 < semin + 0) semin = se
        if ((se in last) && a >= last[se]) bad++
        if (se in last) pairs++
        last[se] = a; if (!(se in clamp) || v < clamp[se]) clamp[se] = v }
    END { printf "# result fig08_p2min_floor = %.3g\n# result fig08_p2min_clamp = %.4g\n", floor / p20, clamp[semin] / p20
          printf "# result fig08_p1max_not_falling = %d\n# result fig08_pairs = %d\n", bad, pairs }' data/pm1-se-beam.dat

# Figure 9: where p1min first falls below half of p10, for the lightest and
# the heaviest mass.
p10=$("$DATUM" data/pm1-se-mass.dat @p10)
awk -v p10="$p10" '
    /^#/ || NF == 0 { next }
    !h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next }
    $(c["m"]) != m { m = $(c["m"]); k++; found = 0 }
    !found && $(c["p1min"]) < p10 / 2 { drop[k] = $(c["se"]); found = 1 }
    END { printf "# result fig09_drop_first = %.3g\n# result fig09_drop_last = %.3g\n", drop[1], drop[k] }' data/pm1-se-mass.dat

# Figure 10: the sigma of tau_b's maximum (the largest |sigma| over the
# masses) and the steps of tau_b that rise away from it.
awk '
    /^#/ || NF == 0 { next }
    !h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next }
    $(c["m"]) != m { if (m != "") done(); m = $(c["m"]); n = 0 }
    { n++; x[n] = $(c["sigma"]); t[n] = $(c["tau_b"]) }
    function done(   i, at) { at = 1; for (i = 2; i <= n; i++) if (t[i] > t[at]) at = i
        if (x[at] < 0 ? -x[at] > far : x[at] > far) far = x[at] < 0 ? -x[at] : x[at]
        for (i = 2; i <= n; i++) if ((i <= at && t[i] < t[i - 1]) || (i > at && t[i] > t[i - 1])) bad++ }
    END { done(); printf "# result fig10_peak_sigma = %.3g\n# result fig10_steps_away = %d\n", far, bad }' data/pm1-sigma-beam.dat

# Figure 11: the distance between tau_b's two peaks (its largest value for
# sigma < 0 and for sigma > 0), for the lightest and heaviest mass, and
# whether it grows with m.
awk '
    /^#/ || NF == 0 { next }
    !h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next }
    $(c["m"]) != m { if (m != "") done(); m = $(c["m"]); ln = ""; rn = "" }
    {   x = $(c["sigma"]); t = $(c["tau_b"])
        if (x < 0 && (ln == "" || t > ln)) { ln = t; lx = x }
        if (x > 0 && (rn == "" || t > rn)) { rn = t; rx = x } }
    function done() { sep[++k] = rx - lx }
    END { done(); grow = 1; for (i = 2; i <= k; i++) if (sep[i] <= sep[i - 1]) grow = 0
        printf "# result fig11_separation_first = %.3g\n# result fig11_separation_last = %.3g\n# result fig11_separation_grows = %d\n", sep[1], sep[k], grow }' data/pm1-sigma-mass.dat

# Figures 12-13: per mass, whether tau_b has a minimum before the end of
# the sweep and how far it rises after it (the paper: tau_b decreases
# towards the free end); Figure 13 also the s_e of the peak near the clamp.
tail_rise() { # file prefix
    awk -v p="$2" '
    /^#/ || NF == 0 { next }
    !h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next }
    $(c["m"]) != m { if (m != "") done(); m = $(c["m"]); n = 0 }
    { n++; s[n] = $(c["se"]); t[n] = $(c["tau_b"]) }
    function done(   i, lo, top) { top = 1; for (i = 2; i <= n; i++) if (t[i] > t[top]) top = i
        lo = top; for (i = top; i <= n; i++) if (t[i] < t[lo]) lo = i
        k++; if (lo < n) { rising++; r = t[n] / t[lo] - 1; if (r > rise) rise = r
                           if (least_lo == "" || s[lo] < least_lo) least_lo = s[lo]
                           if (s[lo] > least_hi) least_hi = s[lo] }
        peak[k] = s[top] }
    END { done(); printf "# result %s_masses = %d\n# result %s_rising = %d\n# result %s_rise = %.3g\n", p, k, p, rising, p, rise
          printf "# result %s_peak_first = %.3g\n# result %s_peak_last = %.3g\n# result %s_end = %.3g\n", p, peak[1], p, peak[k], p, s[n]
          printf "# result %s_least_from = %.3g\n# result %s_least_to = %.3g\n", p, least_lo, p, least_hi }' "$1"
}
tail_rise data/pm1-se-beam.dat fig12
tail_rise data/pm1-se-mass.dat fig13

# Figures 14-17: the power spectrum's largest value within 0.3 omega_1 of
# each multiple k omega_1 up to the panel's end; the weakest margin by
# which the even (mass) or odd (tip) multiples stand above their
# neighbours, and the line at 11 omega_1 relative to the one at omega_1.
lines() { # psd case parity(0 even, 1 odd) prefix
    w1=$(awk -v w="$("$DATUM" "data/$2-numerical.dat" @omega)" 'BEGIN { printf "%.17g", w / 2 }')
    awk -v w1="$w1" -v parity="$3" -v p="$4" -v K=13 '
    /^#/ || NF == 0 { next }
    !h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next }
    {   r = $(c["omega"]) / w1; k = int(r + 0.5)
        if (k >= 1 && k <= K + 1 && r - k < 0.3 && k - r < 0.3 && $(c["psd"]) > P[k]) P[k] = $(c["psd"]) }
    END { margin = ""
        for (k = 1; k <= K; k++) if (k % 2 == parity) {
            n = (k > 1 && P[k - 1] > P[k + 1]) ? P[k - 1] : P[k + 1]
            if (margin == "" || P[k] / n < margin) margin = P[k] / n }
        printf "# result %s_margin = %.3g\n# result %s_line11 = %.3g\n# result %s_multiples = %d\n", p, margin, p, P[11] / P[1], p, K }' "$1"
}
# The figures with a power spectrum are those that report/figures.tsv
# lists with one; FIGURE_CASES (FIGURE=CASE ...) names their cases.
tail -n +2 report/figures.tsv | while IFS='	' read -r fig inputs caption; do
    for f in $inputs; do
        case $f in
        *-psd-mass.dat) part=mass parity=0;;
        *-psd-tip.dat) part=tip parity=1;;
        *) continue;;
        esac
        c=$(case_of_figure "$fig")
        [ -n "$c" ] || { echo "report/figure-facts.sh: $fig: no case draws it (FIGURE_CASES)" >&2; exit 1; }
        lines "data/$c-psd-$part.dat" "$c" "$parity" "$fig"
    done
done
