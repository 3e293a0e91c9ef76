#!/bin/sh
# sigma-match on closed-form histories from perturb-elliptic returns the
# sigma that made them, for energy starting in the beam and in the mass.
. tests/lib.sh
check() { # name m se s0 vt0 sigma t_end
    "$BIN/perturb-elliptic" -o "$dir/h.dat" run=history m=$2 se=$3 s0=$4 vt0=$5 sigma=$6 t_end=$7 dt_out=0.05
    "$BIN/sigma-match" -o "$dir/m.dat" in="$dir/h.dat" m=$2 se=$3 s0=$4 vt0=$5 || { echo "FAIL $1: sigma-match failed"; return; }
    got=$("$BIN/datum" "$dir/m.dat" '#sigma')
    tau=$("$BIN/datum" "$dir/m.dat" '#tau_measured')
    # The period is measured to about 1e-4 of a sample on these clean
    # signals; through d tau / d sigma that is 1e-3 of sigma at most.
    if awk -v g="$got" -v s="$6" 'BEGIN { d = g - s; if (d < 0) d = -d; exit !(d <= 1e-3 * (s < 0 ? -s : s)) }'; then
        echo "PASS $1: sigma $6 recovered as $got (tau_b $tau)"
    else
        echo "FAIL $1: sigma $6 came back as $got (tau_b $tau)"
    fi
}
check "beam-started, Fig. 2 parameters" 1 0.5 0.50001 0.1 -0.0005 1500
check "beam-started, m = 0.5, se = 0.7" 0.5 0.7 0.70001 0.1 -0.003 1000
check "mass-started, Fig. 4 parameters" 1 0.5 0.53 0.00001 -0.02 3000
# No match: beam-started at m = 1, s_e = 0.5, tau_b peaks at 212 (sigma
# = 0); a beat period of 600 is longer than every tau_b on the branch.
awk 'BEGIN { print "t tip"; for (i = 0; i < 80000; i++) { t = 0.05 * i;
    printf "%.17g %.17g\n", t, (1 + 0.9 * cos(2 * 3.14159265358979 * t / 600)) * cos(2.9 * t) } }' > "$dir/slow.dat"
"$BIN/sigma-match" -o "$dir/none.dat" in="$dir/slow.dat" m=1 se=0.5 s0=0.50001 vt0=0.1 2>"$dir/err"
rc=$?
if [ $rc -eq 2 ] && grep -q "no sigma on the negative branch gives tau_b = 600" "$dir/err" && [ ! -e "$dir/none.dat" ]; then
    echo "PASS a period longer than every tau_b: clear error, no output"
else
    echo "FAIL no-match case: status $rc: $(cat "$dir/err")"
fi

# Certificates, on closed-form histories whose beat period is exact
# (tau_b of eq. 42 from run=summary).
h() { "$BIN/perturb-elliptic" -o "$dir/$1" run=history m=1 se=0.5 s0=0.50001 vt0=0.1 t_end=1500 dt_out=$2 sigma=$3; }
exact() { "$BIN/perturb-elliptic" -o "$dir/s.dat" run=summary m=1 se=0.5 s0=0.50001 vt0=0.1 sigma=$1 && "$BIN/datum" "$dir/s.dat" '#tau_b'; }
r() { "$BIN/datum" "$dir/c.dat" "#$1"; }
r2() { "$BIN/datum" "$1" "#$2"; } # a result of the match FILE
h a.dat 0.05 -0.0005; h fine.dat 0.025 -0.0005; h other.dat 0.05 -0.0006
"$BIN/sigma-match" -o "$dir/c.dat" in="$dir/a.dat" certify="$dir/fine.dat" m=1 se=0.5 s0=0.50001 vt0=0.1
# The same signal sampled twice as finely: the detector's own error, about
# 1e-7 of the period on these signals, far below the default 1e-4.
if [ "$(r certified)" = 1 ] && awk -v c="$(r tau_change)" -v t="$(r tau_measured)" 'BEGIN { exit !(c < 1e-6 * t) }'; then
    echo "PASS certificate: the same closed form sampled at dt 0.025 certifies dt 0.05 (change $(r tau_change))"
else
    echo "FAIL certificate of a finer sampling: certified $(r certified), change $(r tau_change)"
fi
"$BIN/sigma-match" -o "$dir/c.dat" in="$dir/a.dat" certify="$dir/fine.dat,$dir/other.dat" m=1 se=0.5 s0=0.50001 vt0=0.1
want=$(awk -v a="$(exact -0.0005)" -v b="$(exact -0.0006)" 'BEGIN { d = a - b; print d < 0 ? -d : d }')
# The change is the larger of the two runs', here the other sigma's: the
# difference of two exact tau_b, each measured to about 1e-7 of tau.
if [ "$(r certified)" = 0 ] && awk -v c="$(r tau_change)" -v w="$want" -v s="$(r sigma_change)" 'BEGIN {
        d = c - w; if (d < 0) d = -d; e = s - 0.0001; if (e < 0) e = -e; exit !(d < 1e-4 * w && e < 1e-3 * 0.0001) }'; then
    echo "PASS certificate: a run at another sigma is caught: tau_change $(r tau_change) = |delta tau_b| $want, sigma_change $(r sigma_change)"
else
    echo "FAIL certificate at another sigma: certified $(r certified), tau_change $(r tau_change) (want $want), sigma_change $(r sigma_change)"
fi
lo=$(r sigma_low) hi=$(r sigma_high) s=$(r sigma)
if awk -v lo="$lo" -v hi="$hi" -v s="$s" -v c="$(r sigma_change)" 'BEGIN { exit !(lo <= s - c * (1 - 1e-12) && hi >= s + c * (1 - 1e-12)) }'; then
    echo "PASS certificate: the interval of sigma [$lo, $hi] covers the certificate's change"
else
    echo "FAIL certificate interval [$lo, $hi] does not cover sigma $s +- $(r sigma_change)"
fi

# A deliberately loose integration (rk8pd at rtol 1e-4 with few outputs)
# certified by the default run and CVODE Adams at a hundredth of it: caught.
G="$BIN/galerkin-integrate -q $NM1_BEAM t_end=800"
$G -o "$dir/loose.dat" rtol=1e-4 atol=1e-6 dt_out=0.2 && $G -o "$dir/tight.dat" && $G -o "$dir/second.dat" method=adams tolerance_scale=0.01 &&
"$BIN/sigma-match" -o "$dir/c.dat" "$NM1_BEAM" in="$dir/loose.dat" certify="$dir/tight.dat,$dir/second.dat"
if [ "$(r certified)" = 0 ]; then
    echo "PASS certificate: a loose run is caught (tau_change $(r tau_change) > allowed $(r tau_allowed))"
else
    echo "FAIL a loose run was certified: tau_change $(r tau_change), allowed $(r tau_allowed)"
fi

# A certificate built from the run it certifies certifies nothing (issue
# 21): the same file, another path to it, or a copy of its rows is
# refused, and so is a run given twice.
cp "$dir/a.dat" "$dir/copy.dat"
for certify in "$dir/a.dat" "$dir/../$(basename "$dir")/a.dat" "$dir/copy.dat" "$dir/fine.dat,$dir/fine.dat"; do
    "$BIN/sigma-match" -o "$dir/c2.dat" in="$dir/a.dat" m=1 se=0.5 s0=0.50001 vt0=0.1 certify="$certify" 2>"$dir/err"; rc=$?
    [ $rc -eq 2 ] && grep -Eq "certifies nothing|given twice" "$dir/err" && [ ! -e "$dir/c2.dat" ] &&
        echo "PASS sigma-match: certify=$(basename "$certify") refused: $(sed 's/.*: //' "$dir/err")" ||
        echo "FAIL sigma-match: certify=$certify gave status $rc: $(cat "$dir/err")"
done

# sigma-match writes its periods, none of them zero.
"$BIN/perturb-elliptic" -o "$dir/h.dat" "$NM1_BEAM" t_end=1000 dt_out=0.05
"$BIN/sigma-match" -o "$dir/m.dat" "$NM1_BEAM" in="$dir/h.dat"
zeros=$(awk '/^beat /{ p = 1; for (i = 1; i <= NF; i++) if ($i == "period") c = i; next } p && $c <= 0' "$dir/m.dat" | wc -l)
rows=$(awk '/^beat /{ p = 1; next } p' "$dir/m.dat" | wc -l)
[ "$zeros" -eq 0 ] && [ "$rows" -ge 2 ] && echo "PASS sigma-match: $rows periods, none zero" || echo "FAIL sigma-match periods: $zeros of $rows not positive"


# Conditioning: the condition |tau / (sigma dtau/dsigma)| from the match's
# own results, and ill_conditioned exactly where tau_tolerance times it
# exceeds a hundredth (sigma-match's ILL_CONDITIONED).
for f in "$dir/m.dat" "$dir/c.dat"; do
    want=$(awk -v t="$(r2 "$f" tau_measured)" -v s="$(r2 "$f" sigma)" -v d="$(r2 "$f" dtau_dsigma)" \
        'BEGIN { c = t / (s * d); if (c < 0) c = -c; printf "%.17g", c }')
    ill=$(awk -v c="$want" -v tol="$(awk '$2 == "tau_tolerance" { print $4 }' "$f")" 'BEGIN { print (c * tol > 0.01) ? 1 : 0 }')
    awk -v a="$(r2 "$f" condition)" -v b="$want" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= 1e-12 * b) }' &&
        [ "$(r2 "$f" ill_conditioned)" = "$ill" ] &&
        echo "PASS sigma-match: condition $(r2 "$f" condition) = |tau / (sigma dtau/dsigma)|, ill_conditioned = $ill" ||
        echo "FAIL sigma-match: condition $(r2 "$f" condition), want $want; ill_conditioned $(r2 "$f" ill_conditioned), want $ill"
done
# The separatrix, checked by perturb-elliptic: for the beam-started case
# (the match at the case's sigma, beyond one) m1 of eq. (39) vanishes at
# separatrix_sigma (within 1e-9 of it, m1 below 1e-9, where at the match
# it is above 1e-4) and the separatrix lies between zero and the match;
# for the mass-started one, no separatrix is reported and on a uniform
# sweep from the match to zero (another grid than sigma-match's geometric
# one) m1, small all along (about 2e-8), has no zero: its least value is
# more than a thousandth of its largest.
sep=$(r2 "$dir/m.dat" separatrix_sigma)
m1_at() { "$BIN/perturb-elliptic" -q "$1" run=summary sigma="$2" | awk '$2 == "result" && $3 == "m1" { print $5 }'; }
near=$(awk -v s="$sep" 'BEGIN { printf "%.17g", s * (1 + 1e-9) }')
if [ "$(r2 "$dir/m.dat" beyond_separatrix)" = 1 ] &&
    awk -v a="$(m1_at "$NM1_BEAM" "$near")" -v b="$(m1_at "$NM1_BEAM" "$(r2 "$dir/m.dat" sigma)")" -v s="$sep" -v m="$(r2 "$dir/m.dat" sigma)" \
        'BEGIN { exit !(a < 1e-9 && b > 1e-4 && s * m > 0 && s * s < m * m) }'; then
    echo "PASS sigma-match: beam-started, the match lies beyond the separatrix at sigma = $sep (m1 there below 1e-9)"
else
    echo "FAIL sigma-match: beam-started: beyond_separatrix $(r2 "$dir/m.dat" beyond_separatrix), separatrix $sep, m1 near it $(m1_at "$NM1_BEAM" "$near")"
fi
"$BIN/perturb-elliptic" -q -o "$dir/hm.dat" "$NM1_MASS" t_end=3000 dt_out=0.05 run=history &&
    "$BIN/sigma-match" -q -o "$dir/mm.dat" "$NM1_MASS" in="$dir/hm.dat"
least=$("$BIN/perturb-elliptic" -q "$NM1_MASS" run=sweep sweep=sigma m_list="$("$BIN/datum" "$dir/mm.dat" @m)" \
    sweep_min="$(r2 "$dir/mm.dat" sigma)" sweep_max=-1e-7 sweep_points=2001 |
    awk '/^#/ || NF == 0 { next } !h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next }
         least == "" || $c["m1"] < least { least = $c["m1"] } $c["m1"] > most { most = $c["m1"] } END { print least, most }')
[ "$(r2 "$dir/mm.dat" beyond_separatrix)" = 0 ] && ! grep -q separatrix_sigma "$dir/mm.dat" &&
    echo "$least" | awk '{ exit !($1 > 1e-3 * $2) }' &&
    echo "PASS sigma-match: mass-started, no separatrix before the match (m1 on the way from $least)" ||
    echo "FAIL sigma-match: mass-started: beyond_separatrix $(r2 "$dir/mm.dat" beyond_separatrix), m1 least and most $least"
# The other kind of separatrix, with the energy in the mass (Figures
# 16-17's parameters): the root xi1 rises through xi2 ~ 0 within a sliver
# of sigma far narrower than the grid, so m1 shows no minimum there, but
# tau_b has a pole.  On a closed-form history at sigma = -0.1008 the match
# is reported beyond it, the separatrix lies between zero and the match,
# and perturb-elliptic's tau_b there is more than a hundred times the
# match's (the detector asks for ten times its grid neighbours).
F16="m=1 se=0.9 s0=0.95 vt0=0.00001"
"$BIN/perturb-elliptic" -q -o "$dir/h16.dat" $F16 run=history sigma=-0.1008 t_end=3000 dt_out=0.05 &&
    "$BIN/sigma-match" -q -o "$dir/m16.dat" $F16 in="$dir/h16.dat"
sep=$(r2 "$dir/m16.dat" separatrix_sigma 2>/dev/null)
tau_sep=$("$BIN/perturb-elliptic" -q $F16 run=summary sigma="$sep" 2>/dev/null | awk '$2 == "result" && $3 == "tau_b" { print $5 }')
if [ "$(r2 "$dir/m16.dat" beyond_separatrix)" = 1 ] &&
    awk -v s="$sep" -v m="$(r2 "$dir/m16.dat" sigma)" -v t="$tau_sep" -v tm="$(r2 "$dir/m16.dat" tau_measured)" \
        'BEGIN { exit !(s * m > 0 && s * s < m * m && t > 100 * tm) }'; then
    echo "PASS sigma-match: mass-started at m = 1, s_e = 0.9: the match lies beyond the pole of tau_b at sigma = $sep (tau_b there $tau_sep)"
else
    echo "FAIL sigma-match: mass-started at s_e = 0.9: beyond_separatrix $(r2 "$dir/m16.dat" beyond_separatrix), separatrix '$sep', tau_b there '$tau_sep'"
fi

