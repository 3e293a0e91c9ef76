#!/bin/sh
# The run time of each stage of the pipeline, from the log that every step
# appends to (solvers/step.sh): the latest time of each target, summed by
# the step's label.  The times are the machine's of the last build, and
# change from run to run, so they have their own page.
# Usage: sh report/timings.sh build/steps.log > report/timings.md
set -eu
. report/lookup.sh
log=$1
echo "# Run times of the last build"
echo
say "From \`$log\`: for each kind of step, how many targets it has made and"
echo "their seconds summed, each target's latest time (core-seconds when make"
echo "ran them in parallel, inflated when other work shared the cores), on the"
echo "machine the report's *Environment* names. *-tight* and *-second* runs are"
echo "a certificate's: its run at tighter tolerances and with the second"
echo "integrator. Back to the [reproduction report](report.html)."
echo
echo "| step | what it makes | targets | seconds | longest |"
echo "|---|---|---|---|---|"
[ -f "$log" ] || { echo "| - | no step log yet | | | |"; exit 0; }
awk '{ last[$2] = $3; label[$2] = $1 }
    END { for (t in last) { l = label[t]; n[l]++; s[l] += last[t]; if (last[t] > top[l]) { top[l] = last[t]; at[l] = t } }
          for (l in n) printf "%s %d %.1f %.1f %s\n", l, n[l], s[l], top[l], at[l] }' "$log" | sort -k3 -n -r |
while read -r l n s top at; do
    case $l in
    BUILD) what="CVODE from Debian's source";; CC|AR|LD) what="the programs";;
    FEM) what="Table 3's frequencies";; PM1) what="perturbation solutions";;
    RUN) what="numerical integrations";; MATCH) what="beat periods and matched sigma";;
    ENVEL) what="envelopes for the figures";; STFT) what="spectra";; PLOT) what="figures";;
    TEXT|HTML) what="tables and pages";; PLAN|TABLE) what="atlas plans and tables";; *) what="";;
    esac
    say "| $l | $what | $n | $s | $top (\`$at\`) |"
done
echo
echo "By part of the pipeline (each target's latest time, summed):"
echo
echo "| part | targets | seconds |"
echo "|---|---|---|"
awk '{ last[$2] = $3 }
    END { for (t in last) {
              if (t ~ /^data\/continuum\//) p = "the continuum study (make continuum)"
              else if (t ~ /^(data|figures)\/atlas\/|^report\/atlas/) p = "the atlases (make atlas, the report'"'"'s quick atlas)"
              else if (t ~ /-reading-/) p = "the candidate readings"
              else if (t ~ /^(build|bin)\//) p = "the programs and CVODE"
              else p = "the cases, sweeps, figures and report"
              n[p]++; s[p] += last[t] }
          for (p in n) printf "%s\t%d\t%.1f\n", p, n[p], s[p] }' "$log" | sort -t "$(printf '\t')" -k3 -n -r |
while IFS="$(printf '\t')" read -r p n s; do say "| $p | $n | $s |"; done
