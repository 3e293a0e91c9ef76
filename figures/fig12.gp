# Figure 12. Beating period tau_b, 1:2 IR, s10 = 0.00001, vt0 = 0.1,
# against s_e: (a) s_e = 0.01-0.3, (b) s_e = 0.3-0.9, one curve per m.
width = 16; height = 12
load "figures/style.gp"
file = "data/pm1-se-beam.dat"
masses = param("params/pm1-se-beam.par", "m_list")
N = words(masses)
set multiplot layout 2, 1 title "Figure 12. Beat period against s_e, beam-started ({/Symbol s} = -0.0002, p_{10} = 10^{-5}, p_{20} = 0.05)"
set key right top font ",8"
set ylabel "{/Symbol t}_b"
set label 1 "(a)" at graph 0.02, 0.1
set logscale y; set xrange [0.01:0.3]
plot for [i = 1:N] file using "se":(pick("m", real(word(masses, i)), "tau_b")) \
     with lines lw 1.2 lc rgb ramp(i, N) title "m = ".word(masses, i)
unset logscale y; unset key
set label 1 "(b)" at graph 0.02, 0.9; set xlabel "s_e"; set xrange [0.3:0.9]
plot for [i = 1:N] file using "se":(pick("m", real(word(masses, i)), "tau_b")) with lines lw 1.2 lc rgb ramp(i, N)
unset multiplot
