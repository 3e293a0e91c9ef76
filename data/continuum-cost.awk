# The continuum study's cost, before it runs: each run of N modes costs
# t_8 (N / 8)^p core-seconds, t_8 the step time of the same reading at
# N = 8 in the last build's step log and p the growth its N = 4 and N = 8
# times show (an explicit step is bounded by the highest mode's frequency,
# which grows as N^2, and the right-hand side grows as N); a run whose
# N = 4 time is not logged (a case's own run) grows as the mean.  A run
# with the static correction costs as N + 2 modes: the correction's
# frequency is near the (N + 2)-th mode's (solvers/core/galerkin.h).
#   awk -v plan='CASE:N,N... ...' -v corrected='CASE:N,N... ...' -v cores=2 \
#       -f data/continuum-cost.awk build/steps.log
# plan, corrected: each case and the mode counts the study runs for it,
# without and with the correction.
$2 ~ /-reading-(nm|lagrangian|arclength)-[48](-tight|-second)?\.dat$/ { t[$2] = $3 }
# Each CASE:N,N... of a plan into counts[CASE], and its words into all.
function read_plan(list, counts, words,    cases, item, part, c) {
    cases = split(list, item, " ")
    for (c = 1; c <= cases; c++) {
        split(item[c], part, ":")
        counts[part[1]] = part[2]
        all = all (all == "" ? "" : "; ") part[1] " N = " part[2] words
    }
}
END {
    read_plan(plan, modes, "")
    read_plan(corrected, fixed, " corrected")
    for (k in t) {
        i = match(k, /-8(-tight|-second)?\.dat$/)
        if (!i) continue
        eight[k] = 1
        four = substr(k, 1, i) "4" substr(k, i + 2)
        if ((four in t) && t[four] > 0 && t[k] > 0) { p[k] = log(t[k] / t[four]) / log(2); pairs++; ps += p[k] }
    }
    for (k in eight) {
        name = k; sub(/^.*\//, "", name); sub(/-reading-.*/, "", name)
        n = split(modes[name], m, ",")
        for (j = 1; j <= n; j++) { s += t[k] * (m[j] / 8) ^ ((k in p) ? p[k] : ps / pairs); runs++ }
        n = split(fixed[name], m, ",")
        for (j = 1; j <= n; j++) { s += t[k] * ((m[j] + 2) / 8) ^ ((k in p) ? p[k] : ps / pairs); runs++ }
    }
    if (pairs)
        printf "continuum: %d runs (%s), estimated %.0f core-seconds (%.0f s on %d cores), from the N = 8 readings' run times in build/steps.log, growing as N^%.1f on average (%d pairs of N = 4 and 8)\n", runs, all, s, s / cores, cores, ps / pairs, pairs
    else
        print "continuum: no N = 4 and 8 run times in build/steps.log for an estimate (make readings records them)"
}
