# Figure 10. Beating period tau_b, 1:2 IR, s_e = 0.5, s10 = 0.00001,
# vt0 = 0.1, against sigma, one curve per m.
width = 16; height = 9
load "figures/style.gp"
file = "data/pm1-sigma-beam.dat"
masses = param("params/pm1-sigma-beam.par", "m_list")
N = words(masses)
set title wrapped("Figure 10. Beat period, beam-started (s_{10} = 10^{-5}, v_{t0} = 0.1, s_e = 0.5)", 1)
set key right top
set xlabel "{/Symbol s}"; set ylabel "{/Symbol t}_b (log scale)"
set logscale y
plot for [i = 1:N] file using "sigma":(pick("m", num(word(masses, i)), "tau_b")) \
     @curve lc rgb ramp(i, N) title "m = ".word(masses, i)
