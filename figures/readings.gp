# The candidate readings as a figure: for each case with a published
# sigma, a row of two panels against the number of modes N, one curve per
# model, the one-mode model nm1 apart: on the left the matched sigma of
# each reading (its interval as an error bar), with the published sigma
# and the run's natural detuning (omega - 2 omega_1, data/report-facts.dat);
# on the right its distance from the published sigma in units of the
# printed tolerance, on a log scale, where the tolerance's band, invisible
# on the left, is everything below the line at 1: a reading there fits.
# make passes
#   cases     the cases with a published sigma
#   readings  the readings (READINGS: MODEL or MODEL-N)
# A phone's copy (figures/style.gp) draws the two panels of a row one
# above the other, under a key of one entry a row.
width = 16; height = 4.5 + 4.5 * words(cases); narrow_height = 6 + 9 * words(cases)
load "figures/style.gp"
# the natural detuning darker and wider-dashed than style.gp's, and drawn
# after the published line: in Figures 16-17 the two coincide
set style line 5 lc rgb "#202020" lw 1.5 dt (6, 6)
# the points are an inline block without a line of column names
set datafile nocolumnheaders
# the match of a reading: the case's own where the case's run is that model
native(c) = (datum("data/".c."-numerical.dat", "@model") eq "nm" ? "nm-".datum("data/".c."-numerical.dat", "@modes") : datum("data/".c."-numerical.dat", "@model"))
match(c, r) = (r eq native(c) ? "data/".c."-match.dat" : "data/".c."-reading-".r."-match.dat")
model(r) = (strstrt(r, "-") ? r[1:strstrt(r, "-") - 1] : r)
modes(r) = (strstrt(r, "-") ? num(r[strstrt(r, "-") + 1:]) : 1)
# the models, in the order the readings first name them
models = ""
do for [i = 1 : words(readings)] {
    m = model(word(readings, i))
    if (strstrt(" ".models." ", " ".m." ") == 0) { models = models." ".m }
}
# each model its own style whatever the readings' order (style.gp's ls 5
# is the natural detuning's)
named = "nm1 nm lagrangian arclength"
style(m) = (strstrt(" ".named." ", " ".word(models, m)." ") ? \
    words(substr(" ".named." ", 1, strstrt(" ".named." ", " ".word(models, m)." "))) + 1 : 5 + m)
# nm1 an open square, larger than the others' points, which sit on it at N = 1
point(m) = (word(models, m) eq "nm1" ? 4 : 7)
size(m) = (word(models, m) eq "nm1" ? 1.8 : 1)
# where readings agree their curves lie on one another: each drawn wider
# than the next, so that every one shows at its edges
width_of(m) = (word(models, m) eq "nm1" ? 1 : 1 + 0.9 * (words(models) - m))
# the reading the case's figures draw (its file's model and modes): a
# large ring about its point
ring = "with points pt 6 ps 3 lc rgb \"#000000\""
entries = 3 + words(models)
left = 2.4; right = 0.3; bottom = 1.3; gap = 1.4; middle = 2.3   # cm
title = wrapped("Candidate readings: matched {/Symbol s} against the number of modes N", 1)
top = narrow ? 2.0 + title_line * (breaks(title) + entries) : 3.2
set multiplot title title
set logscale x 2; set xrange [0.8 : 11]; set xtics ("1" 1, "2" 2, "4" 4, "8" 8)
rows = words(cases)
# the key, the page's width above the panels: a plot of its entries alone
set lmargin at screen left / width; set rmargin at screen 1 - right / width
set tmargin at screen 1 - 1.2 / height; set bmargin at screen 1 - (top - 0.4) / height
unset border; unset xtics; unset ytics
set key center center horizontal maxrows (narrow ? entries : 1) samplen 2 width 1
unset logscale x; set xrange [0 : 1]; set yrange [0 : 1]
plot 2 with lines lc rgb "#e07b00" lw 3 title "published", 2 with lines ls 5 title "natural detuning", \
     for [m = 1 : words(models)] 2 with linespoints ls style(m) lw width_of(m) pt point(m) ps size(m) title word(models, m), \
     2 @ring title "the figures' run"
unset key; set border; set ytics; set yrange [*:*]
set logscale x 2; set xrange [0.8 : 11]; set xtics ("1" 1, "2" 2, "4" 4, "8" 8)
# the panels (style.gp's panel): a row of two a case, or on a phone two
# rows of one
sides = 2
do for [k = 1 : rows] {
    c = word(cases, k)
    # the readings' points, one block per model: N, sigma, its interval,
    # and |sigma - published| / tolerance
    p = num(published_sigma(c, "published")); tol = num(published_sigma(c, "tolerance"))
    set print $points
    do for [m = 1 : words(models)] {
        do for [i = 1 : words(readings)] {
            r = word(readings, i)
            if (model(r) eq word(models, m)) {
                f = match(c, r)
                s = num(datum(f, "#sigma"))
                print sprintf("%g %.17g %s %s %.17g", modes(r), s, datum(f, "#sigma_low"), datum(f, "#sigma_high"), abs(s - p) / tol)
            }
        }
        print ""; print ""
    }
    unset print
    natural = num(datum("data/report-facts.dat", "#".c."_natural"))
    own = native(c); own_sigma = num(datum(match(c, own), "#sigma")); own_n = modes(own)
    if (k == rows || narrow) { set xlabel "N (modes)" } else { unset xlabel }
    # left: sigma
    eval panel(k, 0)
    unset logscale y; set ylabel "{/Symbol s}"; set format y "%g"
    set label 1 sprintf("(%s) %s", substr("abcdefgh", 2 * k - 1, 2 * k - 1), figures_named(datum("data/".c."-case.dat", "@figures"))) at graph 0, 1 left offset 0, character 0.6 front
    plot p with lines lc rgb "#e07b00" lw 3, natural with lines ls 5, \
         for [m = 1 : words(models)] $points index (m - 1) using 1:2:3:4 with yerrorlines ls style(m) lw width_of(m) pt point(m) ps size(m), \
         '+' using (own_n):(own_sigma) every ::0::0 @ring
    # right: the distance from the published sigma, in printed tolerances
    eval panel(k, 1)
    set logscale y; set ylabel "|{/Symbol s} - published| / tol."; set format y "10^{%T}"
    set yrange [0.1 : *]
    set label 1 sprintf("(%s) %sbelow 1 fits", substr("abcdefgh", 2 * k, 2 * k), narrow ? "" : "in printed tolerances: ")
    set object 1 rect from graph 0, graph 0 to graph 1, first 1 fc rgb "#fbd9b0" fs solid noborder behind
    plot 1 with lines lc rgb "#e07b00" lw 2 notitle, \
         larger(abs(natural - p) / tol, 1e-2) with lines ls 5 notitle, \
         for [m = 1 : words(models)] $points index (m - 1) using 1:(larger($5, 1e-2)) with linespoints ls style(m) lw width_of(m) pt point(m) ps size(m) notitle, \
         '+' using (own_n):(larger(abs(own_sigma - p) / tol, 1e-2)) every ::0::0 @ring notitle
    unset object 1; set yrange [*:*]
}
unset multiplot
