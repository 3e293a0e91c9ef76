# One family of the numerical atlas (make atlas): (a) PM1's beat period
# (lines, the family's curves file) and the numerical models' (markers, the
# family's table), (b) their relative difference, (c) where PM1 holds for
# NM1: |tau_NM1 - tau_PM1| / tau_PM1 below 1%, below 10%, above, no beat
# within the run, or not computed.  Make passes table and curves.
width = 16; height = 21
load "figures/style.gp"
set datafile missing "NaN"
xvar = system(sprintf("awk '!/^#/ { print $2; exit }' %s", table))
masses = system(sprintf("awk '!/^#/ && NF > 4 && $1 + 0 == $1 && !($1 in s) { s[$1]; printf \"%%.10g \", $1 }' %s", table))
models = system(sprintf("awk '/^# model [0-9]+:/ { printf \"%%s \", $4 }' %s", table))
family = system(sprintf("awk '/^# family [^=]/ { print $3; exit }' %s", table))
xrange = system(sprintf("awk '!/^#/ && NF > 4 && $1 + 0 == $1 { if (n++ == 0 || $2 < lo) lo = $2; if (n == 1 || $2 > hi) hi = $2 } END { print lo, hi }' %s", table))
xlo = real(word(xrange, 1)); xhi = real(word(xrange, 2))
pad = (xhi > xlo ? xhi - xlo : 1) * 0.03
set xrange [xlo - pad:xhi + pad]
N = words(masses); M = words(models)
xlabel = (xvar eq "se") ? "s_e" : "{/Symbol s}"
ok(c) = column("computed") == 1 && column("measured") == 1
set multiplot layout 3, 1 title "Atlas: ".family." (lines PM1, markers numerical)"
set lmargin 13
set xlabel xlabel
set key outside right top font ",8"
set logscale y
set ylabel "{/Symbol t}_b"
set label 1 "(a)" at graph -0.12, graph 1.06
plot for [i = 1:N] curves using xvar:(pick("m", real(word(masses, i)), "tau_b")) \
         with lines lw 1.2 lc rgb ramp(i, N) title "PM1 m = ".word(masses, i), \
     for [j = 1:M] for [i = 1:N] table \
         using xvar:(column("model") == j && ok(0) ? pick("m", real(word(masses, i)), "tau") : NaN) \
         with points pt (4 + 2 * (j - 1)) ps 0.9 lc rgb ramp(i, N) \
         title (i == 1 ? word(models, j) : "")
unset logscale y
set ylabel "(tau_{NM} - tau_{PM1}) / tau_{PM1}  [%]"
set label 1 "(b)"
set yrange [*:*]
plot 1 with lines dt 2 lc rgb "#7a7a7a" title "±1%", -1 with lines dt 2 lc rgb "#7a7a7a", \
     for [j = 1:M] for [i = 1:N] table \
         using xvar:(column("model") == j ? pick("m", real(word(masses, i)), "tau_relative") * 100 : NaN) \
         with linespoints pt (4 + 2 * (j - 1)) ps 0.9 lc rgb ramp(i, N) \
         title (j == 1 ? "m = ".word(masses, i) : "")
set label 1 "(c)"
set ylabel "m"
set yrange [*:*]
set offsets 0, 0, graph 0.1, graph 0.1
category(c) = column("computed") != 1 ? 4 : column("measured") != 1 ? 3 : \
    abs(column("tau_relative")) < 0.01 ? 0 : abs(column("tau_relative")) < 0.1 ? 1 : 2
first_model(v) = column("model") == 1 ? v : NaN
set title "|{/Symbol t}_{NM} - {/Symbol t}_{PM1}| / {/Symbol t}_{PM1} for ".word(models, 1) font ",9"
plot table using xvar:(first_model(category(0) == 0 ? $1 : NaN)) with points pt 5 ps 1.6 lc rgb "#2a8a3e" title "< 1%", \
     table using xvar:(first_model(category(0) == 1 ? $1 : NaN)) with points pt 5 ps 1.6 lc rgb "#e0a020" title "1-10%", \
     table using xvar:(first_model(category(0) == 2 ? $1 : NaN)) with points pt 5 ps 1.6 lc rgb "#b8321a" title "> 10%", \
     table using xvar:(first_model(category(0) == 3 ? $1 : NaN)) with points pt 4 ps 1.6 lc rgb "#7a7a7a" title "no beat in run", \
     table using xvar:(first_model(category(0) == 4 ? $1 : NaN)) with points pt 2 ps 1.6 lc rgb "#000000" title "not computed"
unset multiplot
