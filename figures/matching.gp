# The match of Algorithm 4.1 drawn, one panel a case with a published
# sigma: PM1's beat period tau_b against -sigma on the branch the match
# takes (sigma-match's, the negative one), -sigma on a log scale
# (data/CASE-pm1-tau.dat); the run's beat period, where it crosses the
# curve our matched sigma; the published sigma with the band of its
# printed precision, and PM1's tau_b there; the run's natural detuning
# (omega - 2 omega_1) where it is not zero.  How far tau_b moves across
# the band is the room that the printed digits leave the run's period;
# where the run's period lies off PM1's curve near the published sigma,
# the match moves sigma to wherever the curve reaches it.
# make passes
#   cases     the cases with a published sigma
# A phone's copy (figures/style.gp) stacks the panels under a key of one
# entry a row.
width = 16; height = 4 + 4.2 * ceil(words(cases) / 2.0); narrow_height = 6 + 5.5 * words(cases)
load "figures/style.gp"
# the natural detuning darker and wider-dashed than style.gp's, and drawn
# after the published line: in Figures 16-17 the two coincide
set style line 5 lc rgb "#202020" lw 1.5 dt (6, 6)
published_colour = "#e07b00"; band_colour = "#fbd9b0"
entries = 6
left = 2.4; right = 0.4; bottom = 1.3; gap = 1.5; middle = 2.0   # cm
title = wrapped("The match of Algorithm 4.1: PM1's {/Symbol t}_b against {/Symbol s}, and the run's beat period", 1)
top = narrow ? 2.0 + title_line * (breaks(title) + entries) : 2.6
set multiplot title title
# the key, the page's width above the panels: a plot of its entries alone
set lmargin at screen left / width; set rmargin at screen 1 - right / width
set tmargin at screen 1 - 0.8 / height; set bmargin at screen 1 - (top - 0.4) / height
unset border; unset xtics; unset ytics
set key center center horizontal maxrows (narrow ? entries : 2) samplen 2 width 1
set xrange [0 : 1]; set yrange [0 : 1]
plot NaN notitle, keyentry with lines ls 1 title "PM1's {/Symbol t}_b", keyentry with lines ls 4 lw 2 title "the run's beat period", \
     keyentry with lines ls 2 lw 2 title "our matched {/Symbol s}", \
     keyentry with lines lc rgb published_colour lw 2 title "published {/Symbol s}", \
     keyentry with boxes fc rgb band_colour fs solid noborder title "its printed precision", \
     keyentry with lines ls 5 title "natural detuning"
unset key; set border; set xtics; set ytics
# the panels' slots: two a row, or on a phone one
columns = narrow ? 1 : 2
slots = ceil(words(cases) / (1.0 * columns))
slot_height = (height - top - bottom - (slots - 1) * gap) / slots
column_width = (width - left - right - (columns - 1) * middle) / columns
panel(k) = (slot_row = (k - 1) / columns, slot_column = (k - 1) % columns, x0 = left + slot_column * (column_width + middle), \
    y0 = 1 - (top + slot_row * (slot_height + gap)) / height, \
    sprintf("set lmargin at screen %.5f; set rmargin at screen %.5f; set tmargin at screen %.5f; set bmargin at screen %.5f", \
    x0 / width, (x0 + column_width) / width, y0, y0 - slot_height / height))
figure_number(f) = int(num(f[4:]))
figures_named(l) = (words(l) > 1 ? sprintf("Figures %d-%d", figure_number(word(l, 1)), figure_number(word(l, words(l)))) \
    : sprintf("Figure %d", figure_number(l)))
set logscale x; set format x "10^{%T}"; set format y "%g"
# a phone's copy, every other decade
if (narrow) { set xtics 100 }
set xlabel "-{/Symbol s}"; set ylabel "{/Symbol t}_b"
do for [k = 1 : words(cases)] {
    c = word(cases, k)
    curve_file = "data/".c."-pm1-tau.dat"
    match_file = "data/".c."-match.dat"
    tau = num(datum(match_file, "#tau_measured")); ours = -num(datum(match_file, "#sigma"))
    p = -num(published_sigma(c, "published")); tol = num(published_sigma(c, "tolerance"))
    tau_published = num(datum("data/".c."-published-summary.dat", "#tau_b"))
    natural = -num(datum("data/".c."-numerical.dat", "#natural_detuning"))
    eval panel(k)
    # the whole branch the sweep covers; tau_b from half the least to one
    # and a half times the most of the run's and PM1's at the published
    # sigma, on a linear scale that shows a difference in percent as it is
    # (its poles, at the separatrices, run off the top)
    set xrange [-num(datum(curve_file, "@sweep_max")) : -num(datum(curve_file, "@sweep_min"))]
    set yrange [(tau < tau_published ? tau : tau_published) / 2.0 : (tau > tau_published ? tau : tau_published) * 1.5]
    set label 1 sprintf("(%s) %s", substr("abcdefgh", k, k), figures_named(datum("data/".c."-case.dat", "@figures"))) \
        at graph 0, 1 left offset 0, character 0.6 front
    set object 1 rect from first p - tol, graph 0 to first p + tol, graph 1 fc rgb band_colour fs solid noborder behind
    unset arrow
    set arrow 1 from first p, graph 0 to first p, graph 1 nohead lc rgb published_colour lw 2 back
    set arrow 2 from first ours, graph 0 to first ours, graph 1 nohead ls 2 lw 2 front
    if (natural > 0) { set arrow 3 from first natural, graph 0 to first natural, graph 1 nohead ls 5 front }
    plot curve_file using (-column("sigma")):"tau_b" with lines ls 1, \
         tau with lines ls 4 lw 2, \
         '+' using (p):(tau_published) every ::0::0 with points pt 7 ps 1.2 lc rgb published_colour, \
         '+' using (ours):(tau) every ::0::0 with points pt 6 ps 1.6 lc rgb word(line_colours, 2)
    unset object 1
}
unset multiplot
