#!/bin/sh
# The report's continuum section: when make continuum has built the study
# (make passes its facts, CONTINUUM_FACTS: data/continuum-facts.dat), the
# limit of each case and model (data/continuum/CASE-MODEL.dat) and each
# decision on it, as solvers/continuum-facts.c takes them; otherwise a
# plain statement that it is not built.  Only lookups: every choice is
# made there.  Usage: sh report/continuum-section.sh CASE...
set -eu
. report/lookup.sh
echo "## The continuum limit"
echo
if [ -z "${CONTINUUM_FACTS-}" ]; then
    "$DATUM" -t report/text/continuum-absent.md
    exit 0
fi
F=$CONTINUUM_FACTS
"$DATUM" -t report/text/continuum.md facts="$F"
echo
say "| case | model | modes | beat period at each N | estimate | in range | order | check | N = $(value "$F" '#continuum_paper_modes') from the estimate | sigma estimate | published | fits |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
for c; do
    for m in $CONTINUUM_MODELS; do
        printf '| %s | %s ' "$c" "$m"
        "$DATUM" -t - case="$c" model="$m" facts="$F" <<'EOF'
| {{{facts}:@{case}_{model}_modes}} | {{{facts}:@{case}_{model}_taus}} | {{data/continuum/{case}-{model}.dat:#tau_limit | %.6g}} +- {{data/continuum/{case}-{model}.dat:#tau_limit_error | %.2g}} | {{{facts}:@{case}_{model}_in_range}} | {{{facts}:@{case}_{model}_order}} | {{{facts}:@{case}_{model}_check}} | {{{facts}:@{case}_{model}_near_cell}} | {{data/continuum/{case}-{model}.dat:#sigma_limit | %.6f}} +- {{data/continuum/{case}-{model}.dat:#sigma_limit_error | %.1g}} | {{{facts}:@{case}_published}} | {{{facts}:@{case}_{model}_fits}} |
EOF
    done
done
echo
"$DATUM" -t report/text/continuum-static.md
echo
echo "| case | model | modes | beat period at each N | estimate | in range | modes' estimate | agrees | sigma at the largest N |"
echo "|---|---|---|---|---|---|---|---|---|"
for c in $CONTINUUM_STATIC_CASES; do
    for m in $CONTINUUM_MODELS; do
        printf '| %s | %s + static ' "$c" "$m"
        "$DATUM" -t - case="$c" model="$m" facts="$F" <<'EOF'
| {{{facts}:@{case}_{model}_static_modes}} | {{{facts}:@{case}_{model}_static_taus}} | {{data/continuum/{case}-{model}-static.dat:#tau_limit | %.6g}} +- {{data/continuum/{case}-{model}-static.dat:#tau_limit_error | %.2g}} | {{{facts}:@{case}_{model}_static_in_range}} | {{data/continuum/{case}-{model}.dat:#tau_limit | %.6g}} +- {{data/continuum/{case}-{model}.dat:#tau_limit_error | %.2g}} | {{{facts}:@{case}_{model}_agrees}} | {{data/continuum/{case}-{model}-static.dat:sigma:last | %.6f}} |
EOF
    done
done
echo
"$DATUM" -t "report/text/continuum-second-$(value "$F" @continuum_second).md" facts="$F"
echo
# the caption once, under the first case's figure
first=$1
for c; do
    say "[![Continuum, $c](../figures/continuum/$c.png)](../figures/continuum/$c.png)"
    echo
    if [ "$c" = "$first" ]; then
        say "*The continuum study of $c*, $("$DATUM" -t report/text/continuum-caption.md case="$c")"
    else
        say "*The continuum study of $c.*"
    fi
    echo
done
