# What one family table of an atlas shows, as Markdown bullets: where PM1's
# beat period is within the near and the far band of the numerical one, per mass (runs of
# neighbouring grid points), the largest difference, which points needed
# tighter tolerances to be certified (data/certified.sh), and which
# uncertified points could lie on the other side of a band's edge.
#   awk -v x=sigma -v near=0.01 -v far=0.1 -f report/atlas-findings.awk \
#       data/atlas/NAME/FAMILY.dat
# near and far: the atlas's bands (data/settings.dat).
function abs(v) { return v < 0 ? -v : v }
function fmt(v) { return sprintf("%.3g", v) }
function pct(v) { return sprintf("%g%%", 100 * v) }
function runs(m, band,    i, s, open, first, last, out) {
    out = ""; open = 0
    for (i = 1; i <= npt[m]; i++) {
        ok = (m, i) in rel && abs(rel[m, i]) < band
        if (ok && !open) { open = 1; first = xs[m, i] }
        if (ok) last = xs[m, i]
        if ((!ok || i == npt[m]) && open) {
            open = 0
            s = first == last ? x " = " fmt(first) : x " from " fmt(first) " to " fmt(last)
            out = out (out == "" ? "" : ", ") s
        }
    }
    return out == "" ? "nowhere" : "at " out
}
/^#/ || NF == 0 { next }
!names { for (i = 1; i <= NF; i++) col[$i] = i; names = 1; next }
{
    m = $(col["m"]); if (!(m in npt)) order[++nm] = m
    i = ++npt[m]; xs[m, i] = $(col[x])
    if ($(col["computed"]) != 1) { missing++; next }
    if ($(col["rtol"]) != "NaN") {
        rtol[++nrtol] = $(col["rtol"]); cert[nrtol] = $(col["certified"])
        if (!base || rtol[nrtol] > base) base = rtol[nrtol]
    }
    if ($(col["measured"]) != 1) { nobeat[m]++; nobeats++; next }
    r = $(col["tau_relative"]); rel[m, i] = r; measured++
    if (abs(r) < near) one++; else if (abs(r) < far) ten++; else beyond++
    if (!(m in worst) || abs(r) > abs(worst[m])) { worst[m] = r; at[m] = $(col[x]) }
    if ($(col["certified"]) != 1) {
        moved = $(col["tau_change"]) / $(col["tau"]); uncert++
        if (!uncert_lo || moved < uncert_lo) uncert_lo = moved
        if (moved > uncert_hi) uncert_hi = moved
        if (abs(abs(r) - near) < moved || abs(abs(r) - far) < moved) crossing = crossing (crossing ? "; " : "") "m = " fmt(m) ", " x " = " fmt($(col[x]))
    }
}
END {
    printf "- Of %d points with a measured beat, PM1's beat period is within %s of NM1's at %d, within %s-%s at %d and further at %d", measured, pct(near), one, pct(near), pct(far), ten, beyond
    if (nobeats) printf "; %d more had no beat within their run", nobeats
    if (missing) printf "; %d were not computed", missing
    print "."
    for (k = 1; k <= nm; k++) {
        m = order[k]
        printf "- m = %s: within %s %s; within %s %s", fmt(m), pct(near), runs(m, near), pct(far), runs(m, far)
        if (m in worst) printf ". Largest difference %+.1f%% (NM1's period %s) at %s = %s", 100 * worst[m], (worst[m] > 0 ? "longer" : "shorter"), x, fmt(at[m])
        if (nobeat[m]) printf "; %d point%s without a beat", nobeat[m], (nobeat[m] > 1 ? "s" : "")
        print "."
    }
    for (k = 1; k <= nrtol; k++)
        if (rtol[k] < base) {
            refined++; if (cert[k] == 1) refined_certified++
            if (!finest || rtol[k] < finest) finest = rtol[k]
        }
    if (refined) printf "- %d point%s missed the certificate at rtol %s and %s made again at tighter tolerances, down to rtol %s: %d of them %s then certified (the point tables below give each one's rtol).\n", refined, (refined > 1 ? "s" : ""), fmt(base), (refined > 1 ? "were" : "was"), fmt(finest), refined_certified, (refined_certified == 1 ? "was" : "were")
    else if (nrtol) printf "- Every computed point was certified at the atlas's own rtol %s, with no refinement.\n", fmt(base)
    if (uncert) {
        printf "- %d measured points are not certified: their period moved by %.2g to %.2g of itself under the certificate", uncert, uncert_lo, uncert_hi
        if (crossing) printf "; within that change of a band's edge, so that their band is uncertain: %s", crossing
        else printf "; none is within that change of a band's edge, so every band above stands"
        print "."
    }
}
