# Work-precision of the integrators (make bench, beyond the paper): wall
# time against the final-state error for each method, Figure 14 case
# (eqs. 3-4, N = 4, t to 1000) and Figure 4 case (NM1, t to 3000).  The
# times are this machine's at the moment of the run: read the curves'
# order and gaps, not their absolute values.
width = 16; height = 8
load "figures/style.gp"
file = "build/bench/work-precision.dat"
set datafile columnheaders
sel(c, m) = (strcol("case") eq c && strcol("method") eq m ? column("error") : NaN)
set multiplot layout 1, 2 title "Work-precision: final-state error against the reference (rk8pd, rtol 10^{-13})"
set logscale xy
set format x "10^{%T}"; set format y "10^{%T}"
set xlabel "final-state error"; set ylabel "wall time (s)"
set key left bottom font ",8"
methods = "rk8pd adams bdf"
do for [c in "fig14 fig04"] {
    set title (c eq "fig14" ? "Figure 14 case, N = 4" : "Figure 4 case, NM1")
    plot for [i = 1:3] file using (sel(c, word(methods, i))):"seconds" \
         with linespoints ls (i + 1) pt (i + 5) title word(methods, i)
}
unset multiplot
