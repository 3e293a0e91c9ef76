#!/bin/sh
# The reproduction report as Markdown.  Its prose is the templates of
# report/text/ and report/judgements/ and the reasons of
# tests/published.tsv, every number in them filled from the data by
# bin/datum (which fails on a missing one); the tables come from the
# generated tables and data.  This script adds only structure: headings,
# lists and the tables it computes.
# Usage: sh report/make-report.sh > report/report.md
set -eu
. report/lookup.sh
fill() { "$DATUM" -t "$1"; }
# The commit the report was built at, not a prerequisite: a commit that
# changes none of the report's inputs does not rebuild it.
commit=$(git rev-parse HEAD 2>/dev/null || echo unknown)
git diff --quiet HEAD -- 2>/dev/null || commit="$commit (with uncommitted changes)"
# The programs that made the data, from the data files' first lines (not
# bin/, which holds whatever was built).
programs=$(for f in data/*.dat; do head -n 1 "$f"; done | sed -n 's/^# \([^ ]*\) \(sources:[0-9a-f]*\)$/`\1` \2/p' |
    sort -u | paste -sd ',' | sed 's/,/, /g')
body() { tail -n +2 "$1" | sed 's/^## /### /'; }  # a table file without its title
# rows TABLE: its row numbers, for value TABLE COLUMN ROW.
rows() { seq 1 "$(($(wc -l < "$1") - 1))"; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# first_figure_of CASE: the first figure that draws it.
first_figure_of() { for fc in $FIGURE_CASES; do [ "${fc#*=}" != "$1" ] || say "${fc%%=*}"; done | head -n 1; }
figure_number() { say "$1" | sed 's/fig0*//'; }

# The abstract first: pandoc sets it under the title, before the contents.
echo "---"
echo "abstract: |"
fill report/text/abstract.md | sed 's/^/  /'
echo "---"
echo
fill report/text/title.md
echo
fill report/text/intro.md
echo
# Every outcome and headline is bin/report-facts' (report/claims.tsv).
F=data/report-facts.dat
outcome() { value "$F" "@$1_outcome"; }
headline() { value "$F" "@$1_headline"; }
status() { echo "<span class=\"status-$(outcome "$1" | tr ' ' -)\">$(outcome "$1")</span>"; }

echo "## Figures at a glance"
echo
fill report/text/glance.md
echo
echo "::: gallery"
for r in $(rows report/figures.tsv); do
    fig=$(value report/figures.tsv figure "$r")
    n=$(figure_number "$fig")
    echo "::: card"
    say "[![Figure $n](../figures/$fig.png)](#figure-$n)"
    echo
    say "[Figure $n](#figure-$n): $(status "$fig"). $(headline "$fig")."
    echo ":::"
    echo
done
echo ":::"
echo
echo "## Glossary"
echo
fill report/text/glossary.md
echo
echo "## Verdict table {#verdicts}"
echo
echo "Each published number with its status and what it is, then ours, the"
echo "difference and the tolerance (half a unit of the last printed digit), as"
echo "\`make check\` checks them."
echo
sh tests/check-published.sh -t > "$work/verdicts.md"
echo "::: {#verdict-table}"
fill "$work/verdicts.md"
echo ":::"
echo
for n in 1 2 3 4; do
    say "## $(head -n 1 report/table$n.md | sed 's/^# //')"
    body report/table$n.md
    echo
done

echo "## Figures"
echo
fill report/text/figures.md
echo
printf 'Each case of the registry (`params/cases/`) also has its whole analysis on a page of its own (`make case CASE=NAME`): '
for c in $CASES; do say "[$c](cases/$c.html)"; done | paste -sd ',' | sed 's/,/, /g; s/$/./'
# The two figures of a case share its claims (report/judgements/
# case-claims.md), listed under the first where its template's marker
# asks for them, and pointed to from the second's.
previous_case=
for r in $(rows report/figures.tsv); do
    fig=$(value report/figures.tsv figure "$r")
    inputs=$(value report/figures.tsv data "$r") caption=$(value report/figures.tsv caption "$r")
    n=$(figure_number "$fig")
    case=$(case_of_figure "$fig")
    echo
    say "### Figure $n: $(outcome "$fig") {#figure-$n}"
    echo
    say "**$(headline "$fig").**"
    echo
    picture "../figures/$fig" "Figure $n"
    echo
    say "Larger: [PNG](../figures/$fig.png), [PDF](../figures/$fig.pdf); for a phone: [PNG](../figures/$fig-narrow.png)."
    echo
    say "**The paper's caption** (our notes in square brackets): *$caption*"
    echo
    fill "report/judgements/$fig.md" > "$work/figure.md"
    while IFS= read -r line; do
        case $line in
        "<!-- the case's claims -->") "$DATUM" -t report/judgements/case-claims.md block="$fig";;
        "<!-- the case's claims, under the first figure -->")
            first=$(first_figure_of "$case")
            say "- **The claims of its case** are listed under [Figure $(figure_number "$first")](#figure-$(figure_number "$first"))."
            ;;
        *) printf '%s\n' "$line";;
        esac
    done < "$work/figure.md"
    # restated against the continuum limit once the study is built (the
    # section on it says so where it is not)
    if [ -n "$case" ] && [ "$case" != "$previous_case" ] && [ -n "${CONTINUUM_FACTS-}" ]; then
        echo
        sh report/continuum-verdict.sh "$case"
    fi
    previous_case=$case
    echo
    echo "<details><summary>How it is drawn</summary>"
    echo
    say "Drawn by [\`figures/$fig.gp\`](../figures/$fig.gp)$( [ -n "$inputs" ] && echo " from:" || echo .)"
    echo
    case=$(case_of_figure "$fig")
    for f in $(say "$inputs" | sed "s/CASE/$case/g"); do
        case "$f" in
        params/*) say "- [\`$f\`](../$f), the parameter file";;
        *) from=$(value "$f" '@parameter file' 2>/dev/null || :)
           say "- [\`$f\`](../$f): written by \`$(head -n 1 "$f" | sed 's/^# \([^ ]*\).*/\1/')\`${from:+ from \`$from\`}";;
        esac
    done
    echo
    echo "</details>"
done

echo
echo "## Discrepancies"
for k in $(value "$F" @kinds); do
    [ "$(value "$F" "#published_differ_$k")" -gt 0 ] || continue
    echo
    say "### Differences that are $(value "$F" "@kind_$k")"
    for r in $(rows tests/published.tsv); do
        [ "$(value tests/published.tsv kind "$r")" = "$k" ] || continue
        id=$(value tests/published.tsv id "$r") source=$(value tests/published.tsv source "$r")
        value tests/published.tsv reason "$r" > "$work/reason.md"
        value tests/published.tsv quantity "$r" > "$work/quantity.md"
        quantity=$(fill "$work/quantity.md")
        reason=$(fill "$work/reason.md")
        echo
        say "**$quantity** ($source; \`$id\`): $reason"
    done
done

echo
echo "### The match drawn {#the-match-drawn}"
echo
fill report/text/matching.md
echo
picture ../figures/matching "The match drawn"
echo
echo "### Candidate readings of the matched sigma"
echo
fill report/text/readings.md
echo
picture ../figures/readings "Candidate readings"
echo
echo "The table's matched sigma drawn against the number of modes, each with its interval, one curve a model, each drawn wider than the next so that readings that agree all show, a ring about the reading the case's figures draw, with the published value and the run's natural detuning (panels (a), (c), (e), (g)); and each one's distance from the published value in units of its printed tolerance, on a log scale (panels (b), (d), (f), (h)), where the tolerance's band, far thinner than a line on the left, is everything below 1: a reading there fits (\`figures/readings.gp\`; [PDF](../figures/readings.pdf))."
echo
# The decisive columns first, so that a narrow screen shows them; whether
# each fits is bin/report-facts' (data/report-facts.dat).
echo "::: {#readings-table}"
echo "| case | reading | sigma | fits | published | interval | beat period | change | energy |"
echo "|---|---|---|---|---|---|---|---|---|"
for c in $CASES; do
    pub=$(published "data/$c-match.dat" '#sigma')
    [ -n "$pub" ] || continue # a case of the registry that the paper has not
    native=$(value "data/$c-numerical.dat" @model)
    [ "$native" = nm ] && native="nm-$(value "data/$c-numerical.dat" @modes)"
    for m in data/$c-match.dat data/$c-reading-*-match.dat; do
        # the readings make lists (READING_DATA), not older ones left in data/
        [ "$m" = "data/$c-match.dat" ] || case " $READING_DATA " in *" $m "*) ;; *) continue;; esac
        stem=${m#data/}; stem=${stem%-match.dat}
        r=${stem#"$c-reading-"}
        [ "$m" = "data/$c-match.dat" ] && r="$native (the figures' run)"
        cert=$(value "$m" '#certified')
        change=$(printf '%.2g' "$(value "$m" '#tau_change')"); [ "$cert" = 1 ] || change="**$change: not certified**"
        # refined (data/certified.sh): the rtol of the runs that were kept
        rt=$(value "$m" '#rtol')
        [ "$rt" = "$(value "data/$c-numerical.dat" '#rtol')" ] || change="$change, at rtol $(printf '%.0e' "$rt")"
        interval=$(say "{{ interval($m:#sigma_low, $m:#sigma_high) }}" | "$DATUM" -t -)
        printf '| %s | %s | %.8g | %s | %s | %s | %.6g +- %.2g | %s | %s |\n' "$c" "$r" "$(value "$m" '#sigma')" \
            "$(value "$F" "@${stem}_fits")" "$pub" "$interval" \
            "$(value "$m" '#tau_measured')" "$(value "$m" '#tau_spread')" "$change" "$(energy "$m")"
    done
    printf '| %s | natural detuning | %.6f | %s | %s | | | | |\n' "$c" "$(value "$F" "#${c}_natural")" "$(value "$F" "@${c}_natural_fits")" "$pub"
done
echo ":::"
echo
echo "Which readings, and whether the natural detuning, each published sigma fits, from the table above:"
echo
for c in $CASES; do
    [ -n "$(published "data/$c-match.dat" '#sigma')" ] || continue
    say "- Figures $(figure_numbers "$c" -): $(value "$F" "@${c}_fitting")."
done
echo
fill report/text/readings-after.md

echo
echo "## Beyond the paper"
echo
fill report/text/beyond.md
echo
sh report/atlas-section.sh
echo
sh report/continuum-section.sh $CASES
echo
echo "## How to cite"
echo
echo "The paper, and this reproduction at the commit it was built from (the commit's date; the repository has no licence file yet, so ask its maintainers before reusing its code):"
echo
paper() { value report/paper.tsv "$1" 1; }
date=$(git log -1 --format=%cs 2>/dev/null || echo unknown)
echo '```bibtex'
echo "@article{siddiqui2000,"
say "  author  = {$(paper authors | sed 's/, / and /g; s/ and and / and /')},"
say "  title   = {$(paper title)},"
say "  journal = {$(paper journal)}, volume = {$(paper volume)}, number = {$(paper issue)},"
say "  pages   = {$(paper pages | sed 's/-/--/')}, year = {$(paper year)}, doi = {$(paper doi)}"
echo "}"
echo "@misc{reproduction,"
say "  title   = {A reproduction of: $(paper title)},"
say "  note    = {commit $commit},"
say "  year    = {${date%%-*}}, date = {$date}"
echo "}"
echo '```'
echo
echo "## Environment"
echo
say "Built by \`make report\` at commit \`$commit\`, from data made by $programs (each data file's first line names its program and source id)."
echo
sh report/environment.sh
echo
fill report/text/reproducing.md
