# The candidate readings as a figure: for each case with a published
# sigma, one panel of the matched sigma of each reading against its number
# of modes N (its interval as an error bar), one curve per model, the
# one-mode model nm1 apart, the published sigma as a band of its printed
# tolerance and the run's natural detuning as a dotted line.  make passes
#   cases     the cases with a published sigma
#   readings  the readings (READINGS: MODEL or MODEL-N)
width = 16; height = 5 + 4.5 * words(cases)
load "figures/style.gp"
# the points are an inline block without a line of column names
set datafile nocolumnheaders
# the match of a reading: the case's own where the case's run is that model
native(c) = (datum("data/".c."-numerical.dat", "@model") eq "nm" ? "nm-".datum("data/".c."-numerical.dat", "@modes") : datum("data/".c."-numerical.dat", "@model"))
match(c, r) = (r eq native(c) ? "data/".c."-match.dat" : "data/".c."-reading-".r."-match.dat")
model(r) = (strstrt(r, "-") ? r[1:strstrt(r, "-") - 1] : r)
modes(r) = (strstrt(r, "-") ? real(r[strstrt(r, "-") + 1:]) : 1)
models = "nm lagrangian arclength nm1"
stack_top = 2.2   # room for the two rows of the key
eval stack(words(cases), "Candidate readings: matched {/Symbol s} against the number of modes N")
set logscale x 2; set xrange [0.8 : 11]; set xtics ("1" 1, "2" 2, "4" 4, "8" 8)
# the key above the first panel, ending at its frame's right
set key at graph 1, graph 1 right bottom horizontal maxrows 1 samplen 2 width -1
do for [k = 1 : words(cases)] {
    c = word(cases, k)
    # the readings' points, one block per model
    set print $points
    do for [m = 1 : words(models)] {
        do for [i = 1 : words(readings)] {
            r = word(readings, i)
            if (model(r) eq word(models, m)) {
                f = match(c, r)
                print sprintf("%g %s %s %s", modes(r), datum(f, "#sigma"), datum(f, "#sigma_low"), datum(f, "#sigma_high"))
            }
        }
        print ""; print ""
    }
    unset print
    p = real(published_sigma(c, "published")); tol = real(published_sigma(c, "tolerance"))
    # the run's natural detuning, omega - 2 omega_1 (omega_1 of eq. 10)
    natural = real(datum("data/".c."-numerical.dat", "@omega")) - 2 * real(datum("data/".c."-match.dat", "#omega1_onemode"))
    set object 1 rect from graph 0, first p - tol to graph 1, first p + tol fc rgb "#fbd9b0" fs solid noborder behind
    set ylabel "{/Symbol s}"
    set label 1 sprintf("(%s) case %s", substr("abcdefgh", k, k), c) at graph 0, 1 left offset 0, character 0.6 front
    if (k == words(cases)) { set xlabel "N (modes)" }
    plot p with lines lc rgb "#e07b00" lw 2 title (k == 1 ? "published" : ""), \
         natural with lines ls 5 title (k == 1 ? "natural detuning" : ""), \
         for [m = 1 : words(models)] $points index (m - 1) using 1:2:3:4 with yerrorlines ls (m == 4 ? 1 : m + 1) pt (m == 4 ? 5 : 7) \
             title (k == 1 ? word(models, m) : "")
    unset object 1; unset key
}
unset multiplot
