#!/bin/sh
# The atlas report as Markdown, from an atlas's plan, family tables and
# figures (make atlas): its method (the template report/text/atlas-method.md)
# and what it shows, generated from its tables (report/atlas-findings.awk).
#   sh report/make-atlas-report.sh PARAMFILE DATADIR FIGUREDIR > report/atlas.md
set -eu
. report/lookup.sh
par=$1 dir=$2 figs=$3
name=$(basename "$dir")
commit=$(git rev-parse HEAD 2>/dev/null || echo unknown)
git diff --quiet HEAD -- 2>/dev/null || commit="$commit (with uncommitted changes)"
families=$(awk '/^# family [0-9]+:/ { print $4 }' "$dir/plan.dat")

cat <<EOF2
# Numerical atlas: where the perturbation solution holds

Built by \`make atlas$( [ "$name" = default ] || { [ "$par" = "params/atlas-$name.par" ] && echo " ATLAS=$name" || echo " ATLAS=$par"; })\` at commit \`$commit\` from
\`$par\`: $(value "$dir/plan.dat" '#points') points, each run, certified and
compared with PM1 as *Method* says. Back to the [reproduction report](report.html).

EOF2
near=$(value data/settings.dat '#atlas_close') far=$(value data/settings.dat '#atlas_far')
pct() { awk -v v="$1" 'BEGIN { printf "%g%%", 100 * v }'; }
# The method's template names a point's tolerance as POINT: any point of
# this atlas, all of which atlas-point made with the same.
point=$(find "$dir/points" -name '*.dat' | sort | head -n 1)
method=$(mktemp)
trap 'rm -f "$method"' EXIT
sed "s|{{POINT:|{{$point:|g" report/text/atlas-method.md > "$method"
"$DATUM" -t "$method"
echo
echo "## What this atlas shows"
echo
echo "Generated from the family tables below; PM1 against NM1."
for f in $families; do
    x=$(awk '!/^#/ { print $2; exit }' "$dir/$f.dat")
    echo
    echo "**Family $f.**"
    echo
    awk -v x="$x" -v near="$near" -v far="$far" -f report/atlas-findings.awk "$dir/$f.dat"
done
echo
echo "## The grid"
echo
echo '```'
grep -v '^#' "$par" | sed '/^ *$/d'
echo '```'
echo
echo "## Summary"
echo
echo "Points of each family by how far NM1's beat period is from PM1's"
echo "(|tau_NM1 - tau_PM1| / tau_PM1), how many had no beat within their run, how"
echo "many were not computed, and how many of the measured ones carry a certificate."
echo
echo "| family | points | < $(pct $near) | $(pct $near)-$(pct $far) | > $(pct $far) | no beat in run | not computed | certified |"
echo "|---|---|---|---|---|---|---|---|"
for f in $families; do
    awk -v f="$f" -v near="$near" -v far="$far" '!/^#/ && NF > 4 && $1 + 0 == $1 && $3 == 1 {
        n++
        if ($4 != 1) { missing++; next }
        if ($5 != 1) { nobeat++; next }
        if ($6 == 1) cert++
        r = $9 < 0 ? -$9 : $9
        if (r < near) a++; else if (r < far) b++; else c++
    } END { printf "| %s | %d | %d | %d | %d | %d | %d | %d of %d |\n", f, n, a, b, c, nobeat, missing, cert, n - missing - nobeat }' "$dir/$f.dat"
done
echo
for f in $families; do
    table="$dir/$f.dat"
    x=$(awk '!/^#/ { print $2; exit }' "$table")
    file=$(awk '/^# family [^=]/ { print substr($4, 2, length($4) - 3); exit }' "$table")
    paper=$(awk -F '\t' -v f="$file" '$2 ~ "(^| )" f "( |$)" && $1 ~ /^fig1[0-3]$/ { sub(/^fig/, "", $1); print "Figure " $1 + 0 }' report/figures.tsv)
    echo "## Family $f${paper:+ ($paper)}"
    echo
    key() { sed -n "s/^$1 *= *//p" "$file" | sed 's/ *#.*//'; }
    # The energy starts in the beam when p20 > p10: Figure 8's p1max and
    # p2min then, else Figure 9's p1min and p2max.
    if awk -v a="$(key p10)" -v b="$(key p20)" 'BEGIN { exit !(b > a) }'; then
        start=beam e1=p1max c1=12 e2=p2min c2=21
    else
        start=mass e1=p1min c1=15 e2=p2max c2=18
    fi
    echo "Family \`$file\`: energy starting in the $start (p10 = $(key p10), p20 = $(key p20)), swept over $x."
    echo
    echo "![$f]($(echo "$figs" | sed 's|^figures/|../figures/|')/$f.png)"
    echo
    echo "[PDF]($(echo "$figs" | sed 's|^figures/|../figures/|')/$f.pdf). What the family shows is summed up under *What this atlas shows*."
    echo
    echo "Every point: the beat periods, their relative difference, those of the"
    echo "amplitude extremes that Figure $([ $start = beam ] && echo 8 || echo 9) plots, and the certificate."
    echo
    echo "| model | m | $x | tau numerical | tau PM1 | difference | $e1 diff. | $e2 diff. | certified |"
    echo "|---|---|---|---|---|---|---|---|---|"
    awk -v c1=$c1 -v c2=$c2 -v models="$(awk '/^# model [0-9]+:/ { printf "%s ", $4 }' "$table")" '
        function pct(v) { return v == "NaN" ? "" : sprintf("%+.2f%%", 100 * v) }
        function num(v) { return v == "NaN" ? "" : sprintf("%.5g", v) }
        BEGIN { split(models, name, " ") }
        # first pass: the atlas'"'"'s own rtol, the largest; a point kept at a
        # smaller one was refined (data/certified.sh)
        NR == FNR { if (!/^#/ && NF > 4 && $1 + 0 == $1 && $24 != "NaN" && $24 > base) base = $24; next }
        !/^#/ && NF > 4 && $1 + 0 == $1 {
            if ($4 != 1) status = "not computed"
            else if ($5 != 1) status = "no beat within t = " num($22)
            else status = $6 == 1 ? "yes" : sprintf("**no**: tau moved %.1e", $23 / $7)
            if ($4 == 1 && $24 != "NaN" && $24 < base) status = status sprintf(", at rtol %.0e", $24)
            printf "| %s | %.6g | %.6g | %s | %s | %s | %s | %s | %s |\n", name[$3], $1, $2, num($7), num($8), pct($9), pct($c1), pct($c2), status
        }' "$table" "$table"
    echo
done
