# The continuum study of one case (make continuum), against the number of
# modes N for eqs. (3)-(4) and the two completions: (a) the beat period,
# with the extrapolated limit (dashed) of each model whose differences are
# in the asymptotic range, and with the static correction (open points,
# thin dashes: N modes and the correction); (b) the matched sigma, with the published sigma
# (grey, its printed tolerance dotted, often within the line's width); (c) the change of the beat period
# from half as many modes, the error estimate of the smaller N.  A
# vertical dash-dot line marks the paper's mode count (NM4), where its
# run has that many.  Make passes the case, the study's models (its
# CONTINUUM_MODELS) and with_static, 1 where the study runs the case with
# the static correction; the tables are data/continuum/CASE-MODEL.dat.
width = 16; height = 20
load "figures/style.gp"
n = words(models)
table(i) = sprintf("data/continuum/%s-%s.dat", case, word(models, i))
corrected(i) = sprintf("data/continuum/%s-%s-static.dat", case, word(models, i))
with_static = int(with_static)
# Their curves, as plot elements (macros), empty for the other cases.
static_style = 'with linespoints lw 1 dt 3 pt 6 ps 1.2 lc rgb ramp(i, n) title word(models, i)." + static",'
static_tau = with_static ? 'for [i = 1:n] corrected(i) using "N":"tau" '.static_style : ''
static_change = with_static ? 'for [i = 1:n] corrected(i) using "N":(change(column("tau"))) '.static_style : ''
# Each model its own point, so that the completions, often within a
# point's width of each other, both show: the open square of lagrangian
# around the filled triangle of arclength.
point(i) = (i == 1 ? 7 : i == 2 ? 4 : 9)
size(i) = (i == 2 ? 1.8 : 1)
# Read once (a function called in a plot would run datum at every
# sample): each model's limits, NaN where they are not in range (tau's
# and sigma's each its own).
array L[n]; array S[n]
do for [i = 1:n] {
    L[i] = num(datum(table(i), "#asymptotic")) == 1 ? num(datum(table(i), "#tau_limit")) : NaN
    S[i] = num(datum(table(i), "#sigma_asymptotic")) == 1 ? num(datum(table(i), "#sigma_limit")) : NaN
}
limit_title(i) = (L[i] == L[i] ? word(models, i)." limit" : "")
paper = num(datum(table(1), "#paper_modes"))
modes_last = num(cell(table(1), "N", "last"))
# The published sigma and its printed tolerance (tests/published.tsv).
published(column) = num(published_sigma(case, column))
# (none for a case that tests/published.tsv does not list: has_published,
# from make, is 0; its curves are drawn alone)
has_published = int(has_published)
P = has_published ? published("published") : NaN; P_tol = has_published ? published("tolerance") : 0

set multiplot layout 3, 1 title "Continuum limit, ".case.": against the number of modes"
set lmargin 13
set rmargin at screen 0.74
set logscale x 2
set xrange [1 : modes_last]
set xlabel "modes N"
set key outside right top
# The paper's mode count, where its run has that many modes (a case of
# eq. (9) is one mode), and the line's key entry: a curve with no
# points, in the line's style.
one_mode = datum("data/".case."-numerical.dat", "@model") eq "nm1"
if (!one_mode) { set arrow 1 from first paper, graph 0 to first paper, graph 1 nohead dt 4 lc rgb "#000000" }
paper_line = one_mode ? '' : sprintf('NaN with lines dt 4 lc rgb "#000000" title "N = %d (NM%d)", ', paper, paper)

set ylabel "{/Symbol t}_b"
set label 1 "(a)" at graph -0.12, graph 1.06
plot for [i = 1:n] table(i) using "N":"tau" with linespoints lw 1.5 pt point(i) ps size(i) lc rgb ramp(i, n) \
         title word(models, i), \
     for [i = 1:n] L[i] with lines dt 2 lc rgb ramp(i, n) title limit_title(i), \
     @static_tau @paper_line \
     NaN notitle

set ylabel "{/Symbol s}"
set label 1 "(b)"
plot for [i = 1:n] table(i) using "N":"sigma" with linespoints lw 1.5 pt point(i) ps size(i) lc rgb ramp(i, n) \
         title word(models, i), \
     for [i = 1:n] S[i] with lines dt 2 lc rgb ramp(i, n) title limit_title(i), \
     P with lines lw 2 lc rgb "#7a7a7a" title (has_published ? (one_mode ? "published (NM1)" : "published") : ""), \
     P - P_tol with lines dt 3 lc rgb "#7a7a7a", P + P_tol with lines dt 3 lc rgb "#7a7a7a", \
     @paper_line NaN notitle

set logscale y
set ylabel "|{/Symbol t}_N - {/Symbol t}_{N/2}|"
set label 1 "(c)"
set datafile missing "NaN"
# The first row of each table has no half; prev carries the row before.
change(v) = (column(0) == 0 ? (prev = v, NaN) : (d = abs(v - prev), prev = v, d > 0 ? d : NaN))
plot for [i = 1:n] table(i) using "N":(change(column("tau"))) \
         with linespoints lw 1.5 pt point(i) ps size(i) lc rgb ramp(i, n) title word(models, i), \
     @static_change @paper_line \
     NaN notitle
unset multiplot
