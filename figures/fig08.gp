# Figure 8. Maximum and minimum amplitude, 1:2 IR, sigma = -0.0002,
# s10 = 0.00001, vt0 = 0.1, against s_e, one curve per m:
# (a) p1max of the mass, (b) p2min of the beam.
width = 16; height = 11
load "figures/style.gp"
file = "data/pm1-se-beam.dat"
masses = param("params/pm1-se-beam.par", "m_list")
N = words(masses)
set multiplot layout 2, 1 title "Figure 8. Extreme amplitudes, beam-started ({/Symbol s} = -0.0002, p_{10} = 10^{-5}, p_{20} = 0.05)"
set key left top font ",8"
set ylabel "p_{1 max}"; set label 1 "(a)" at graph 0.95, 0.1
plot for [i = 1:N] file using "se":(pick("m", real(word(masses, i)), "p1max")) \
     with lines lw 1.2 lc rgb ramp(i, N) title "m = ".word(masses, i)
unset key
set ylabel "p_{2 min}"; set label 1 "(b)"; set xlabel "s_e"
plot for [i = 1:N] file using "se":(pick("m", real(word(masses, i)), "p2min")) with lines lw 1.2 lc rgb ramp(i, N)
unset multiplot
