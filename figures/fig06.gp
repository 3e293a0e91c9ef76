# Figure 6. Roots, 1:2 IR, s_e = 0.5, s10 = 0.00001, vt0 = 0.1:
# (a) xi1, (b) xi2, (c) xi3 against sigma, one curve per m.
width = 16; height = 15
load "figures/style.gp"
file = "data/pm1-sigma-beam.dat"
masses = param("params/pm1-sigma-beam.par", "m_list")
N = words(masses)
eval stack(3, "Figure 6. Roots, beam-started (s_{10} = 10^{-5}, v_{t0} = 0.1, s_e = 0.5)")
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
unset multiplot
