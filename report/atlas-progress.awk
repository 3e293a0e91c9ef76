# One atlas point's progress line from its file (atlas-point): the beat
# period beside PM1's, or why there is none.
$2 == "result" { r[$3] = $5 }
END {
    if (!r["measured"])
        printf "no beat within t_end = %.6g", r["t_end"]
    else if ("tau_pm1" in r)
        printf "tau %.6g, PM1 %.6g (%+.2f%%)", r["tau"], r["tau_pm1"], 100 * r["tau_relative"]
    else
        printf "tau %.6g, PM1 has no finite beat", r["tau"]
    if ("certified" in r && !r["certified"])
        printf ", NOT certified"
}
