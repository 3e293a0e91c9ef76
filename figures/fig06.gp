# Figure 6. Roots, 1:2 IR, s_e = 0.5, s10 = 0.00001, vt0 = 0.1:
# (a) xi1, (b) xi2, (c) xi3 against sigma, one curve per m; and ours, (d),
# xi3 - xi2 over the sweep that decides the claim of their meeting
# (report-facts' rule roots_meet), out to where the analysis ends, with
# the gap at which they meet and the bound of small detuning.
width = 16; height = 20
load "figures/style.gp"
file = "data/pm1-sigma-beam.dat"
masses = param("params/pm1-sigma-beam.par", "m_list")
N = words(masses)
# a phone's copy names (d)'s bounds below it, under its axis's name
if (narrow) stack_bottom = stack_bottom + 2 * title_line + 0.2
eval stack(4, "Figure 6. Roots, beam-started (s_{10} = 10^{-5}, v_{t0} = 0.1, s_e = 0.5)")
# the key in the empty middle of (a), below the cusp at sigma = 0
set key center bottom
set ylabel "{/Symbol x}_1"; eval letter(1)
plot for [i = 1:N] file using "sigma":(pick("m", num(word(masses, i)), "xi1")) \
     @curve lc rgb ramp(i, N) title "m = ".word(masses, i)
unset key
set ylabel "{/Symbol x}_2"; eval letter(2)
plot for [i = 1:N] file using "sigma":(pick("m", num(word(masses, i)), "xi2")) @curve lc rgb ramp(i, N)
# xi3 = xi0 stays within 1e-7 of 1 here: shown as 1 - xi3.
set ylabel "1 - {/Symbol x}_3"; eval letter(3); set xlabel "{/Symbol s}"
set format y "%.1t×10^{%T}"
plot for [i = 1:N] file using "sigma":(1 - pick("m", num(word(masses, i)), "xi3")) @curve lc rgb ramp(i, N)
wide = "data/pm1-sigma-beam-wide.dat"
bounds = "data/report-bounds.dat"
meets = num(datum(bounds, "#roots_meet"))
small = num(datum(bounds, "#small_detuning"))
stats wide using "omega1" name "W" nooutput
set format y "10^{%T}"; set logscale y; set ylabel "{/Symbol x}_3 - {/Symbol x}_2 (log scale)"; eval letter(4)
# the bounds named in a key at the bottom centre, where no curve is
set arrow 1 from graph 0, first meets to graph 1, first meets nohead dt 3 lc rgb "#000000"
set arrow 2 from -small * W_mean, graph 0 to -small * W_mean, graph 1 nohead dt 2 lc rgb "#7a7a7a"
set arrow 3 from small * W_mean, graph 0 to small * W_mean, graph 1 nohead dt 2 lc rgb "#7a7a7a"
stats wide using "sigma" name "S" nooutput
set xrange [S_min : S_max]; eval few_xtics(S_min, S_max)
# (a phone's copy, narrower, below the panel)
if (narrow) { set key below Left reverse samplen 2 } else { set key center bottom Left reverse samplen 2 opaque }
plot for [i = 1:N] wide using "sigma":(pick("m", num(word(masses, i)), "xi3") - pick("m", num(word(masses, i)), "xi2")) @curve lc rgb ramp(i, N), \
     keyentry with lines dt 3 lc rgb "#000000" title sprintf("they meet: %g", meets), \
     keyentry with lines dt 2 lc rgb "#7a7a7a" title sprintf("small detuning: |{/Symbol s}| < %g {/Symbol w}_1", small)
unset multiplot
