# Figure 13. Beating period tau_b, 1:2 IR, sigma = -0.0085, s10 = 0.03, vt0 = 0.00001,
# against s_e: (a) s_e = 0.1-0.5, (b) s_e = 0.5-0.9, one curve per m.
width = 16; height = 12
load "figures/style.gp"
file = "data/pm1-se-mass.dat"
masses = param("params/pm1-se-mass.par", "m_list")
N = words(masses)
set multiplot layout 2, 1 title "Figure 13. Beat period against s_e, mass-started ({/Symbol s} = -0.0085, p_{10} = 0.03, p_{20} = 5 10^{-6})"
set key right top font ",8"
set ylabel "{/Symbol t}_b"
set label 1 "(a)" at graph 0.02, 0.1
set logscale y; set xrange [0.1:0.5]
plot for [i = 1:N] file using "se":(pick("m", real(word(masses, i)), "tau_b")) \
     with lines lw 1.2 lc rgb ramp(i, N) title "m = ".word(masses, i)
unset logscale y; unset key
set label 1 "(b)" at graph 0.02, 0.9; set xlabel "s_e"; set xrange [0.5:0.9]
plot for [i = 1:N] file using "se":(pick("m", real(word(masses, i)), "tau_b")) with lines lw 1.2 lc rgb ramp(i, N)
unset multiplot
