#!/bin/sh
# The atlas report as Markdown, from an atlas's plan, family tables, facts
# and figures (make atlas): its method (the template
# report/text/atlas-method.md) and what it shows, as bin/atlas-facts
# decides it for each family (DATADIR/facts/FAMILY.dat).  Only lookups.
#   sh report/make-atlas-report.sh PARAMFILE DATADIR FIGUREDIR > report/atlas.md
set -eu
. report/lookup.sh
par=$1 dir=$2 figs=$3
name=$(basename "$dir")
commit=$(git rev-parse HEAD 2>/dev/null || echo unknown)
git diff --quiet HEAD -- 2>/dev/null || commit="$commit (with uncommitted changes)"
# the families, in the plan's order: the atlas's family files
files=$(value "$dir/plan.dat" @families | tr ',' ' ')
page_figs=$(say "$figs" | sed 's|^figures/|../figures/|')

cat <<EOF2
# Numerical atlas: where the perturbation solution holds

Built by \`make atlas$( [ "$name" = default ] || { [ "$par" = "params/atlas-$name.par" ] && say " ATLAS=$name" || say " ATLAS=$par"; })\` at commit \`$commit\` from
\`$par\`: $(value "$dir/plan.dat" '#points') points, each run, certified and
compared with PM1 as *Method* says. Back to the [reproduction report](report.html).

EOF2
# The method's template names a point's tolerance as {point}: any point
# of this atlas, all of which atlas-point made with the same.
"$DATUM" -t report/text/atlas-method.md point="$(find "$dir/points" -name '*.dat' | sort | head -n 1)"
echo
echo "## What this atlas shows"
echo
sh report/atlas-findings.sh "$dir"
echo
echo "## The grid"
echo
echo '```'
grep -v '^#' "$par" | sed '/^ *$/d'
echo '```'
echo
echo "## Summary"
echo
first=$(basename "$(say "$files" | awk '{ print $1 }')" .par)
"$DATUM" -t - facts="$dir/facts/$first.dat" <<'EOF2'
Points of each family by how far the beat period of {{{facts}:@model}} is from
PM1's (|tau - tau_PM1| / tau_PM1), how many had no beat within their run,
how many were not computed, and how many of the measured ones carry a
certificate.

| family | points | < {{{facts}:#near_percent}}% | {{{facts}:#near_percent}}-{{{facts}:#far_percent}}% | > {{{facts}:#far_percent}}% | no beat in run | not computed | certified |
|---|---|---|---|---|---|---|---|
EOF2
for file in $files; do
    f=$(basename "$file" .par)
    printf '| %s ' "$f"
    "$DATUM" -t - facts="$dir/facts/$f.dat" <<'EOF2'
| {{{facts}:#points}} | {{{facts}:#near}} | {{{facts}:#middle}} | {{{facts}:#far}} | {{{facts}:#nobeat}} | {{{facts}:#missing}} | {{{facts}:#certified}} of {{{facts}:#measured}} |
EOF2
done
echo
for file in $files; do
    f=$(basename "$file" .par)
    F=$dir/facts/$f.dat
    say "## Family $f"
    echo
    "$DATUM" -t - facts="$F" <<'EOF2'
Family `{{{facts}:@family_file}}`: energy starting in the {{{facts}:@start}} (p10 = {{{facts}:#p10 | %g}}, p20 = {{{facts}:#p20 | %g}}), swept over {{{facts}:@sweep}}.
EOF2
    echo
    picture "$page_figs/$f" "$f"
    echo
    say "[PDF]($page_figs/$f.pdf), [PNG for a phone]($page_figs/$f-narrow.png). What the family shows is summed up under *What this atlas shows*. Every point, with its beat periods, their relative difference, its amplitudes and certificate, is a row of [\`$dir/$f.dat\`](../$dir/$f.dat), its columns named in its header."
    echo
done
