# Response figures 2-5 and 14-17 and a case's own (figures/case.gp),
# loaded by figNN.gp after make (figures/figures.mk) has set:
#   case     the case name: data/CASE-*.dat
#   parfile  its parameter file
#   paper    1 where tests/published.tsv has its published sigma, whose
#            solution (a) draws beside the matched one
# and the script:
#   part     "mass" (s - s_e) or "tip" (v(1, t))
#   heading  the figure's title line
#   bands    spectrogram panels: blank-separated "lo:hi" ranges of
#            omega / omega_1, one panel each; empty for one full panel
#   spectrum 1 to add the power-spectrum panel (Figures 14-17)
#   phases   1 to add the phase panel (Figures 2-5)
#   fine     1 to add, below the spectrogram at the case's window, one at
#            our finer window (data/CASE-spectrogram-PART-fine.dat)
#   fine_bands  its panels, as bands (default "0:4"): a line that the
#            claims measure there is drawn in a band of its own, on its
#            own colour scale
#   spectrum_top  the power spectrum's last omega / omega_1 (default 14)
#   mode_marks  1 to mark on the power spectrum the beam's frequencies
#            omega_n, n >= 2, of data/CASE-frequencies.dat (the FEM's),
#            that the claims of the lines' rise refer to
#   line_multiples  multiples j of omega_1 whose lines' power the claims
#            follow in time: a last panel draws it against t in both
#            windows (default none)
load "figures/style.gp"
# Histories are drawn from their envelopes (solvers/envelope.c): the band
# between the least and greatest sample of each time bin, which is what a
# dense oscillating line fills at this resolution.
run = "data/".case."-numerical.dat"
num = "data/".case."-numerical-envelope.dat"
pert = "data/".case."-perturbation-envelope.dat"
pub = "data/".case."-published-envelope.dat"
eq41 = "data/".case."-eq41-envelope.dat"
spec = "data/".case."-spectrogram-".part.".dat"
if (!exists("fine")) fine = 0
if (!exists("fine_bands")) fine_bands = "0:4"
if (!exists("spectrum_top")) spectrum_top = 14
if (!exists("mode_marks")) mode_marks = 0
if (!exists("line_multiples")) line_multiples = ""
nlines = words(line_multiples)
fine_panels = fine ? words(fine_bands) : 0
spec_fine = "data/".case."-spectrogram-".part."-fine.dat"
psd = "data/".case."-psd-".part.".dat"
match = "data/".case."-match.dat"
se = num(param(parfile, "se"))
# a file's values by name, through the project's one reader
header(file, key) = num(datum(file, "@".key))
result(file, key) = num(datum(file, "#".key))
w1 = header(run, "omega") / 2
# our sigma, matched to the numerical beat period, and the paper's, as
# tests/published.tsv lists it against the match file
paper = int(paper)
sigma = result(match, "sigma")
published = paper ? published_sigma(case, "published") : ""
nb = words(bands)

# The band of a history over one carrier period (figures/envelope.awk): the
# time bins are shorter than the carrier period in some cases, and a band
# drawn from each bin's own extremes would show moire bubbles.  The mass
# oscillates at omega = 2 omega_1, the tip at omega_1.
period = 2 * pi / (part eq "mass" ? 2 * w1 : w1)
band(file, column, offset) = sprintf("< awk -v lo=%s_min -v hi=%s_max -v period=%.17g -v offset=%.17g -f figures/envelope.awk %s", \
    column, column, period, offset, file)
pband = (part eq "mass" ? "s1" : "tip")   # the perturbation files' column
nband = (part eq "mass" ? "s" : "tip")    # the numerical file's, less s_e
offset = (part eq "mass" ? se : 0)

# stats keeps only the points inside the current ranges: it runs with
# both autoscaled, before each panel sets its own.
# All time panels span the time bins of the numerical run.
stats num using "t" name "T" nooutput
dt = (T_max - T_min) / (T_records - 1)
time_range = sprintf("set xrange [%.17g : %.17g]", T_min - dt / 2, T_max + dt / 2).narrow_xtics(T_max - T_min)
# (a) compares beat periods: where the run holds many beats it shows only
# the first few, so that the beats stay apart (a plotting choice)
shown = 6
tau = result(match, "tau_measured")
zoom = (T_max - T_min) > 2 * shown * tau
a_range = zoom ? sprintf("set xrange [%.17g : %.17g]", T_min - dt / 2, T_min + shown * tau).narrow_xtics(shown * tau) : time_range

# Layout: panels one above the other on fixed margins, so that their time
# axes line up, each with its letter (and key) in the gap above it and its
# tick labels in the gap below; the power spectrum is taller, for its
# decades.  Lengths in cm.
# A phone's copy (figures/style.gp) wraps the titles, stacks each key's
# entries, with room above the panel for them, gives the colour bars no
# name (their tick labels give the scale) and has fewer time ticks.
rows = 2 + phases + (nb > 0 ? nb : 1) + fine_panels + (nlines > 0)
# the lines panel names its curves below its axis
lines_label = "wide: our finer window; dashed: the case's".(zoom ? sprintf("; the first %d beats", shown) : "")
lines_label = wrapped(lines_label, 1)
title = wrapped(heading, 1)."\n".wrapped("(a) perturbation solution at ".(paper ? "two {/Symbol s}" : "the matched {/Symbol s}")." (lines) over the numerical band".(zoom ? sprintf(", its first %d beats", shown) : "")."; ".(phases ? "(b) its phases at the matched {/Symbol s}; " : "")."{/Symbol w}_1 = ".sprintf("%.6f", w1), 0.85)
# the power spectrum's axis names its method, in the gap below it, where
# the marks of the beam's frequencies cross no text
spectrum_label = spectrum ? wrapped(sprintf("{/Symbol w} / {/Symbol w}_1 (Welch, %d-point segments, {/Symbol D}t = %g)", \
    header(psd, "segment"), result(psd, "dt")), 1) : ""
# the rows of the keys of (a), (b) and the lines panel, and the room that
# a phone's take above each panel: its rows, above the letter's row
a_keys = paper ? 3 : 2; phase_keys = 4; line_keys = 1
key_room(rows) = narrow ? title_line * rows : 0
top = 1.6 + title_line * (breaks(title) - 1) + key_room(a_keys)
bottom = 1.3 + (nlines > 0 ? 0.6 + title_line * breaks(lines_label) : title_line * breaks(spectrum_label))
gap = narrow ? 1.7 : 1.2
weights = rows + 1.4 * spectrum
unit = (height - top - bottom - gap * (rows + spectrum - 1) - phases * key_room(phase_keys) - (nlines > 0) * key_room(line_keys)) / weights
set lmargin at screen 2.3 / width; set rmargin at screen 1 - (narrow ? 1.9 : 2.9) / width
cursor = top
# "eval place(h)": the next panel, h cm tall; then "cursor = cursor + h + gap"
place(h) = sprintf("set tmargin at screen %.5f; set bmargin at screen %.5f", 1 - cursor / height, 1 - (cursor + h) / height)
# "eval above(rows)": the key of a panel in the gap above its frame, its
# right end at the frame's, in one row (a phone's: in ROWS)
above(rows) = sprintf("set key at graph 1, screen 1 - (cursor - 0.08 - key_room(1)) / height right bottom vertical maxrows %d samplen 2 width -1", \
    narrow ? rows : 1)
# the time axis's name, right of its last tick label, where no panel has
# anything (the colour bars stand above the axis)
time_label = "set label 3 \"t\" at graph 1, graph 0 offset 3, -1 left front"
set multiplot title title
label = 0

# (a) The perturbation solution at our matched sigma and at the published
# one, as the outlines of their bands, over the numerical band (grey): the
# one that fits the numerical beats is the one that lies on its edge.
# The matched one is drawn wider, the published one over it: where the two
# coincide (Figure 2) both show, and where the matched one stays flat on
# the band's edge (Figure 16) it still shows.  One
# symmetric range for all three, with room above and below.
stats band(pert, pband, 0) using 2:3 name "PA" nooutput
if (paper) { stats band(pub, pband, 0) using 2:3 name "PB" nooutput } else { PB_min_x = 0; PB_max_y = 0 }
stats band(num, nband, offset) using 2:3 name "NB" nooutput
amp = 1.15 * larger(larger(larger(abs(PA_min_x), PA_max_y), larger(abs(PB_min_x), PB_max_y)), larger(abs(NB_min_x), NB_max_y))
if (phases) {
    stats pert using "phi1_min" name "P1" nooutput
    stats pert using "phi2_min" name "P2" nooutput
}
eval a_range; set yrange [-amp : amp]
eval place(unit); eval letter(label = label + 1); eval above(a_keys); eval time_label
set ylabel (part eq "mass" ? "s_1, s - s_e" : "v(1,t)")
if (paper) {
plot band(num, nband, offset) using 1:2:3 with filledcurves fc rgb "#c4c4c4" fs solid noborder title "numerical", \
     band(pert, pband, 0) using 1:3 with lines ls 2 lw 2.5 title sprintf("matched {/Symbol s} = %.4g", sigma), \
     band(pert, pband, 0) using 1:2 with lines ls 2 lw 2.5, \
     band(pub, pband, 0) using 1:3 with lines ls 3 title "published {/Symbol s} = ".published, \
     band(pub, pband, 0) using 1:2 with lines ls 3
} else {
plot band(num, nband, offset) using 1:2:3 with filledcurves fc rgb "#c4c4c4" fs solid noborder title "numerical", \
     band(pert, pband, 0) using 1:3 with lines ls 2 lw 2.5 title sprintf("matched {/Symbol s} = %.4g", sigma), \
     band(pert, pband, 0) using 1:2 with lines ls 2 lw 2.5
}
unset key
cursor = cursor + unit + gap

if (phases) {
    eval time_range
    cursor = cursor + key_room(phase_keys)
    eval place(unit); eval letter(label = label + 1)
    # scaled to the exact phases; eq. (41) is singular where xi = 2/3
    # and its spikes are clipped
    plo = P1_min < P2_min ? P1_min : P2_min
    phi = P1_max > P2_max ? P1_max : P2_max
    set yrange [plo - 0.2 * (phi - plo) - 0.1 : phi + 0.4 * (phi - plo) + 0.1]
    set ylabel "phase (rad)"; eval above(phase_keys)
    # a phase is slow beside a bin except at the spikes of (41): its band
    # is a line, drawn as its two edges
    plot pert using "t":"phi1_min" with lines ls 2 title "{/Symbol j}_1 exact", \
         pert using "t":"phi1_max" with lines ls 2, \
         pert using "t":"phi2_min" with lines ls 3 title "{/Symbol j}_2 exact", \
         pert using "t":"phi2_max" with lines ls 3, \
         eq41 using "t":"phi1_min" with lines ls 2 dt 2 title "{/Symbol j}_1 eq. (41)", \
         eq41 using "t":"phi1_max" with lines ls 2 dt 2, \
         eq41 using "t":"phi2_min" with lines ls 3 dt 2 title "{/Symbol j}_2 eq. (41)", \
         eq41 using "t":"phi2_max" with lines ls 3 dt 2
    unset key
    cursor = cursor + unit + gap
}

# the numerical response, on the amplitude range of (a), over the whole run
eval time_range; set yrange [-amp : amp]
eval place(unit); eval letter(label = label + 1)
set ylabel (part eq "mass" ? "s - s_e" : "v(1,t)")
plot band(num, nband, offset) using 1:2:3 with filledcurves ls 1 fs solid 0.7 noborder
cursor = cursor + unit + gap

# spectrograms: grey scale, darker is more power, logarithmic over four
# decades below each panel's own maximum (the harmonics are weak); what is
# weaker still takes the lightest grey, so that white is only where there
# are no data.  Each panel's frequency range is that of the bins whose
# centres lie in its band: their full height, and no more.
set palette positive defined (0 "#e2e2e2", 1 "#000000")
set colorbox vertical user origin graph 1.02, 0 size character 1.5, graph 1
set logscale cb; set format cb "10^{%T}"
if (!narrow) set cblabel "PSD (4 decades)" offset 1.5, 0
in_band(lo, hi) = (column("omega") / w1 >= lo && column("omega") / w1 <= hi)
half_bin = result(spec, "resolution_omega") / w1 / 2
set ylabel "{/Symbol w} / {/Symbol w}_1"; set ytics 0.5
# the panels: each band of the case's window, then our finer window's
panels = (nb > 0 ? nb : 1) + fine_panels
# each window's name above its panel's right end
window(file) = sprintf("%s %d × %d", file eq spec_fine && narrow ? "ours" : "window", header(file, "segments"), header(file, "segment")). \
    (narrow ? "" : " points".(file eq spec_fine ? ", ours" : ""))
window_at = narrow ? "graph 0, graph 1 left offset 2.6, character 0.6" : "graph 1, graph 1 right offset 0, character 0.6"
do for [b = 1 : panels] {
    file = b > (nb > 0 ? nb : 1) ? spec_fine : spec
    range = file eq spec_fine ? word(fine_bands, b - (nb > 0 ? nb : 1)) : (nb > 0 ? word(bands, b) : "0:4")
    lo = num(substr(range, 1, strstrt(range, ":") - 1))
    hi = num(substr(range, strstrt(range, ":") + 1, strlen(range)))
    set autoscale xy
    stats file using (in_band(lo, hi) ? column("psd") : NaN) name "BAND" nooutput
    stats file using (in_band(lo, hi) ? column("omega") / w1 : NaN) name "BIN" nooutput
    set cbrange [BAND_max * 1e-4 : BAND_max]
    eval time_range
    set yrange [larger(0, BIN_min - half_bin) : BIN_max + half_bin]
    eval place(unit); eval letter(label = label + 1)
    eval "set label 4 window(file) at ".window_at." front"
    plot file using "t":(column("omega") / w1):"psd" with image
    cursor = cursor + unit + gap
}
unset label 4
set autoscale y; set ytics autofreq
unset logscale cb; unset colorbox
unset label 3
if (spectrum) {
    eval place(1.4 * unit); eval letter(label = label + 1)
    set xlabel spectrum_label; set ylabel "PSD"
    # a tick every four decades
    set logscale y; set format y "10^{%T}"; set ytics 1e4; set mytics 4
    set xrange [0 : spectrum_top]; set xtics autofreq
    if (mode_marks) {
        freqs = "data/".case."-frequencies.dat"
        stats freqs using "fem" nooutput
        do for [n = 2 : STATS_records] {
            stats freqs every ::(n - 1)::(n - 1) using "fem" nooutput
            at = STATS_min / w1
            if (at < spectrum_top) {
                set arrow n from at, graph 0 to at, graph 1 nohead dt 2 lc rgb "#3366cc" back
                set label 10 + n sprintf("{/Symbol w}_%d", n) at at, graph 1 center offset 0, 0.7 textcolor rgb "#3366cc"
            }
        }
    }
    # a decade of room above the strongest line
    stats psd using (column("omega") / w1):"psd" name "PSD" nooutput
    set yrange [* : 10 * PSD_max_y]
    plot psd using (column("omega") / w1):"psd" with lines ls 1
    cursor = cursor + 1.4 * unit + gap + (nlines > 0 ? 0.5 + title_line * breaks(spectrum_label) : 0) # room for its axis's name
    unset arrow; do for [n = 12 : 30] { unset label n }
    unset logscale y; set ytics autofreq; set mytics default; unset xlabel
}
# The power of each line the claims follow, against t: in each window
# the bin nearest j omega_1 (as report-facts reads it), our finer
# window's wide and pale, the case's dashed over it, in the line's colour:
# where the two windows agree both show.
# Where (a) shows only the first beats, so does this panel, whose dips
# would otherwise be hairlines.
if (nlines > 0) {
    eval a_range; set autoscale y
    cursor = cursor + key_room(line_keys)
    eval place(unit); eval letter(label = label + 1); eval time_label; eval above(line_keys); set key width 1
    set logscale y; set format y "10^{%T}"; set ytics autofreq
    set ylabel "PSD at the line"
    set xlabel lines_label
    nearest(file, j) = (res = result(file, "resolution_omega"), floor(j * w1 / res + 0.5) * res)
    bin_of(file, j) = sprintf("abs(column(\"omega\") - %.17g) < %.17g", nearest(file, j), 1e-9 * nearest(file, j))
    lines_plot = ""
    do for [k = 1 : nlines] {
        j = int(word(line_multiples, k))
        name = (j == 1 ? "" : sprintf("%d", j))."{/Symbol w}_1"
        eval sprintf("set table $fine%d; plot spec_fine using \"t\":\"psd\" with table if (%s); unset table", k, bin_of(spec_fine, j))
        eval sprintf("set table $case%d; plot spec using \"t\":\"psd\" with table if (%s); unset table", k, bin_of(spec, j))
        lines_plot = lines_plot.(k > 1 ? ", " : "").sprintf("$fine%d using 1:2 with lines lc rgb \"%s\" lw 3 title \"%s\", $case%d using 1:2 with lines ls %d lw 1.5 dt 2", k, pale(k + 1), name, k, k + 1)
    }
    eval "plot ".lines_plot
}
unset multiplot
