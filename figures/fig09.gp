# Figure 9. Maximum and minimum amplitude, 1:2 IR, sigma = -0.0085,
# s10 = 0.03, vt0 = 0.00001, against s_e, one curve per m:
# (a) p1min of the mass, (b) p2max of the beam; and ours, (c), the
# quantities of the text's claim that p1max and p2min keep their initial
# values, each relative to it (report-facts' rule keeps).
width = 16; height = 16
load "figures/style.gp"
file = "data/pm1-se-mass.dat"
masses = param("params/pm1-se-mass.par", "m_list")
N = words(masses)
eval few_xtics(0, 1)
if (narrow) stack_bottom = stack_bottom + 2 * title_line + 0.2
eval stack(3, "Figure 9. Extreme amplitudes, mass-started ({/Symbol s} = -0.0085, p_{10} = 0.03, p_{20} = 5×10^{-6})")
# the keys where no curve runs: the top right of (a), right of the
# curves' fall, and the bottom right of (c), below the flat curves (a
# phone's copy, too narrow for (c)'s beside the curves, below the panel)
set key right top
set ylabel "p_{1 min}"; eval letter(1)
plot for [i = 1:N] file using "se":(pick("m", num(word(masses, i)), "p1min")) \
     @curve lc rgb ramp(i, N) title "m = ".word(masses, i)
unset key
set ylabel "p_{2 max}"; eval letter(2); set xlabel "s_e"
plot for [i = 1:N] file using "se":(pick("m", num(word(masses, i)), "p2max")) @curve lc rgb ramp(i, N)
p10 = num(datum(file, "@p10")); p20 = num(datum(file, "@p20"))
set ylabel "change from the start"; eval letter(3)
if (narrow) { set key below } else { set key right bottom }
plot for [i = 1:N] file using "se":(pick("m", num(word(masses, i)), "p2min") / p20 - 1) @curve lc rgb ramp(i, N), \
     for [i = 1:N] file using "se":(pick("m", num(word(masses, i)), "p1max") / p10 - 1) @curve lc rgb ramp(i, N) dt 2, \
     NaN with lines lc rgb "black" title "p_{2 min} / p_{20} - 1", NaN with lines lc rgb "black" dt 2 title "p_{1 max} / p_{10} - 1"
unset multiplot
