#!/bin/sh
# The reproduction report as Markdown, from the generated tables, figures
# and data and from tests/published.tsv (the one place published values
# are kept).  Usage: sh report/make-report.sh > report/report.md
. report/lookup.sh
# The commit the report was built at, not a prerequisite: a commit that
# changes none of the report's inputs does not rebuild it.  Each data
# file's first line names the source id of the program that made it.
commit=$(git rev-parse HEAD 2>/dev/null || echo unknown)
git diff --quiet HEAD -- 2>/dev/null || commit="$commit (with uncommitted changes)"
# The programs that made the data, from the data files' first lines (not
# bin/, which holds whatever was built).
programs=$(for f in data/*.dat; do head -n 1 "$f"; done | sed -n 's/^# \([^ ]*\) \(sources:[0-9a-f]*\)$/`\1` \2/p' |
    sort -u | paste -sd ',' | sed 's/,/, /g')
body() { tail -n +2 "$1" | sed 's/^## /### /'; }  # a table file without its title
fmt() { awk -v x="$1" -v d="$2" 'BEGIN { printf "%.*f", d, x }'; }

cat <<EOF2
# Reproduction report: Siddiqui, Golnaraghi & Heppler, J. Sound Vib. 229(5), 2000

Built by \`make report\` at commit \`$commit\` from data made by the programs
(with the source ids that every data file's first line records) $programs. Every number below was
computed by the programs in \`bin/\` from the parameter files in \`params/\`;
the published values come only from \`tests/published.tsv\`, which
\`make check\` checks at the precision the paper printed. Figure and table
captions are the paper's, with the slips that report/reading-notes.md records marked.

EOF2
total=$(tail -n +2 tests/published.tsv | wc -l)
same=$(awk -F '\t' 'NR > 1 && $7 == "reproduced"' tests/published.tsv | wc -l)
echo "**Verdict:** of $total published numbers checked, $same are reproduced"
echo "at their printed precision and $((total - same)) differ; each difference is"
echo "explained, with evidence, under *Discrepancies*."
echo
echo "## Verdict table"
echo
echo "Each published number, ours, the difference, the tolerance (half a unit"
echo "of the last printed digit) and the status, as \`make check\` checks them."
echo
sh tests/check-published.sh -t
echo
for n in 1 2 3 4; do
    echo "## $(head -n 1 report/table$n.md | sed 's/^# //')"
    body report/table$n.md
    echo
done
echo "## Figures"
# Fields split on a non-blank separator: a tab in IFS would merge the
# empty inputs field of Figure 1 with its caption.
us=$(printf '\037')
tail -n +2 report/figures.tsv | tr '\t' "$us" | while IFS=$us read -r fig inputs caption; do
    n=$(echo "$fig" | sed 's/fig0*//')
    echo
    echo "### Figure $n"
    echo
    echo "*$caption*"
    echo
    echo "[![Figure $n](../figures/$fig.png)](../figures/$fig.pdf)"
    echo
    echo "[Figure $n as PDF](../figures/$fig.pdf)"
    echo
    if [ -z "$inputs" ]; then
        echo "Drawn by \`figures/$fig.gp\`."
    else # a blank line, or Markdown runs the list into the sentence
        printf 'Drawn by `figures/%s.gp` from:\n\n' "$fig"
    fi
    for f in $inputs; do
        case "$f" in
        params/*) echo "- \`$f\`, the parameter file";;
        *) echo "- \`$f\`: $(awk 'NR == 1 { print "`" $2 " " $3 "`" } /^# parameter file:/ { sub(/^# parameter file: /, ""); print "from " $0; exit }' "$f" | tr '\n' ' ')";;
        esac
    done
done

echo
echo "## Discrepancies"
awk -F '\t' 'NR > 1 && $7 == "differs" { print $1 "\t" $2 "\t" $3 "\t" $11 }' tests/published.tsv |
while IFS='	' read -r id source quantity reason; do
    echo
    echo "### $id ($source): $quantity"
    echo
    echo "$reason"
done
echo
echo "### Candidate readings of the matched sigma"
echo
echo "Each case's run repeated with other models (same omega, initial values and"
echo "tolerance, over at least 5.5 of its beat periods), every one matched by"
echo "Algorithm 4.1 against the same one-mode tau_b(sigma) and certified: run"
echo "again at a hundredth of its tolerances and with CVODE Adams at a"
echo "thousandth, the beat period may change by at most 1e-4 of itself"
echo "(*change*, the larger of the two). The interval of"
echo "sigma covers the beat spread and the certificate's change of sigma."
echo "*energy*: the drift of the exact invariant of nm1 (eq. 9) and of the"
echo "energy-conserving model, or the variation of eqs. (3)-(4), which conserve"
echo "none. *natural* is omega - 2 omega_1 with the one-mode omega_1 of eq. (10)."
echo "A published value *fits* a reading when it agrees with it at the printed"
echo "precision."
echo
echo "| case | published | reading | beat period | change | energy | sigma | interval | fits |"
echo "|---|---|---|---|---|---|---|---|---|"
for c in fig02-03 fig04-05 fig14-15 fig16-17; do
    pub=$(published "data/$c-match.dat" '#sigma')
    native=$(sed -n 's/^model *= *//p' params/$c.par)
    [ "$native" = nm ] && native="nm-$(sed -n 's/^modes *= *//p' params/$c.par)"
    for m in data/$c-match.dat data/$c-reading-*-match.dat; do
        r=$(echo "$m" | sed "s|data/$c-reading-||; s|-match.dat||")
        [ "$m" = "data/$c-match.dat" ] && r="$native (the figures' run)"
        s=$(value "$m" '#sigma'); lo=$(value "$m" '#sigma_low'); hi=$(value "$m" '#sigma_high')
        fits=$(awk -v s="$s" -v p="$pub" 'BEGIN { d = s - p; if (d < 0) d = -d; print (d <= 0.00005 ? "yes" : "") }')
        cert=$(value "$m" '#certified')
        change=$(printf '%.2g' "$(value "$m" '#tau_change')"); [ "$cert" = 1 ] || change="**$change: not certified**"
        printf '| %s | %s | %s | %.6g +- %.2g | %s | %s | %.6f | [%.6f, %.6f] | %s |\n' "$c" "$pub" "$r" \
            "$(value "$m" '#tau_measured')" "$(value "$m" '#tau_spread')" "$change" "$(energy "$m")" "$s" "$lo" "$hi" "$fits"
    done
    w=$(awk '/^# omega =/ { print $4; exit }' "data/$c-numerical.dat")
    nat=$(awk -v w="$w" -v w1="$(value "data/$c-match.dat" '#omega1_onemode')" 'BEGIN { printf "%.6f", w - 2 * w1 }')
    fits=$(awk -v s="$nat" -v p="$pub" 'BEGIN { d = s - p; if (d < 0) d = -d; print (d <= 0.00005 ? "yes" : "") }')
    echo "| $c | $pub | natural detuning | | | | $nat | | $fits |"
done
cat <<'EOF2'

Readings the published values fit: Figures 2-3 fit the paper's own
procedure (NM1). Figures 14-15 (-0.0008) fit the energy-conserving model
(`lagrangian`, the full acceleration of the mass in the s-equation) at
N = 4 only, at one printed digit: the model is not converged in the number
of modes (compare its rows at N = 1, 2, 4 and 8), so the fit suggests, but
does not prove, that the computation behind the published value kept the
terms that eq. (3) drops. Figures 16-17 (-0.0097) equal the natural
detuning of the run, a hypothesis for their origin: no reading we have run
gives it as a matched sigma. Figures 4-5 (-0.0085) fit no certified
reading.

## Beyond the paper

- **Exact frequencies beside the FEM** (Table 3): the exact frequency
  equation of the beam with a point mass confirms every FEM value of
  Table 3 to 2e-10 or better (2e-12 for the fundamental), and so shows
  which published digits are slips.
- **Exact phases beside eq. (41)** (Figures 2-5, panel b): report/reading-notes.md shows
  that (41) is not an integral of (16); its phases (dashed) are singular
  wherever xi = 2/3, while the exact phases (solid), integrals of the third
  kind, agree with a direct integration of (16) to 3e-11.
- **Convergence in the number of Galerkin modes** and **two
  energy-conserving completions** (the mass's velocity vertical,
  `lagrangian`, or along the beam's tangent, `arclength`; derived in
  `report/reading-notes.md`): the candidate-readings table above, rows
  nm-1 ... nm-8, lagrangian-1 ... lagrangian-8 and arclength-1 ...
  arclength-8.
- **Convergence certificates**: every matched beat period above is
  repeated at a hundredth of its tolerances and with a second, independent
  integrator (CVODE Adams, at a thousandth); `make check` fails if one
  changes by more than it states. The Figure 4-5 orbit, which passes close to the separatrix, is
  regular: its beats agree to a few 1e-6, and its period moves smoothly
  with the initial values.
- **The numerical atlas** ([atlas.html](atlas.html), built by `make
  atlas`, not by `make report`): NM1 run beside PM1 at every grid point
  of the four sweep families of Figures 10-13, each point certified, with
  maps of where PM1's beat period is within 1% and 10% of NM1's.

## Reproducing this report

    make deps figures report
    make check check-slurm

`make -j2 figures report` rebuilds everything from `params/`; reruns
give byte-identical data, tables and figures (`tests/test-repeat.sh`).
EOF2
