# The match of Algorithm 4.1 drawn, a row of two panels a case with a
# published sigma.  Left: PM1's beat period tau_b against -sigma, on a
# log axis, over the branch the match takes (sigma-match's, the negative
# one; data/CASE-pm1-tau.dat); the run's beat period, where it crosses
# the curve our matched sigma; the published sigma with the band of its
# printed precision, and PM1's tau_b there; the run's natural detuning
# (omega - 2 omega_1) where it is not zero.  Right: about the published
# sigma, in equal steps (data/CASE-pm1-tau-published.dat), the run's
# beat period against PM1's in percent, as the sigma claims give it: how
# far it moves across the band is the room that the printed digits
# leave, and where the run's period lies off the curve there the match
# moves sigma to wherever the curve reaches it.
# A case without a published sigma (a case page's) has the left panel
# alone, without the published marks.
# make passes
#   cases     the cases (the report's: those with a published sigma)
# A phone's copy (figures/style.gp) stacks the panels under a key of one
# entry a row.
published_or_none(c, column) = system(sprintf("bin/datum tests/published.tsv %s 'file=data/%s-match.dat&column=#sigma&row=-' 2>/dev/null", \
    column, c))
sides = 1
do for [k = 1 : words(cases)] { if (published_or_none(word(cases, k), "published") ne "") { sides = 2 } }
width = 16; height = 3 + 4.6 * words(cases); narrow_height = 6.5 + 5.25 * sides * words(cases)
load "figures/style.gp"
# the natural detuning darker, wider and wider-dashed than style.gp's,
# and drawn over the others: it coincides with our sigma in Figures 14-15
# and with the published one in Figures 16-17
set style line 5 lc rgb "#000000" lw 2.5 dt (3, 5)
band_colour = "#f2c4bc"
entries = sides == 2 ? 8 : 5
left = 2.4; right = 1.0; bottom = 1.3; gap = 1.5; middle = 2.3   # cm
title = wrapped("The match of Algorithm 4.1: PM1's {/Symbol t}_b against {/Symbol s}, and the run's beat period", 1)
top = narrow ? 2.0 + title_line * (breaks(title) + entries) : 2.9
set multiplot title title
# the key, the page's width above the panels: a plot of its entries alone
set lmargin at screen left / width; set rmargin at screen 1 - right / width
set tmargin at screen 1 - 0.8 / height; set bmargin at screen 1 - (top - 0.4) / height
unset border; unset xtics; unset ytics
set key center center horizontal maxrows (narrow ? entries : 4) samplen 2 width 1
set xrange [0 : 1]; set yrange [0 : 1]
plot NaN notitle, keyentry with lines ls 1 title "PM1's {/Symbol t}_b", keyentry with lines ls 4 lw 2 title "the run's beat period", \
     keyentry with lines ls 2 lw 2 title "our matched {/Symbol s}", \
     keyentry with points pt 6 ps 1.6 lc rgb word(line_colours, 2) title "the match", \
     for [i = 1 : sides - 1] keyentry with lines ls 3 lw 2 title "published {/Symbol s}", \
     for [i = 1 : sides - 1] keyentry with boxes fc rgb band_colour fs solid noborder title "its printed precision", \
     for [i = 1 : sides - 1] keyentry with points pt 7 ps 1.2 lc rgb word(line_colours, 3) title "PM1 there", \
     keyentry with lines ls 5 title "natural detuning"
unset key; set border; set xtics; set ytics
# the panels (style.gp's panel): a row of SIDES a case, or on a phone
# SIDES rows of one
rows = words(cases)
# a vertical line at -sigma = X, "eval mark(n, x, style)"
mark(n, x, style) = sprintf("set arrow %d from first %.17g, graph 0 to first %.17g, graph 1 nohead %s", n, x, x, style)
set xlabel "-{/Symbol s}"; set format y "%g"
do for [k = 1 : rows] {
    c = word(cases, k)
    match_file = "data/".c."-match.dat"
    tau = num(datum(match_file, "#tau_measured")); ours = -num(datum(match_file, "#sigma"))
    published_text = published_or_none(c, "published"); published = published_text ne ""
    p = published ? -num(published_text) : NaN; tol = published ? num(published_or_none(c, "tolerance")) : NaN
    tau_published = published ? num(datum("data/".c."-published-summary.dat", "#tau_b")) : tau
    natural = -num(datum("data/".c."-numerical.dat", "#natural_detuning"))
    # the paper's figures that draw the case, or (a case of the user's)
    # its name
    shown = system(sprintf("bin/datum 'data/%s-case.dat' @figures 2>/dev/null", c))
    named = shown eq "" ? "case ".c : figures_named(shown)
    # left: the whole branch the sweep covers, -sigma on a log scale;
    # tau_b from half the least to one and a half times the most of the
    # run's and PM1's at the published sigma, on a linear scale that
    # shows a difference in percent as it is (its poles, at the
    # separatrices, run off the top)
    whole = "data/".c."-pm1-tau.dat"
    eval panel(k, 0)
    set logscale x; set format x "10^{%T}"; set xtics autofreq
    if (narrow) { set xtics 100 }
    set xrange [-num(datum(whole, "@sweep_max")) : -num(datum(whole, "@sweep_min"))]
    set yrange [smaller(tau, tau_published) / 2.0 : larger(tau, tau_published) * 1.5]
    set ylabel "{/Symbol t}_b"
    set label 1 sprintf("(%s) %s", substr("abcdefgh", 2 * k - 1, 2 * k - 1), named) at graph 0, 1 left offset 0, character 0.6 front
    unset arrow; unset object 1
    if (published) {
        set object 1 rect from first p - tol, graph 0 to first p + tol, graph 1 fc rgb band_colour fs solid noborder behind
        eval mark(1, p, "ls 3 lw 2 back")
    }
    eval mark(2, ours, "ls 2 lw 2 front")
    if (natural > 0) { eval mark(3, natural, "ls 5 front") }
    plot whole using (-column("sigma")):"tau_b" with lines ls 1, tau with lines ls 4 lw 2, \
         '+' using (p):(tau_published) every ::0::0 with points pt 7 ps 1.2 lc rgb word(line_colours, 3), \
         '+' using (ours):(tau) every ::0::0 with points pt 6 ps 1.6 lc rgb word(line_colours, 2)
    if (!published) { continue }
    # right: about the published sigma, in equal steps, the run's beat
    # period against PM1's in percent, as the sigma claims give it: the
    # run is the zero line, and the curve's extent across the band is the
    # room the printed digits leave
    near = "data/".c."-pm1-tau-published.dat"
    eval panel(k, 1)
    unset logscale x; set format x "%g"; set xtics autofreq
    lo = -num(datum(near, "@sweep_max")); hi = -num(datum(near, "@sweep_min"))
    # ticks at the band's ends (the red line marks the published value)
    set xrange [lo : hi]; set xtics (p - tol, p + tol); set format x "%.4g"
    percent(t) = 100 * (tau / t - 1)
    set autoscale y
    stats near using (percent(column("tau_b"))) name "NEAR" nooutput
    y_lo = smaller(NEAR_min, 0); y_hi = larger(NEAR_max, 0); pad = 0.1 * (y_hi > y_lo ? y_hi - y_lo : 1)
    set yrange [y_lo - pad : y_hi + pad]
    set ylabel "({/Symbol t}_{run} - {/Symbol t}_b) / {/Symbol t}_b  [%]"
    set label 1 sprintf("(%s) about the published {/Symbol s}", substr("abcdefgh", 2 * k, 2 * k))
    set object 1 rect from first p - tol, graph 0 to first p + tol, graph 1 fc rgb band_colour fs solid noborder behind
    unset arrow
    eval mark(1, p, "ls 3 lw 2 back")
    # our sigma, or which way it lies off the panel
    if (ours > lo && ours < hi) { eval mark(2, ours, "ls 2 lw 2 front") } \
    else { if (ours > hi) { set label 2 "our {/Symbol s} →" at graph 0.98, graph 0.5 right } else { set label 2 "← our {/Symbol s}" at graph 0.02, graph 0.5 left }
        set label 2 tc rgb word(line_colours, 2) front }
    if (natural > lo && natural < hi) { eval mark(3, natural, "ls 5 front") }
    plot near using (-column("sigma")):(percent(column("tau_b"))) with lines ls 1, 0 with lines ls 4 lw 2, \
         '+' using (p):(percent(tau_published)) every ::0::0 with points pt 7 ps 1.2 lc rgb word(line_colours, 3)
    unset object 1; unset label 2
}
unset multiplot
