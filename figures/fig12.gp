# Figure 12. Beating period tau_b, 1:2 IR, s10 = 0.00001, vt0 = 0.1,
# against s_e: (a) s_e = 0.01-0.3, (b) s_e = 0.3-0.9, one curve per m.
width = 16; height = 12
load "figures/style.gp"
file = "data/pm1-se-beam.dat"
masses = param("params/pm1-se-beam.par", "m_list")
N = words(masses)
eval stack(2, "Figure 12. Beat period against s_e, beam-started ({/Symbol s} = -0.0002, p_{10} = 10^{-5}, p_{20} = 0.05)")
# (a) spans two decades, so both panels are logarithmic, each over its own
# range, with ticks at 1, 2 and 5 where a panel spans less than a decade
set ylabel "{/Symbol t}_b (log scale)"; set logscale y
set ytics add (20, 50, 200, 500, 2000, 5000, 20000, 50000)
set key right top
eval letter(1); set xlabel "s_e"; set xrange [0.01:0.3]
plot for [i = 1:N] file using "se":(pick("m", real(word(masses, i)), "tau_b")) \
     @curve lc rgb ramp(i, N) title "m = ".word(masses, i)
unset key
eval letter(2); set xlabel "s_e"; set xrange [0.3:0.9]
plot for [i = 1:N] file using "se":(pick("m", real(word(masses, i)), "tau_b")) @curve lc rgb ramp(i, N)
unset multiplot
