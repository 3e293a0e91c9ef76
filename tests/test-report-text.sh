#!/bin/sh
# No number typed by hand in the report's prose: its templates
# (report/text/, report/judgements/) and the quantity and reason texts of
# tests/published.tsv hold digits only inside {{ }} (values that bin/datum
# fills from the data), in links and in names: references (Figure 2,
# Tables 2 and 4, eq. (9), (3)-(4)), identifiers (s10, NM4, p1max,
# omega_1, rk8pd), paths and code spans that name files, keys or
# commands (`params/cases/NAME.par`, `nm-4`; not a bare number), the 1:2 of
# the resonance and a coefficient of a subscripted symbol (2 omega_1).  Any other digit is a number someone
# typed, and fails here with its file and line.
. tests/lib.sh
for f in report/text/*.md report/judgements/*.md; do
    [ -f "$f" ] && awk -v f="$f" '{ print f ":" FNR ": " $0 }' "$f"
done > "$dir/lines"
# the published table's texts, its columns by name
cell() { "$BIN/datum" tests/published.tsv "$1" "$2"; }
for r in $(seq 1 "$(($(wc -l < tests/published.tsv) - 1))"); do
    id=$(cell id "$r") quantity=$(cell quantity "$r") reason=$(cell reason "$r")
    printf 'tests/published.tsv, %s quantity: %s\n' "$id" "$quantity"
    [ -n "$reason" ] && printf 'tests/published.tsv, %s reason: %s\n' "$id" "$reason"
done >> "$dir/lines"
perl tests/typed-numbers.pl "$dir/lines" > "$dir/typed"
n=$(wc -l < "$dir/lines")
if [ -s "$dir/typed" ]; then
    fail "report text: digits outside {{ }} and names:"; cat "$dir/typed"
else
    pass "report text: $n lines of templates and reasons, no number typed by hand"
fi
# The check itself, the same filter: each made-up line holds a typed
# number beside the things it may take out, and must be found; each
# clean one must not.
cat > "$dir/probe" <<'EOT'
probe: agrees to 2e-12, see Figure 3 and `nm-4`
probe: the period {{data/x.dat:#tau}} is 12% longer than NM4's
probe: as in eq. (9), 0.5 of the mass
probe: [the data](data/beam-match.dat) gives 85.07
probe: $\omega = 2.5\omega_1$ and $s_{10} = 0.03$
EOT
cat > "$dir/clean" <<'EOT'
clean: Figures 2-5 and Table 3, eq. (9), (3)-(4), the 1:2 resonance at 2 omega_1
clean: NM4 and s10 in `params/cases/beam.par`, {{data/x.dat:#tau | %.3g}}
clean: $\omega = 2\omega_1 + \sigma$ and $s_0 = s_e + s_{10}$
EOT
found=$(perl tests/typed-numbers.pl "$dir/probe" | wc -l)
[ "$found" -eq "$(wc -l < "$dir/probe")" ] &&
    pass "report text: the check finds each of $found made-up typed numbers" ||
    fail "report text: the check finds $found of $(wc -l < "$dir/probe") made-up typed numbers: $(perl tests/typed-numbers.pl "$dir/probe")"
[ -z "$(perl tests/typed-numbers.pl "$dir/clean")" ] &&
    pass "report text: the check passes references, names and filled values" ||
    fail "report text: the check flags clean text: $(perl tests/typed-numbers.pl "$dir/clean")"

# No decision and no arithmetic in a template: every placeholder of the
# report's texts, of the published table's texts and of the report's
# scripts is a lookup, FILE:KEY[:ROW] with an optional | FORMAT, or the
# format interval(LOOKUP, LOOKUP); what is computed or chosen is
# bin/report-facts' and bin/continuum-facts'.
# computing FILE...: each placeholder that is not a lookup, FILE:LINE: {{...}}
computing() {
    perl -ne 'while (/\{\{(.*?)\}\}/g) { my $p = $1; my $ref = qr/[^\s:(),|?]+:[^\s(),|?]+/;
        print "$ARGV:$.: {{$p}}\n" unless $p =~ /^\s*(interval\(\s*$ref\s*,\s*$ref\s*\)|$ref)\s*(\|\s*%[-+ #0]*\d{0,2}(\.\d{1,2})?[eEfgG])?\s*$/ }' "$@"
}
computing report/text/*.md report/judgements/*.md tests/published.tsv report/*.sh > "$dir/computed"
[ -s "$dir/computed" ] && { fail "report text: placeholders that compute or choose:"; cat "$dir/computed"; } ||
    pass "report text: every placeholder of the texts, the published table and the scripts is a lookup"
# The check itself: made-up placeholders that compute or choose are found.
printf '%s\n' '{{ a:#x - a:#y }}' '{{ a:#x > 0 ? yes : no }}' '{{ abs(a:#x) }}' '{{ 100 * a:#x | %g }}' '{{ a:#x | %.3g }}' > "$dir/probe.md"
found=$(computing "$dir/probe.md" | wc -l)
[ "$found" -eq 4 ] && pass "report text: the check finds each of 4 made-up computing placeholders, and passes a lookup" ||
    fail "report text: the check finds $found of 4 made-up computing placeholders (and a lookup): $(computing "$dir/probe.md")"
# The scripts that write the report print text that holds data (a fact,
# a cell, a variable) with printf, never echo: dash's echo reads backslash
# escapes, so $\tau_b$ in a claim's subject came out as a TAB and "au_b".
echoes=$(grep -n 'echo "[^"]*\$' report/*.sh data/*.sh 2>/dev/null)
[ -z "$echoes" ] && pass "report scripts: no echo of text that holds a value" ||
    fail "report scripts: echo of text that holds a value (use say, report/lookup.sh): $(printf '%s\n' "$echoes" | head -3)"
