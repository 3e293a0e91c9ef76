#!/bin/sh
# continuum-facts decides what the report states on the continuum study;
# here on made-up tables that bin/continuum-limit builds from made-up
# matches whose beat periods and sigma follow closed forms, L + C / N^2
# (exact limits, in range) or values that change sign (no limit).
# Case "beam" (four modes, published sigma -0.0010 +- 0.00005):
#   nm          sigma's limit -0.0010: fits;
#   lagrangian  sigma's limit -0.0020, 20 tolerances away: does not fit;
#   arclength   sigma and tau change sign: no limit, nothing to fit.
# Case "one" (eq. 9): its N-mode sigma is another detuning, never fitted.
# Case "free" (four modes, no published sigma): none published.
# The static correction of "beam": nm's estimate at the modes' limit
# (agrees), lagrangian's 5 away with errors of 1e-9 (disagrees),
# arclength's modes have no limit (not asked).  Then the summary counts,
# and a world in which two cases agree: the second discretisation passes.
# Bad input (a missing table, no models) is refused: exit 2, no file.
SUITE=continuum-facts
. tests/lib.sh
B=$PWD/$BIN
mkdir -p "$dir/data/continuum" "$dir/tests"
cd "$dir" || exit 1
printf 'id\tfile\tcolumn\trow\tpublished\ttolerance\nbeam.sigma\tdata/beam-match.dat\t#sigma\t-\t-0.0010\t0.00005\n' > tests/published.tsv
for c in beam free; do printf '# model = nm  (made up)\n' > data/$c-numerical.dat; done
printf '# model = nm1  (made up)\n' > data/one-numerical.dat
# table CASE-MODEL TAU SIGMA: the table of matches at N = 1 .. 16 whose
# tau and sigma are awk expressions in n.
table() {
    rows=
    for n in 1 2 4 8 16; do
        awk -v n=$n "BEGIN { printf \"# sigma-match (made up)\\n# result tau_measured = %.17g\\n# result sigma = %.17g\\n# result tau_change = 1e-9\\n# result certified = 1\\n\", $2, $3 }" > "data/continuum/$1-$n-match.dat"
        rows="$rows $n=data/continuum/$1-$n-match.dat"
    done
    "$B/continuum-limit" -q -o "data/continuum/$1.dat" rows="$rows" paper_modes=4 near=0.01
}
table beam-nm '100 + 30 / n^2' '-0.0010 - 0.01 / n^2'
table beam-lagrangian '100 + 30 / n^2' '-0.0020 - 0.01 / n^2'
table beam-arclength '100 + (n == 2 || n == 8 ? 3 : -3) / n' '-0.0010 + (n == 2 || n == 8 ? 0.001 : -0.001) / n'
table beam-nm-static '100 + 3 / n^2' '-0.0010'
table beam-lagrangian-static '105 + 3 / n^2' '-0.0010'
table beam-arclength-static '100 + 3 / n^2' '-0.0010'
for m in nm lagrangian arclength; do
    table one-$m '200 + 30 / n^2' '-0.005'
    table free-$m '100 + 0.03 / n^2' '-0.003 - 0.0001 / n^2'
done
cp data/one-numerical.dat data/again-numerical.dat
for m in nm lagrangian arclength; do cp data/continuum/one-$m.dat data/continuum/again-$m.dat; done
"$B/continuum-facts" -q -o facts.dat study_cases='beam one free again' static_cases=beam
f() { "$B/datum" facts.dat "$1"; }
check() { # WHAT KEY EXPECTED
    got=$(f "$2")
    [ "$got" = "$3" ] && pass "$1: $2 = $3" || fail "$1: $2 = '$got', not '$3'"
}
check "sigma's limit at the published value" @beam_nm_fits yes
check "sigma's limit 20 tolerances off" @beam_lagrangian_fits no
check "sigma changes sign: its last value, -0.00106 +- 0.00019, against -0.0010 +- 0.00005" @beam_arclength_fits "yes: not a limit"
check "a case of eq. (9)" @one_nm_fits "another detuning"
check "a case of eq. (9)" @one_one_mode yes
check "a case of eq. (9), its mode count" @one_nm_near "one-mode run"
check "the first case of eq. (9) gives the reason" @one_verdict_kind one-mode
check "a second case of eq. (9) refers to it" @again_verdict_kind one-mode-again
check "a second case of eq. (9) refers to the first" @again_one_mode_first one
check "no published sigma" @free_nm_fits "none published"
check "30/16 = 1.9% from the limit" @beam_nm_near "not within"
check "0.03/16 = 0.0019% from the limit" @free_nm_near within
check "no limit, nothing near" @beam_arclength_near "no limit"
check "an order of 2" @beam_nm_order 2
check "no order where no limit" @beam_arclength_order -
check "the static estimate at the limit" @beam_nm_agrees yes
check "the static estimate 5 from the limit" @beam_lagrangian_agrees no
check "the modes without a limit" @beam_arclength_agrees "no limit"
check "two pairs checked" '#continuum_checked' 2
check "one agrees" '#continuum_agree' 1
check "one disagrees" '#continuum_disagree' 1
check "the case that disagrees" @continuum_disagreeing beam
check "a disagreement" @continuum_second unchecked
v=$(f @beam_verdict)
case $v in
*"tends to -0.00100 for eqs. 3-4 as printed and -0.00200 for the Lagrangian completion."*"For the arclength completion the matched \$\\sigma\$'s differences in N do not shrink steadily"*"it is -0.00106 +- 0.0004 for the arclength completion"*"fits the estimate of eqs. 3-4 as printed and the arclength completion:"*"more than 1% from its limit for eqs. 3-4 as printed and the Lagrangian completion."*)
    pass "the case's verdict names each limit, the unsettled model, the fit and the distance: $v" ;;
*) fail "the case's verdict: $v" ;;
esac
case $(f @free_verdict) in
*"publishes no \$\\sigma\$"*"within 1% of its limit for eqs. 3-4 as printed, the Lagrangian completion and the arclength completion."*)
    pass "a case with no published sigma says so" ;;
*) fail "no published sigma: $(f @free_verdict)" ;;
esac
case $(f @one_verdict) in
*"fits"*) fail "a case of eq. (9) is fitted: $(f @one_verdict)" ;;
*"not compared"*"another detuning"*) pass "a case of eq. (9): its sigma is not compared with the published one" ;;
*) fail "a case of eq. (9): $(f @one_verdict)" ;;
esac
check "a case of eq. (9), its cell" @one_nm_near_cell "one-mode run"
check "the beat periods listed, 100 + 30/N^2" @beam_nm_taus "130, 107.5, 101.875, 100.469, 100.117"
# The report's section and verdicts from these facts: a row for each case
# and model, one for each corrected one, each cell the facts' or the
# table's, and the one-mode case's verdict its own text.  (The section's
# prose names the tables of a case of the paper's: here copies of beam's.)
ln -s "$OLDPWD/report" report
for t in $(grep -o 'data/continuum/[^:}]*\.dat' report/text/continuum.md | sort -u); do
    cp data/continuum/beam-nm.dat "$t"
done
printf '# result omega1_onemode = 0.5\n' > data/one-match.dat
printf '# model = nm1  (made up)\n# omega = 1.1  (made up)\n' > data/one-numerical.dat
CONTINUUM_FACTS=facts.dat CONTINUUM_MODELS='nm lagrangian arclength' CONTINUUM_STATIC_CASES=beam BIN=$B \
    sh report/continuum-section.sh beam one free > section.md 2> err; rc=$?
rows=$(grep -c '^| \(beam\|one\|free\) | [a-z]* |' section.md)
static_rows=$(grep -c '^| beam | [a-z]* + static |' section.md)
[ $rc -eq 0 ] && [ "$rows" = 9 ] && [ "$static_rows" = 3 ] && ! grep -q '{{' section.md &&
    grep -q '^| beam | lagrangian | 1, 2, 4, 8, 16 | 130, 107.5, 101.875, 100.469, 100.117 | 100 +- .* | yes | 2 | holds | +1.88% +- .*: not within 1% | -0.002000 +- .* | -0.001 | no |$' section.md &&
    grep -q '^| beam | lagrangian + static | .* | no | ' section.md && tr '\n' ' ' < section.md | grep -q 'disagrees in 1 (the cases: beam)' &&
    pass "the section: a row for each of the 9 tables and the 3 corrected ones, each cell from the facts" ||
    fail "the section: exit $rc, $rows rows and $static_rows corrected: $(cat err) $(grep '^| beam | lagrangian' section.md)"
CONTINUUM_FACTS=facts.dat BIN=$B sh report/continuum-verdict.sh one > verdict.md 2> err &&
    grep -q 'omega\$ = 1.100000, twice the one-mode \$\\omega_1\$ = 0.500000' verdict.md &&
    CONTINUUM_FACTS=facts.dat BIN=$B sh report/continuum-verdict.sh beam | grep -q '^\*\*Against the continuum limit\*\* (`make continuum`), case `beam`: with N up to 16: As N grows' &&
    pass "the verdicts: a case of eq. (9) its own text, the others the facts' sentences" || fail "the verdicts: $(cat err verdict.md)"
rm report
# Two cases whose static estimates agree: the second discretisation passes.
for m in nm lagrangian arclength; do
    table free-$m-static '100 + 0.03 / n^2' '-0.003 - 0.0001 / n^2'
    table beam-$m '100 + 3 / n^2' '-0.0010 - 0.01 / n^2'
    table beam-$m-static '100 + 3 / n^2' '-0.0010'
done
"$B/continuum-facts" -q -o facts.dat study_cases='beam free' static_cases='beam free'
check "six pairs, all agreeing" '#continuum_agree' 6
check "on two cases" '#continuum_agree_cases' 2
check "no disagreement on two cases" @continuum_second passes
case $(f @continuum_agreeing) in
"beam nm: 0% apart, within the errors' "*"%, "*" and free arclength: 0% apart, within the errors' "*%) pass "each agreement with its width: $(f @continuum_agreeing)" ;;
*) fail "the agreements: $(f @continuum_agreeing)" ;;
esac
rm data/continuum/free-nm.dat
BIN=$B refuses "a missing table is refused" "free-nm.dat: cannot open" continuum-facts -o "$dir/out" study_cases='beam free'
BIN=$B refuses "an empty list of models is refused" "key 'study_models'" continuum-facts -o "$dir/out" study_cases=beam study_models=' '
