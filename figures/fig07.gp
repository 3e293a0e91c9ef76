# Figure 7. Roots, 1:2 IR, s_e = 0.5, s10 = 0.03, vt0 = 0.00001:
# (a) xi1, (b) xi2, (c) xi3 against sigma, one curve per m.
width = 16; height = 15
load "figures/style.gp"
file = "data/pm1-sigma-mass.dat"
masses = param("params/pm1-sigma-mass.par", "m_list")
N = words(masses)
eval stack(3, "Figure 7. Roots, mass-started (s_{10} = 0.03, v_{t0} = 10^{-5}, s_e = 0.5)")
# xi1 is zero near exact tuning and falls as far as -43 for the lightest
# mass, which on a linear axis flattens the others: (a) draws -xi1 on a
# log axis, where each mass's curve shows (a plotting choice), down to
# its least, so that its fall towards zero near exact tuning shows; the
# masses' colours named above its frame, since no part of it is free for
# a key
set label 2 sprintf((narrow ? "" : "colour: ")."m = %s (red) to %s (violet)", word(masses, 1), word(masses, N)) at graph 1, graph 1 right offset 0, character 0.6 front
set ylabel "-{/Symbol x}_1 (log scale)"; eval letter(1)
set logscale y; set yrange [*:100]; set ytics 1e3; set format y "10^{%T}"
plot for [i = 1:N] file using "sigma":(-pick("m", num(word(masses, i)), "xi1")) \
     @curve lc rgb ramp(i, N)
unset label 2; unset logscale y; set yrange [*:*]; set ytics autofreq; set format y "%h"
set ylabel "{/Symbol x}_2"; eval letter(2)
plot for [i = 1:N] file using "sigma":(pick("m", num(word(masses, i)), "xi2")) @curve lc rgb ramp(i, N)
set ylabel "{/Symbol x}_3"; eval letter(3); set xlabel "{/Symbol s}"
set format y "%g"
plot for [i = 1:N] file using "sigma":(pick("m", num(word(masses, i)), "xi3")) @curve lc rgb ramp(i, N)
unset multiplot
