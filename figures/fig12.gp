# Figure 12. Beating period tau_b, 1:2 IR, s10 = 0.00001, vt0 = 0.1,
# against s_e: (a) s_e = 0.01-0.3, (b) s_e = 0.3-0.9, one curve per m;
# and ours, (c), the end of (b) over each curve's least value there, where
# the rise that decides the claim of a fall towards the free end (a few
# percent, report-facts' rule falls_outwards) shows.
width = 16; height = 17
load "figures/style.gp"
file = "data/pm1-se-beam.dat"
masses = param("params/pm1-se-beam.par", "m_list")
N = words(masses)
eval stack(3, "Figure 12. Beat period against s_e, beam-started ({/Symbol s} = -0.0002, p_{10} = 10^{-5}, p_{20} = 0.05)")
# (a) spans two decades, so both panels are logarithmic, each over its own
# range, with ticks at 1, 2 and 5 where a panel spans less than a decade
set ylabel "{/Symbol t}_b (log scale)"; set logscale y
set ytics add (20, 50, 200, 500, 2000, 5000, 20000, 50000)
set key right top
eval letter(1); set xlabel "s_e"; set xrange [0.01:0.3]
plot for [i = 1:N] file using "se":(pick("m", num(word(masses, i)), "tau_b")) \
     @curve lc rgb ramp(i, N) title "m = ".word(masses, i)
unset key
# (b) ends where the claim is judged (report/claims.tsv: its window)
drawn_end = 0.9
eval letter(2); set xlabel "s_e"; set xrange [0.3:drawn_end]
plot for [i = 1:N] file using "se":(pick("m", num(word(masses, i)), "tau_b")) @curve lc rgb ramp(i, N)
# each curve's least tau_b from zoom_from (a plotting choice, before
# every least) to the end of (b), with the ranges free for stats
zoom_from = 0.6
array least[N]
set autoscale xy
do for [i = 1:N] {
    stats file using (column("se") >= zoom_from && column("se") <= drawn_end ? pick("m", num(word(masses, i)), "tau_b") : NaN) name "Z" nooutput
    least[i] = Z_min
}
eval letter(3); set xrange [zoom_from:drawn_end]; unset logscale y; set ytics autofreq
set ylabel sprintf("{/Symbol t}_b over its least on %g-%g", zoom_from, drawn_end)
plot for [i = 1:N] file using "se":(pick("m", num(word(masses, i)), "tau_b") / least[i]) @curve lc rgb ramp(i, N)
unset multiplot
