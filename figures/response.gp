# Response figures 2-5 and 14-17, loaded by figNN.gp after it sets:
#   case     the case name: params/CASE.par, data/CASE-*.dat
#   part     "mass" (s - s_e) or "tip" (v(1, t))
#   heading  the figure's title line
#   bands    spectrogram panels: blank-separated "lo:hi" ranges of
#            omega / omega_1, one panel each; empty for one full panel
#   spectrum 1 to add the power-spectrum panel (Figures 14-17)
#   phases   1 to add the phase panel (Figures 2-5)
load "figures/style.gp"
# Histories are drawn from their envelopes (solvers/envelope.c): the band
# between the least and greatest sample of each time bin, which is what a
# dense oscillating line fills at this resolution.
run = "data/".case."-numerical.dat"
num = "data/".case."-numerical-envelope.dat"
pert = "data/".case."-perturbation-envelope.dat"
eq41 = "data/".case."-eq41-envelope.dat"
spec = "data/".case."-spectrogram-".part.".dat"
psd = "data/".case."-psd-".part.".dat"
parfile = "params/".case.".par"
se = real(param(parfile, "se"))
published = param(parfile, "sigma")
header(file, key) = real(system(sprintf("awk '$1 == \"#\" && $2 == \"%s\" && $3 == \"=\" {print $4; exit}' %s", key, file)))
result(file, key) = real(system(sprintf("awk '$2 == \"result\" && $3 == \"%s\" {print $5; exit}' %s", key, file)))
w1 = header(run, "omega") / 2
sigma = result("data/".case."-match.dat", "sigma")
nb = words(bands)
rows = 2 + phases + (nb > 0 ? nb : 1) + spectrum
set multiplot layout rows, 1 title heading."\n{/*0.85 perturbation at the matched {/Symbol s} = ".sprintf("%.4g", sigma)." (published ".published."); frequencies in units of {/Symbol w}_1 = ".sprintf("%.6f", w1)."}"
# wide enough for tick labels like -1x10^{-5} and the axis label
set lmargin 13; set rmargin 9
set ylabel (part eq "mass" ? "s_1" : "v(1,t)")
label = 0
panel(k) = "(".substr("abcdefgh", k, k).")"
# the panel letter above the frame's top-left corner, where it hides no data
set label 1 panel(label = label + 1) at graph 0, 1.06 left front
band = (part eq "mass" ? "s1" : "tip")
# The perturbation and the numerical response share one symmetric range,
# with room above and below the envelopes, so that they compare at a
# glance and neither touches the frame.
stats pert using (column(band."_min")) name "PA" nooutput
stats pert using (column(band."_max")) name "PB" nooutput
numband = (part eq "mass" ? "s" : "tip")
offset = (part eq "mass" ? se : 0)
stats num using (column(numband."_min") - offset) name "NA" nooutput
stats num using (column(numband."_max") - offset) name "NB" nooutput
big(a, b) = (a > b ? a : b)
amp_pert = 1.2 * big(abs(PA_min), abs(PB_max))
amp_num = 1.2 * big(abs(NA_min), abs(NB_max))
# Where one is 20 times the other (Figures 16-17: at the matched sigma the
# perturbation solution hardly exchanges energy), one range would show an
# empty panel: each keeps its own, and the panel says so.
ratio = amp_pert / amp_num
shared = (ratio > 0.05 && ratio < 20)
amp = shared ? big(amp_pert, amp_num) : amp_pert
set yrange [-amp : amp]
if (!shared) {
    set label 3 sprintf("its own scale: %.2g times the numerical amplitude", ratio) at graph 0.99, 0.955 right front font ",8"
}
plot pert using "t":(column(band."_min")):(column(band."_max")) with filledcurves ls 1 fs solid 0.7 noborder
if (phases) {
    set label 1 panel(label = label + 1)
    # scaled to the exact phases; eq. (41) is singular where xi = 2/3
    # and its spikes are clipped
    set autoscale y  # stats keeps only points inside the current ranges
    stats pert using "phi1_min" name "P1" nooutput
    stats pert using "phi2_min" name "P2" nooutput
    plo = P1_min < P2_min ? P1_min : P2_min
    phi = P1_max > P2_max ? P1_max : P2_max
    set yrange [plo - 0.2 * (phi - plo) - 0.1 : phi + 0.4 * (phi - plo) + 0.1]
    # the key below the panel, clear of the curves
    set ylabel "phase"; set key outside bottom center horizontal font ",8"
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
}
unset label 3
amp = shared ? amp : amp_num
set yrange [-amp : amp]
set label 1 panel(label = label + 1)
set ylabel (part eq "mass" ? "s - s_e" : "v(1,t)")
plot num using "t":(part eq "mass" ? column("s_min") - se : column("tip_min")):(part eq "mass" ? column("s_max") - se : column("tip_max")) \
     with filledcurves ls 1 fs solid 0.7 noborder
# spectrograms: grey scale, darker is more power, logarithmic over four
# decades below each panel's own maximum (the harmonics are weak), with
# its key at the right
set colorbox vertical user origin graph 1.02, 0 size character 1.5, graph 1
set logscale cb; set format cb "10^{%T}"; set cbtics font ",7"
in_band(lo, hi) = (column("omega") / w1 >= lo && column("omega") / w1 <= hi) ? column("psd") : NaN
set ylabel "{/Symbol w} / {/Symbol w}_1"
do for [b = 1 : (nb > 0 ? nb : 1)] {
    range = nb > 0 ? word(bands, b) : "0:4"
    lo = real(substr(range, 1, strstrt(range, ":") - 1))
    hi = real(substr(range, strstrt(range, ":") + 1, strlen(range)))
    set autoscale y  # stats keeps only points inside the current ranges
    stats spec using (in_band(lo, hi)) name "BAND" nooutput
    set cbrange [BAND_max * 1e-4 : BAND_max]
    set yrange [lo : hi]
    set label 1 panel(label = label + 1)
    if (b == (nb > 0 ? nb : 1) && !spectrum) { set xlabel "t" }
    plot spec using "t":(column("omega") / w1):"psd" with image
}
set autoscale y
unset logscale cb; unset colorbox
if (spectrum) {
    set label 1 panel(label = label + 1)
    set label 2 sprintf("Welch, %d-point segments", header(psd, "segment")) at graph 0.98, 0.9 right front font ",8"
    set xlabel "{/Symbol w} / {/Symbol w}_1"; set ylabel "PSD"
    set logscale y; set format y "10^{%T}"; set xrange [0 : 14]
    plot psd using (column("omega") / w1):"psd" with lines ls 1
}
unset multiplot
