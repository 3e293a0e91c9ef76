# Shared figure conventions, loaded at the top of every figures/figNN.gp
# after it sets width and height (cm).  Make passes terminal ('pdf' or 'png')
# and output.  One font for every figure, from Debian's fonts-dejavu-core.
if (!exists("width")) width = 16
if (!exists("height")) height = 10
font = "DejaVu Sans,11"
# A phone's copy ('narrow'): the same figure 7.5 cm wide, with the same
# text size, which a phone shows at its own width with the text still of
# readable height (tests/test-browser.sh checks it).
# Its panels, narrower, are drawn taller, for their tick labels, unless the
# script gives its own narrow_height (a drawing, to keep its proportions).
narrow = terminal eq "narrow"
if (narrow) { width = 7.5; height = exists("narrow_height") ? narrow_height : height * 1.3 }
if (terminal eq "pdf") {
    set terminal pdfcairo enhanced color font font size width cm, height cm \
        linewidth 1
} else {
    # 75 pixels per cm; text scaled to match the PDF's proportions
    set terminal pngcairo enhanced color font "DejaVu Sans,14.5" \
        size int(width * 75), int(height * 75) linewidth 1.5
}
set output output
set encoding utf8
set datafile commentschars "#"
set datafile columnheaders
set border lw 0.8
set tics nomirror out scale 0.6
set key noautotitle
line_colours = "#000000 #1f5fa8 #b8321a #2a8a3e"
do for [k = 1 : 4] { set style line k lc rgb word(line_colours, k) lw 1.2 }
# line style K's colour, half transparent: a wide line under a narrower
# one of the same colour that would otherwise hide it
pale(k) = "#80".substr(word(line_colours, k), 2, 7)
set style line 5 lc rgb "#7a7a7a" lw 1.0 dt 2
set palette gray negative

# Curves of a sweep are selected by value, since gnuplot maps column names
# only in the first data block: pick("m", 0.4, "tau_b").
pick(key, value, name) = (column(key) == value ? column(name) : NaN)
# A number from its text, as every script reads one: gnuplot's real()
# refuses an exponent after a mantissa without a point ("5e-6", as %g and
# a parameter file may write it), so one is put in.
e_at(s) = strstrt(s, "e") ? strstrt(s, "e") : strstrt(s, "E")
num(s) = (e_at(s) && !strstrt(s, ".")) ? real(substr(s, 1, e_at(s) - 1).".0".substr(s, e_at(s), strlen(s))) : real(s)
# A value of one of the project's files (a data file's #result or @line, a
# table's cell), as text, through its one reader; and the published value
# or tolerance (COLUMN of tests/published.tsv) of a case's matched sigma.
datum(file, key) = system(sprintf("bin/datum '%s' '%s'", file, key))
cell(file, column, row) = system(sprintf("bin/datum '%s' '%s' '%s'", file, column, row))
published_sigma(c, column) = system(sprintf("bin/datum tests/published.tsv %s 'file=data/%s-match.dat&column=#sigma&row=-'", \
    column, c))
# A value of a parameter file, lists as blank-separated words, so that a
# figure plots exactly the masses its parameter file swept.
param(file, key) = system(sprintf("sed -n 's/^%s *= *//p' %s | sed 's/#.*//; s/,/ /g'", key, file))
# The larger and the smaller of two numbers.
larger(a, b) = a > b ? a : b
smaller(a, b) = a < b ? a : b
# "Figures 2-3" from the paper's figures that draw a case, "fig02 fig03"
# (its case file's @figures)
figure_number(f) = int(num(f[4:]))
figures_named(l) = (words(l) > 1 ? sprintf("Figures %d-%d", figure_number(word(l, 1)), figure_number(word(l, words(l)))) \
    : sprintf("Figure %d", figure_number(l)))
# Rows of SIDES panels, a case a row (on a phone SIDES rows of one), below
# TOP cm of title and key: "eval panel(k, side)" sets the margins of case
# k's panel SIDE (0 the left, 1 the right), from the script's rows, sides
# and left, right, top, bottom, gap and middle (cm).
panel(k, side) = (slots = narrow ? sides * rows : rows, slot_height = (height - top - bottom - (slots - 1) * gap) / slots, \
    column_width = narrow ? width - left - right : (width - left - right - (sides - 1) * middle) / sides, \
    n = narrow ? sides * (k - 1) + 1 + side : k, x0 = narrow ? left : left + side * (column_width + middle), \
    slot_top = 1 - (top + (n - 1) * (slot_height + gap)) / height, \
    sprintf("set lmargin at screen %.5f; set rmargin at screen %.5f; set tmargin at screen %.5f; set bmargin at screen %.5f", \
    x0 / width, (x0 + column_width) / width, slot_top, slot_top - slot_height / height))
# The n-th of N curves: a hue ramp from red to blue.
ramp(n, N) = hsv2rgb(0.75 * (n - 1) / (N > 1 ? N - 1 : 1), 0.85, 0.75)

# Stacked panels, one column: "eval stack(n, heading)" opens the multiplot
# with fixed margins in screen units, so that the plot areas of the column
# line up whatever the width of each panel's tick labels, with room between
# panels for the x tick labels and the next panel's letter.
stack_left = 2.5; stack_right = 0.6   # cm
stack_top = 1.0; stack_bottom = 1.3; stack_gap = 1.3
stack(n, heading) = (stack_title = wrapped(heading, 1), \
    sprintf("set multiplot layout %d, 1 margins %.4f, %.4f, %.4f, %.4f spacing 0, %.4f title stack_title", \
    n, stack_left / width, 1 - stack_right / width, stack_bottom / height, \
    1 - (stack_top + title_line * breaks(stack_title)) / height, stack_gap / height))
# A title, in a phone's copy broken into lines of at most title_chars
# characters (figures/wrap.awk); at a SCALE other than 1 each line in a
# font group of that scale.  A stack's panels start lower by a line for
# each break.
title_line = 0.3  # cm, a line of text
title_chars = 50  # of the title font, in the phone copy's width
font_group(scale) = scale == 1 ? "" : sprintf("{/*%g ", scale)
wrapped(s, scale) = !narrow ? font_group(scale).s.(scale == 1 ? "" : "}") : \
    system(sprintf("printf '%%s\\n' '%s' | awk -v width=%d -v open='%s' -v shut='%s' -f figures/wrap.awk", \
    quoted(s), int(title_chars / scale), font_group(scale), scale == 1 ? "" : "}"))
quoted(s) = strstrt(s, "'") == 0 ? s : substr(s, 1, strstrt(s, "'") - 1)."'\\''".quoted(substr(s, strstrt(s, "'") + 1, strlen(s)))
breaks(s) = strstrt(s, "\n") == 0 ? 0 : 1 + breaks(substr(s, strstrt(s, "\n") + 1, strlen(s)))
# A phone's copy's x ticks on an axis spanning SPAN: a step of 1, 2 or 5
# times a power of ten that leaves at most four intervals, as a command
# appended to the axis's range; none where the axis keeps gnuplot's own.
tic_step(span, p) = span / p <= 4 ? p : span / (2 * p) <= 4 ? 2 * p : span / (5 * p) <= 4 ? 5 * p : tic_step(span, 10 * p)
narrow_xtics(span) = !narrow ? "" : "; ".few_xtics(0, span)
# the same as a command of its own, "eval few_xtics(lo, hi)", for an axis
# from lo to hi
few_xtics(lo, hi) = !narrow ? "" : sprintf("set xtics %g", tic_step(hi - lo, 10 ** floor(log10((hi - lo) / 4.0))))
# "eval letter(k)": the k-th panel's letter above its frame's top-left
# corner, where it hides no data.
letter(k) = sprintf("set label 1 \"(%s)\" at graph 0, 1 left offset 0, character 0.6 front", substr("abcdefghijkl", k, k))
# The curves of a sweep: "plot ... @curve lc rgb ramp(i, N)".  pngcairo
# snaps a segment that is exactly horizontal in its 1/20-pixel grid to whole
# pixels (its "hinting"), which drew a notch at each flat maximum or minimum
# where the points of a sweep are 2 pixels apart; drawn through sub-pixel
# vertices, a monotone spline through every point (no overshoot, no new
# extrema), no segment is long enough to be snapped.
set samples 4000
curve = "smooth mcsplines with lines lw 1.2"
# Beat periods are singular at the separatrix (the period goes to infinity),
# so a sweep's peak height is only where its grid happens to stop: the
# sweep figures clip them at one common ceiling, a plotting choice.
tau_ceiling = 1e4
tau_label = sprintf("{/Symbol t}_b (log scale; peaks clipped at 10^{%d})", int(log10(tau_ceiling) + 0.5))
