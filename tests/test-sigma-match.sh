#!/bin/sh
# sigma-match on closed-form histories from perturb-elliptic returns the
# sigma that made them, for energy starting in the beam and in the mass.
: "${BIN:=bin}"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
check() { # name m se s0 vt0 sigma t_end
    "$BIN/perturb-elliptic" -o "$dir/h.dat" run=history m=$2 se=$3 s0=$4 vt0=$5 sigma=$6 t_end=$7 dt_out=0.05
    "$BIN/sigma-match" -o "$dir/m.dat" in="$dir/h.dat" m=$2 se=$3 s0=$4 vt0=$5 || { echo "FAIL $1: sigma-match failed"; return; }
    got=$(awk -v column='#sigma' -v row=- -f tests/lookup.awk "$dir/m.dat")
    tau=$(awk -v column='#tau_measured' -v row=- -f tests/lookup.awk "$dir/m.dat")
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
