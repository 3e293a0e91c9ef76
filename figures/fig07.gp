# Figure 7. Roots, 1:2 IR, s_e = 0.5, s10 = 0.03, vt0 = 0.00001:
# (a) xi1, (b) xi2, (c) xi3 against sigma, one curve per m.
width = 16; height = 15
load "figures/style.gp"
file = "data/pm1-sigma-mass.dat"
masses = param("params/pm1-sigma-mass.par", "m_list")
N = words(masses)
eval stack(3, "Figure 7. Roots, mass-started (s_{10} = 0.03, v_{t0} = 10^{-5}, s_e = 0.5)")
# the key in the empty middle of (a), below the cusp at sigma = 0
set key center bottom maxrows 5
set ylabel "{/Symbol x}_1"; eval letter(1)
plot for [i = 1:N] file using "sigma":(pick("m", num(word(masses, i)), "xi1")) \
     @curve lc rgb ramp(i, N) title "m = ".word(masses, i)
unset key
set ylabel "{/Symbol x}_2"; eval letter(2)
plot for [i = 1:N] file using "sigma":(pick("m", num(word(masses, i)), "xi2")) @curve lc rgb ramp(i, N)
set ylabel "{/Symbol x}_3"; eval letter(3); set xlabel "{/Symbol s}"
set format y "%g"
plot for [i = 1:N] file using "sigma":(pick("m", num(word(masses, i)), "xi3")) @curve lc rgb ramp(i, N)
unset multiplot
