# One family of the numerical atlas (make atlas): (a) PM1's beat period
# (lines, the family's curves file) and the numerical models' (markers, the
# family's table), (b) their relative difference (points only: a line
# across the coarse grid would draw values never computed), (c) where
# PM1 holds for the first model: |tau - tau_PM1| / tau_PM1 in the atlas's near band, its
# far band, beyond, no beat within the run, or not computed.  Make passes
# table, curves and facts (data/atlas/NAME/facts/FAMILY.dat).
width = 16; height = 21
load "figures/style.gp"
set datafile missing "NaN"
# What the table's and the facts' header lines say (bin/atlas-facts):
# the swept variable, the masses and models, the bands.
xvar = datum(facts, "@sweep")
masses = datum(facts, "@masses")
models = datum(facts, "@models")
family = datum(table, "@family")
near = num(datum(facts, "#near_percent")); far = num(datum(facts, "#far_percent"))
stats table using xvar nooutput
xlo = STATS_min; xhi = STATS_max
pad = (xhi > xlo ? xhi - xlo : 1) * 0.03
eval sprintf("set xrange [%.17g : %.17g]", xlo - pad, xhi + pad).narrow_xtics(xhi - xlo + 2 * pad)
N = words(masses); M = words(models)
xlabel = (xvar eq "se") ? "s_e" : "{/Symbol s}"
ok(c) = column("computed") == 1 && column("measured") == 1
set multiplot layout 3, 1 title wrapped("Atlas: ".family, 1)
set lmargin 13
set xlabel xlabel
# each key right of its panel, in a right margin that all three share so
# that their sigma axes line up; in a phone's copy (figures/style.gp) below
if (narrow) { set key below } else { set key outside right top; set rmargin at screen 1 - 4.5 / width }
set logscale y
set ylabel "{/Symbol t}_b"
set label 1 "(a)" at graph -0.12, graph 1.06
plot for [i = 1:N] curves using xvar:(pick("m", num(word(masses, i)), "tau_b")) \
         with lines lw 1.2 lc rgb ramp(i, N) title "PM1 m = ".word(masses, i), \
     for [j = 1:M] for [i = 1:N] table \
         using xvar:(column("model") == j && ok(0) ? pick("m", num(word(masses, i)), "tau") : NaN) \
         with points pt (4 + 2 * (j - 1)) ps 0.9 lc rgb ramp(i, N) notitle, \
     for [j = 1:M] NaN with points pt (4 + 2 * (j - 1)) ps 0.9 lc rgb "#000000" title word(models, j)." (colour: m)"
unset logscale y
set ylabel "({/Symbol t}_{run} - {/Symbol t}_{PM1}) / {/Symbol t}_{PM1}  [%]"
set label 1 "(b)"
set yrange [*:*]
plot near with lines dt 2 lc rgb "#7a7a7a" title sprintf("±%g%%", near), -near with lines dt 2 lc rgb "#7a7a7a", \
     for [j = 1:M] for [i = 1:N] table \
         using xvar:(column("model") == j ? pick("m", num(word(masses, i)), "tau_relative") * 100 : NaN) \
         with points pt (4 + 2 * (j - 1)) ps 1.2 lc rgb ramp(i, N) \
         title (j == 1 ? "m = ".word(masses, i) : "")
set label 1 "(c)"
set ylabel "m"
set yrange [*:*]
set offsets 0, 0, graph 0.1, graph 0.1
category(c) = column("computed") != 1 ? 4 : column("measured") != 1 ? 3 : \
    abs(column("tau_relative")) < near / 100 ? 0 : abs(column("tau_relative")) < far / 100 ? 1 : 2
first_model(v) = column("model") == 1 ? v : NaN
set title "|{/Symbol t}_{run} - {/Symbol t}_{PM1}| / {/Symbol t}_{PM1} for ".word(models, 1)
# one clause for every point, styled by its category, and the key drawn
# apart (keyentry): a clause of its own for a category without points
# would only warn that it has none
category_pt(k) = k <= 2 ? 5 : k == 3 ? 4 : 2
category_rgb(k) = k == 0 ? 0x2a8a3e : k == 1 ? 0xe0a020 : k == 2 ? 0xb8321a : k == 3 ? 0x7a7a7a : 0x000000
plot table using xvar:(first_model(column("m"))):(category_pt(category(0))):(category_rgb(category(0))) \
         with points pt variable ps 1.6 lc rgb variable notitle, \
     keyentry with points pt 5 ps 1.6 lc rgb "#2a8a3e" title sprintf("< %g%%", near), \
     keyentry with points pt 5 ps 1.6 lc rgb "#e0a020" title sprintf("%g-%g%%", near, far), \
     keyentry with points pt 5 ps 1.6 lc rgb "#b8321a" title sprintf("> %g%%", far), \
     keyentry with points pt 4 ps 1.6 lc rgb "#7a7a7a" title "no beat in run", \
     keyentry with points pt 2 ps 1.6 lc rgb "#000000" title "not computed"
unset multiplot
