# Figure 11. Beating period tau_b, 1:2 IR, s_e = 0.5, s10 = 0.03,
# vt0 = 0.00001, against sigma: (a) m = 0.1-0.5, (b) m = 0.6-1.0.
width = 16; height = 12
load "figures/style.gp"
file = "data/pm1-sigma-mass.dat"
masses = param("params/pm1-sigma-mass.par", "m_list")
N = words(masses)
half = N / 2
eval stack(2, "Figure 11. Beat period, mass-started (s_{10} = 0.03, v_{t0} = 10^{-5}, s_e = 0.5)")
# both panels on one log scale, up to the common ceiling of the peaks
set ylabel tau_label; set logscale y; set yrange [* : tau_ceiling]
# the keys below the curves' flat middles, where there are no data
set key center bottom
eval letter(1)
plot for [i = 1:half] file using "sigma":(pick("m", num(word(masses, i)), "tau_b")) \
     @curve lc rgb ramp(i, N) title "m = ".word(masses, i)
eval letter(2); set xlabel "{/Symbol s}"
plot for [i = half + 1:N] file using "sigma":(pick("m", num(word(masses, i)), "tau_b")) \
     @curve lc rgb ramp(i, N) title "m = ".word(masses, i)
unset multiplot
