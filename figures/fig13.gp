# Figure 13. Beating period tau_b, 1:2 IR, sigma = -0.0085, s10 = 0.03, vt0 = 0.00001,
# against s_e: (a) s_e = 0.1-0.5, (b) s_e = 0.5-0.9, one curve per m.
width = 16; height = 12
load "figures/style.gp"
file = "data/pm1-se-mass.dat"
masses = param("params/pm1-se-mass.par", "m_list")
N = words(masses)
eval stack(2, "Figure 13. Beat period against s_e, mass-started ({/Symbol s} = -0.0085, p_{10} = 0.03, p_{20} = 5×10^{-6})")
# (a) needs a logarithmic scale for its peaks, cut at the common ceiling;
# (b) is on the same scale, so that the two compare; ticks at 1, 2 and 5
set ylabel tau_label; set logscale y; set yrange [* : tau_ceiling]
set ytics add (20, 50, 200, 500, 2000, 5000, 20000, 50000)
eval letter(1); set xlabel "s_e"; set xrange [0.1:0.5]; eval few_xtics(0.1, 0.5)
plot for [i = 1:N] file using "se":(pick("m", num(word(masses, i)), "tau_b")) \
     @curve lc rgb ramp(i, N)
# the key in the empty top of (b), on the same scale and colours
set key right top
set ylabel "{/Symbol t}_b (log scale)"
eval letter(2); set xlabel "s_e"; set xrange [0.5:0.9]; eval few_xtics(0.5, 0.9)
plot for [i = 1:N] file using "se":(pick("m", num(word(masses, i)), "tau_b")) \
     @curve lc rgb ramp(i, N) title "m = ".word(masses, i)
unset multiplot
