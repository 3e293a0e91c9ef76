# A case's cost, before make case runs it: each of its three runs (the
# history, and the certificate's tight and second runs) costs what the
# same run of a registry case with the same model and mode count took in
# the last build's step log, in proportion to t_end; its other steps are
# cheap beside them.  Where no such run is logged, it says so.
#   awk -v name=NAME -v par=FILE -v cores=N -f data/case-cost.awk params/cases/*.par FILE build/steps.log
function reading(f, k) { return (f, k) in v ? v[f, k] : "" }
FILENAME ~ /\.par$/ {
    line = $0; sub(/#.*/, "", line)
    if (line ~ /=/) { k = line; sub(/=.*/, "", k); gsub(/[ \t]/, "", k)
                      x = line; sub(/^[^=]*=[ \t]*/, "", x); sub(/[ \t]+$/, "", x); v[FILENAME, k] = x }
    if (FNR == 1) files[++nf] = FILENAME
    next
}
$1 == "RUN" { t[$2] = $3 }
END {
    native = reading(par, "model") (reading(par, "model") == "nm1" ? "" : "-" reading(par, "modes"))
    split("numerical tight second", kind, " ")
    for (i = 1; i <= nf; i++) {
        f = files[i]; if (f == par) continue
        c = f; sub(/^.*\//, "", c); sub(/\.par$/, "", c)
        if (reading(f, "model") (reading(f, "model") == "nm1" ? "" : "-" reading(f, "modes")) != native) continue
        n1 = "data/" c "-numerical.dat"; n2 = "data/runs/" c "-tight.dat"; n3 = "data/runs/" c "-second.dat"
        if (!((n1 in t) && (n2 in t) && (n3 in t)) || reading(f, "t_end") + 0 <= 0) continue
        s = (t[n1] + t[n2] + t[n3]) * reading(par, "t_end") / reading(f, "t_end"); from = c; break
    }
    if (from == "")
        printf "case %s: no estimate (no run of %s in build/steps.log to scale from)\n", name, native
    else
        printf "case %s: its three runs (independent: they share %d cores) cost about %.0f core-seconds, scaled by t_end from %s's (build/steps.log)\n",
            name, cores, s, from
}
