# Figure 7. Roots, 1:2 IR, s_e = 0.5, s10 = 0.03, vt0 = 0.00001:
# (a) xi1, (b) xi2, (c) xi3 against sigma, one curve per m.
width = 16; height = 15
load "figures/style.gp"
file = "data/pm1-sigma-mass.dat"
masses = param("params/pm1-sigma-mass.par", "m_list")
N = words(masses)
set multiplot layout 3, 1 title "Figure 7. Roots, mass-started (s_{10} = 0.03, v_{t0} = 10^{-5}, s_e = 0.5)"
set key center bottom maxrows 5 font ",8"
set ylabel "{/Symbol x}_1"; set label 1 "(a)" at graph 0.02, 0.9
plot for [i = 1:N] file using "sigma":(pick("m", real(word(masses, i)), "xi1")) \
     with lines lw 1.2 lc rgb ramp(i, N) title "m = ".word(masses, i)
unset key
set ylabel "{/Symbol x}_2"; set label 1 "(b)"
plot for [i = 1:N] file using "sigma":(pick("m", real(word(masses, i)), "xi2")) with lines lw 1.2 lc rgb ramp(i, N)
set ylabel "{/Symbol x}_3"; set label 1 "(c)"; set xlabel "{/Symbol s}"
set format y "%g"
plot for [i = 1:N] file using "sigma":(pick("m", real(word(masses, i)), "xi3")) with lines lw 1.2 lc rgb ramp(i, N)
unset multiplot
