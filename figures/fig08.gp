# Figure 8. Maximum and minimum amplitude, 1:2 IR, sigma = -0.0002,
# s10 = 0.00001, vt0 = 0.1, against s_e, one curve per m:
# (a) p1max of the mass, (b) p2min of the beam.
width = 16; height = 11
load "figures/style.gp"
file = "data/pm1-se-beam.dat"
masses = param("params/pm1-se-beam.par", "m_list")
N = words(masses)
eval stack(2, "Figure 8. Extreme amplitudes, beam-started ({/Symbol s} = -0.0002, p_{10} = 10^{-5}, p_{20} = 0.05)")
# the key in one row along the top of (a), above the curves
set key left top horizontal maxrows 1
set ylabel "p_{1 max}"; eval letter(1)
plot for [i = 1:N] file using "se":(pick("m", num(word(masses, i)), "p1max")) \
     @curve lc rgb ramp(i, N) title "m = ".word(masses, i)
unset key
set ylabel "p_{2 min}"; eval letter(2); set xlabel "s_e"
plot for [i = 1:N] file using "se":(pick("m", num(word(masses, i)), "p2min")) @curve lc rgb ramp(i, N)
unset multiplot
