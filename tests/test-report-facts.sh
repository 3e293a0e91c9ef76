#!/bin/sh
# report-facts decides every outcome the report states; here it decides
# them on made-up data.  Two made-up worlds hold the files the real claims
# (report/claims.tsv) read, under the same names: in the good one every
# claim the paper makes holds, in the bad one every claim fails by a
# margin the rule's own comment names.  Every figure of the real claims
# with a checked claim must then come out "reproduced" in the good world
# ("partly checked" if a claim of it is not checked) and "differs" in the
# bad one, each checked claim likewise, and the counts must add up.  The published values' counts are checked on a
# made-up table, and bad claim tables are refused (exit 2, no file).
. tests/lib.sh
claims=$PWD/report/claims.tsv
# cases FIGURES...: FIGURE=CASE for the case figures of the real claims,
# the case named after the block's first figure.
cases=$(awk -F '\t' 'NR > 1 && $5 == "CASE" { n = split($1, f, " ")
    for (i = 1; i <= n; i++) if (!(f[i] in seen)) { seen[f[i]] = 1; printf "%s%s=case-%s", sep, f[i], f[1]; sep = " " } }' "$claims")

# sweep FILE KIND GOOD: a PM1 sweep of two masses.
#  sigma-beam, sigma-mass: xi3 - xi2 above a half over a range that
#         widens with m (good) or narrows (bad); at the sweep's ends the
#         roots meet (good) or stay 0.9 apart (bad); tau_b with one peak
#         at 0 (beam, good), two moving apart as m grows (mass, good) or
#         two moving together (bad).
#  se:    p2min falls to 0.01 p20 (good) or to 0.5 p20 (bad); p1max falls
#         with m (good) or rises; p1min drops below p10 / 2 (good) or never;
#         tau_b peaks at a position that moves with m and falls to the end
#         (good), or peaks at one position and rises before the end (bad).
sweep() { # FILE KIND GOOD [SIGMA]
    awk -v kind="$2" -v good="$3" -v sigma="${4:--0.0002}" 'BEGIN {
        print "# perturb-elliptic (made up)"
        print "# sigma = " sigma "  (made up)"
        print "# p10 = 0.03  (made up)"
        print "# p20 = 0.05  (made up)"
        if (kind ~ /^sigma/) {
            print "m sigma omega1 xi1 xi2 xi3 p2min p2max tau_b"
            for (b = 1; b <= 2; b++) for (i = -4; i <= 4; i++) {
                x = i / 40; half = good ? b : 3 - b
                gap = (i >= -half && i <= half) ? 0.9 : (i == -4 || i == 4 ? (good ? 0 : 0.9) : 0.2)
                # one peak (beam, good), two moving apart (mass, good) or
                # together (bad); between the two, the least at exact
                # tuning (good) or off it (bad)
                peak = good ? 1 + b : 5 - b
                tau = 1000 + ((kind == "sigma-beam" && good) ? 100 - i * i : 100 - (i * i - peak * peak) ^ 2 - (good ? 0 : 50 * (i == 1)))
                # xi1 closest to xi2 at exact tuning (good) or at the end
                # (bad); the exchange 1 - p2min/p2max follows xi3 - xi2
                # (good) or goes against it (bad)
                x1 = 0.05 - (good ? 0.01 + i * i / 100 : 0.01 + (4 - i) / 100)
                exchange = good ? gap / 2 : 1 - gap / 2
                printf "%g %.17g 2 %.17g %g %.17g %.17g 1 %.17g\n", b / 10, x, x1, 0.05, 0.05 + gap, 1 - exchange, tau
            }
        } else {
            print "m se p1max p1min p2min p2max tau_b"
            for (b = 1; b <= 2; b++) for (i = 1; i <= 9; i++) {
                se = i / 10
                if (kind == "se-beam") {
                    p2 = 0.05 * (good ? 1 - 0.99 * (i - 1) / 8 : 1 - 0.5 * (i - 1) / 8)
                    p1max = good ? 0.1 / b * i * i : 0.1 * b * i
                } else { # energy in the mass: p1max and p2min keep p10 and p20 (good) or drift by a tenth
                    p2 = 0.05 * (good ? 1 : 1 - 0.1 * (i - 1) / 8)
                    p1max = 0.03 * (good ? 1 : 1 + 0.1 * (i - 1) / 8)
                }
                p1min = 0.03 * (good ? 1 - (i - 1) / 8 : 1)
                top = good ? 2 * b - 1 : 2
                # up to the peak, then down; the bad one up again from s_e = 0.8
                if (i <= top) tau = 100 + i
                else if (good || i < 8) tau = 100 + top - (i - top)
                else tau = 100 + top - (7 - top) + (i - 7)
                printf "%g %g %.17g %.17g %.17g 0.06 %.17g\n", b / 10, se, p1max, p1min, p2, tau
            }
        }
    }' > "$1"
}

# case_files DIR CASE GOOD: the files of a case.  Good: our sigma equals the
# published, the published sigma's tau_b is the run's, PM1 reaches the
# run's amplitudes, the tip grows a thousandfold, the mass's power is at
# the even multiples of omega_1 and the tip's at the odd, and the lines
# of the spectrograms fade and return.  Bad: each of them fails (sigma ten
# times the published, tau_b 50% off, PM1's tip a thousandth of the
# run's, the tip grows tenfold, the lines swapped, the spectrograms'
# lines varying by half).
# envelope FILE MASS_COLUMN CENTRE MASS TIP [DEPTH [TIP_DEPTH]]: a made-up
# envelope of one beat over 24 bins of one time unit (about ten periods of
# the tip at omega_1 near 2.9), of a history sampled at 0.02: the tip's
# amplitude falls from TIP to TIP (1 - TIP_DEPTH) and back as the mass's
# rises from MASS (1 - DEPTH) to MASS; DEPTH 0.9 unless given, TIP_DEPTH
# DEPTH unless given.
envelope() {
    awk -v col="$2" -v c="$3" -v m="$4" -v tip="$5" -v depth="${6:-0.9}" -v tip_depth="${7:-${6:-0.9}}" 'BEGIN {
        print "# envelope (made up)"; print "# result step = 0.02"; printf "t %s_min %s_max tip_min tip_max\n", col, col
        for (i = 0; i < 24; i++) { f = (1 + cos(6.283185307179586 * i / 24)) / 2
            a = m * (1 - depth * f); b = tip * (1 - tip_depth * (1 - f))
            printf "%d %.17g %.17g %.17g %.17g\n", i, c - a, c + a, -b, b } }' > "$1"
}
case_files() {
    d=$1 c=$2 good=$3
    sigma=$( [ "$good" = 1 ] && echo -0.0008 || echo -0.008)
    cat > "$d/$c-match.dat" <<EOT
# sigma-match (made up)
# result sigma = $sigma
# result tau_measured = 100
# result dtau_dsigma = 1000
# result tau_allowed = 0.01
# result omega1_onemode = 1
# result beyond_separatrix = 0
beat t_start t_end period
1 0 100 100
2 100 200.5 100.5
EOT
    printf '# perturb-elliptic (made up)\n# result tau_b = %s\n# result p1min = 0.01\n# result p1max = 0.03\n' \
        "$( [ "$good" = 1 ] && echo 100.01 || echo 150)" > "$d/$c-published-summary.dat"
    printf '# perturb-elliptic (made up)\n# result tau_b = 100\n# result p1min = 0.01\n# result p1max = 0.03\n' > "$d/$c-matched-summary.dat"
    printf '# galerkin-integrate (made up)\n# model = nm1  (made up)\n# omega = 2.0008  (made up)\n# result natural_detuning = 0.0008\n# m = 1  (made up)\n# se = 0.5  (made up)\n# s0 = 0.53  (made up)\n# vt0 = 0.00001  (made up)\n# dt_out = 0.02  (made up)\nt s tip\n0 0.5 0.00001\n' > "$d/$c-numerical.dat"
    tip=$( [ "$good" = 1 ] && echo 0.01 || echo 0.0001)
    envelope "$d/$c-numerical-envelope.dat" s 0.5 0.03 "$tip"
    pm1=$( [ "$good" = 1 ] && echo "$tip" || echo 0.0000001)
    envelope "$d/$c-perturbation-envelope.dat" s1 0 0.03 "$pm1"
    # spectrograms, the case's window and our finer one: the line (omega
    # for the mass, omega_1 for the tip) rises and falls a thousandfold
    # (good) or by a factor of two (bad)
    for part in mass tip; do
        for kind in "" -fine; do
            awk -v part="$part" -v good="$good" -v fine="$kind" 'BEGIN {
                print "# stft (made up)"; print "# segment = 256  (made up)"
                printf "# segments = %d  (made up)\n", fine ? 1 : 16; print "t omega f psd"
                line = part == "tip" ? 1.0004 : 2.0008
                # the finer window has 15 windows more, as one of 16 segments has;
                # its line dips in two columns of every four, which every other
                # column sees too
                for (k = 0; k < (fine ? 23 : 8); k++) for (j = 0; j <= 120; j++) { w = j / 10
                    near = (w - line) ^ 2 < 0.0025 || (part == "tip" && (w - 3.0012) ^ 2 < 0.0025)
                    eleven = part == "tip" && (w - 11.0044) ^ 2 < 0.0025
                    deep = good == 1 ? 0.001 : 0.5
                    # the tip line at 11 omega_1 stays (good) or beats (bad)
                    printf "%g %g %g %g\n", 10 * k, w, w / 6.283, near ? ((fine ? k % 4 < 2 : k % 2 == 0) ? 1 : deep) : eleven ? (good == 1 || k % 2 ? 0.5 : 0.0005) : 0.0001 } }' \
                > "$d/$c-spectrogram-$part$kind.dat"
        done
    done
    # the case of Figures 16-17 has, in the good world, a thousand times
    # less power near the beam's second frequency than the others
    weak=$( [ "$c" = case-fig16 ] && [ "$good" = 1 ] && echo 0.001 || echo 1)
    for part in mass tip; do
        awk -v part="$part" -v good="$good" -v weak="$weak" 'BEGIN { print "# stft (made up)"; print "omega psd"
            for (i = 1; i <= 300; i++) { w = i / 20; k = int(w / 1.0004 + 0.5); near = ((w / 1.0004 - k) ^ 2 < 0.0004)
                strong = (((k % 2) == (part == "tip")) == (good == 1))
                # the strong lines peak near the beam frequencies 5.1 and 9.2 omega_1
                bump = 1 + weak * (exp(-(k - 5.1) ^ 2) + exp(-(k - 9.2) ^ 2)) - (1 - weak) * (k > 2)
                printf "%.17g %.17g\n", w, ((near && k >= 1) ? (strong ? bump : 0.00001) : 0.000001) } }' > "$d/$c-psd-$part.dat"
    done
    printf '# fem-frequencies (made up)\nn fem\n1 1.0004\n2 %s\n3 %s\n' 5.10204 9.20368 > "$d/$c-frequencies.dat"
}

world() { # DIR GOOD
    mkdir -p "$1/data" "$1/tests"
    sweep "$1/data/pm1-sigma-beam.dat" sigma-beam "$2"
    sweep "$1/data/pm1-sigma-mass.dat" sigma-mass "$2"
    sweep "$1/data/pm1-sigma-beam-wide.dat" sigma-beam "$2"
    sweep "$1/data/pm1-sigma-mass-wide.dat" sigma-mass "$2"
    sweep "$1/data/pm1-se-beam.dat" se-beam "$2"
    sweep "$1/data/pm1-se-beam-exact.dat" se-beam "$2" 0
    sweep "$1/data/pm1-se-mass.dat" se-mass "$2"
    for c in $(echo "$cases" | tr ' ' '\n' | sed 's/.*=//' | sort -u); do case_files "$1/data" "$c" "$2"; done
    { printf 'id\tpublished\ttolerance\tfile\tcolumn\trow\tkind\tclass\tdigits\tdocumented\tprinted\n'
      for c in $(echo "$cases" | tr ' ' '\n' | sed 's/.*=//' | sort -u); do
          printf '%s\t-0.0008\t0.00005\tdata/%s-match.dat\t#sigma\t-\tunexplained\tdynamic\t4\t\t\n' "$c" "$c"; done
    } > "$1/tests/published.tsv"
}
BIN=$(cd "$BIN" && pwd)
for w in good bad; do
    world "$dir/$w" "$( [ $w = good ] && echo 1 || echo 0)"
    (cd "$dir/$w" && "$BIN/report-facts" -q -o facts.dat claims="$claims" cases="$cases") 2> "$dir/$w.err" ||
        fail "report-facts in the $w world: $(cat "$dir/$w.err")"
done
# The case's window in time and in beats: 16 x 256 points at an output
# step of 0.02 span 81.92 time units, 0.8192 of the beat period 100.
w=$("$BIN/datum" "$dir/good/facts.dat" '#fig02_fading_window_time' 2>&1) b=$("$BIN/datum" "$dir/good/facts.dat" '#fig02_fading_window_beats' 2>&1)
awk -v w="$w" -v b="$b" 'BEGIN { exit !(w - 81.92 < 1e-12 && 81.92 - w < 1e-12 && b - 0.8192 < 1e-15 && 0.8192 - b < 1e-15) }' &&
    pass "the case's window spans 16 x 256 x 0.02 = 81.92 time units, 0.8192 beats of 100" ||
    fail "the window's span: $w time units, $b beats"
# Each checked claim, and each figure with one, in each world.  In the
# good world a figure with a claim left unchecked is "partly checked",
# never "reproduced"; in the bad one a checked claim that differs decides.
awk -F '\t' 'NR > 1 && $4 != "unchecked" { split($1, f, " "); print f[1] "_" $2 }' "$claims" > "$dir/checked"
figures_where() { # TEST on the rule column: the figures of the claims it selects
    awk -F '\t' "NR > 1 && $1"' { n = split($1, f, " "); for (i = 1; i <= n; i++) print f[i] }' "$claims" | sort -u
}
figures_where '$4 != "unchecked"' > "$dir/figures"
figures_where '$4 == "unchecked"' | comm -12 - "$dir/figures" > "$dir/figures-partly"
comm -23 "$dir/figures" "$dir/figures-partly" > "$dir/figures-whole"
for w in good bad; do
    [ -f "$dir/$w/facts.dat" ] || continue
    # each NAME of a list whose outcome is not the one expected
    for list in checked figures-whole figures-partly; do
        want=$(case $w:$list in good:figures-partly) echo partly checked ;; good:*) echo reproduced ;; *) echo differs ;; esac)
        wrong=$(while read -r c; do
            got=$("$BIN/datum" "$dir/$w/facts.dat" "@${c}_outcome" 2>&1)
            [ "$got" = "$want" ] || echo "$c=$got"
        done < "$dir/$list" | paste -sd ' ')
        [ -z "$wrong" ] && pass "report-facts, $w world: all $(wc -l < "$dir/$list") of $list are $want" ||
            fail "report-facts, $w world: $list not $want: $wrong"
    done
    n=$(wc -l < "$dir/checked")
    if [ $w = good ]; then
        counts="claims_reproduced=$n figures_reproduced=$(wc -l < "$dir/figures-whole") figures_partly=$(wc -l < "$dir/figures-partly") figures_differ=0"
    else
        counts="claims_differ=$n figures_differ=$(wc -l < "$dir/figures") figures_reproduced=0 figures_partly=0"
    fi
    wrong=$(for c in $counts; do
        got=$("$BIN/datum" "$dir/$w/facts.dat" "#${c%=*}" 2>&1)
        [ "$got" = "${c#*=}" ] || echo "${c%=*}=$got, not ${c#*=}"
    done | paste -sd ' ')
    [ -z "$wrong" ] && pass "report-facts, $w world: the summary counts $counts" ||
        fail "report-facts, $w world: the summary counts $wrong"
done
# The headline names each claim's outcome, and a difference by its word.
[ -f "$dir/bad/facts.dat" ] && first=$(sed -n 1p "$dir/figures") &&
    "$BIN/datum" "$dir/bad/facts.dat" "@${first}_headline" | grep -q 'differs' &&
    ! "$BIN/datum" "$dir/bad/facts.dat" "@${first}_headline" | grep -q 'reproduced' &&
    pass "report-facts: a failing figure's headline says differs, never reproduced" ||
    fail "report-facts: the bad world's headline of $first: $("$BIN/datum" "$dir/bad/facts.dat" "@${first}_headline" 2>&1)"
[ -f "$dir/good/facts.dat" ] && [ "$("$BIN/datum" "$dir/good/facts.dat" '#published_agree')" = "$("$BIN/datum" "$dir/good/facts.dat" '#published_rows')" ] &&
    [ "$("$BIN/datum" "$dir/bad/facts.dat" '#published_differ_unexplained')" = "$("$BIN/datum" "$dir/bad/facts.dat" '#published_rows')" ] &&
    pass "report-facts: published values counted as agreeing in the good world and as differing, by kind, in the bad" ||
    fail "report-facts: the published counts are wrong"

# The candidate readings: which fit each case's published sigma, and
# whether one fits every case.  Case a (Figures 90-91, published -0.0008):
# its run, nm1, and the reading lagrangian-4 fit, arclength-4 does not, nor
# its natural detuning 0.  Case b (Figures 92-93, published -0.0097): only
# its natural detuning, omega - 2 omega_1 = -0.0097, fits.  Then b's
# lagrangian-4 moved onto its published value: that reading fits both.
mkdir -p "$dir/read/data"
readings_world() { # B_LAGRANGIAN: case b's lagrangian-4 sigma
    cd "$dir/read" || return
    printf 'id\tpublished\ttolerance\tfile\tcolumn\trow\tkind\tclass\tdigits\tdocumented\tprinted\na\t-0.0008\t0.00005\tdata/a-match.dat\t#sigma\t-\tunexplained\tdynamic\t4\t\t\nb\t-0.0097\t0.00005\tdata/b-match.dat\t#sigma\t-\tunexplained\tdynamic\t4\t\t\n' > published.tsv
    m() { printf '# sigma-match (made up)\n# result sigma = %s\n# result omega1_onemode = 1\n# result beyond_separatrix = 0\nbeat period\n1 100\n' "$2" > "data/$1-match.dat"; }
    m a -0.0008; m a-reading-lagrangian-4 -0.0008; m a-reading-arclength-4 -0.01
    m b -0.1; m b-reading-lagrangian-4 "$1"; m b-reading-arclength-4 -0.1
    printf '# galerkin-integrate (made up)\n# model = nm1  (made up)\n# omega = 2  (made up)\n# result natural_detuning = 0\nt s tip\n0 0 0\n' > data/a-numerical.dat
    printf '# galerkin-integrate (made up)\n# model = nm  (made up)\n# modes = 4  (made up)\n# omega = 1.9903  (made up)\n# result natural_detuning = -0.0097\nt s tip\n0 0 0\n' > data/b-numerical.dat
    "$BIN/report-facts" -q -o facts.dat claims=none count_published=no published=published.tsv cases='fig90=a fig91=a fig92=b fig93=b' \
        reading_matches="$(ls data/*-reading-*-match.dat | paste -sd ' ')"
    cd "$OLDPWD" || return
}
rd() { "$BIN/datum" "$dir/read/facts.dat" "$1"; }
readings_world -0.1
[ "$(rd @a_fitting)" = "the figures' run \`nm1\` and \`lagrangian-4\`" ] && [ "$(rd @b_fitting)" = "the natural detuning" ] &&
    [ "$(rd @readings_across)" = "No one reading fits the published \$\\sigma\$ of every case." ] &&
    pass "report-facts: the readings that fit each case, and none that fits both" ||
    fail "report-facts: readings: a '$(rd @a_fitting)', b '$(rd @b_fitting)', across '$(rd @readings_across)'"
# The same as sentences: the models that fit, then how many modes the
# largest has and which of its readings fit; the natural detuning alone.
[ "$(rd @a_fitting_sentence)" = "the figures' run \`nm1\` and \`lagrangian-4\` fit the printed value, and at 4 modes \`lagrangian-4\` does" ] &&
    [ "$(rd @b_fitting_sentence)" = "the run's natural detuning fits the printed value and no model does" ] &&
    pass "report-facts: which readings fit, as sentences" ||
    fail "report-facts: the readings' sentences: a '$(rd @a_fitting_sentence)', b '$(rd @b_fitting_sentence)'"
readings_world -0.00972
[ "$(rd @readings_across)" = "\`lagrangian-4\` fits the published \$\\sigma\$ of every case." ] &&
    pass "report-facts: a reading that fits every case is named" ||
    fail "report-facts: readings across, one fitting both: '$(rd @readings_across)'"

# A difference of a kind the core does not list is refused, with its row.
mkdir -p "$dir/kind/data"
printf 'id\tpublished\ttolerance\tfile\tcolumn\trow\tkind\tclass\tdigits\tdocumented\tprinted\nx\t1\t0.5\tdata/k.dat\t#v\t-\tmistake\tlinear\t1\t\t\n' > "$dir/kind/published.tsv"
printf '# made up\n# result v = 3\n' > "$dir/kind/data/k.dat"
(cd "$dir/kind" && refuses "report-facts refuses a row whose kind is not listed" "published.tsv:2: kind 'mistake' is none of reproduced, slip solver unexplained" \
    report-facts -q -o "$dir/kind/out" claims=none published=published.tsv)

# Either side of a threshold: sigma 0.8 of the tolerance from the
# published agrees, 1.2 of it differs.
mkdir -p "$dir/edge/data" "$dir/edge/tests"
case_files "$dir/edge/data" edge 1
printf 'figures\tclaim\tsubject\trule\tinput\nfig90\tsigma\tsigma\tsigma\tCASE\n' > "$dir/edge/claims.tsv"
printf 'id\tpublished\ttolerance\tfile\tcolumn\trow\tkind\tclass\tdigits\tdocumented\tprinted\nx\t-0.0008\t0.00005\tdata/edge-match.dat\t#sigma\t-\tunexplained\tdynamic\t4\t\t\n' > "$dir/edge/tests/published.tsv"
for s in -0.00084 -0.00086; do
    sed -i "s/^# result sigma = .*/# result sigma = $s/" "$dir/edge/data/edge-match.dat"
    (cd "$dir/edge" && "$BIN/report-facts" -q -o facts.dat claims=claims.tsv cases=fig90=edge) &&
        echo "$s $("$BIN/datum" "$dir/edge/facts.dat" @fig90_sigma_outcome)"
done > "$dir/edge.out"
[ "$(paste -sd ' ' "$dir/edge.out")" = "-0.00084 reproduced -0.00086 differs" ] &&
    pass "report-facts: sigma within its tolerance agrees, beyond it differs" ||
    fail "report-facts: either side of the tolerance: $(paste -sd ' ' "$dir/edge.out")"

# Going out from exact tuning, the good world's roots come together at
# every step and meet at the sweep's ends, |sigma| = 0.1; the bad world's
# part again at the last step, on each side of each of the two masses.
meet() { "$BIN/datum" "$dir/$1/facts.dat" "#fig06_meet_$2" 2>/dev/null || echo none; }
[ "$(meet good apart_steps)" = 0 ] && awk -v m="$(meet good meet_sigma)" 'BEGIN { exit !(m == 0.1) }' && [ "$(meet bad apart_steps)" = 4 ] && [ "$(meet bad meet_sigma)" = none ] &&
    pass "report-facts: the roots come together at every step and meet at 0.1 (good), part at 4 steps and never meet (bad)" ||
    fail "report-facts: the roots' steps apart $(meet good apart_steps), $(meet bad apart_steps); where they meet $(meet good meet_sigma), $(meet bad meet_sigma)"

# A claim that holds only in a frame of ours is "not checked", with its
# numbers and why in the headline, and counted so: the good world's
# spectrogram of the case's window made as shallow as the bad world's
# (the finer one still fades a thousandfold); the good world's roots,
# which meet at |sigma| = 0.1, against a drawn sweep cut to |sigma| <= 0.05.
mkdir -p "$dir/frame" && cp -R "$dir/good/data" "$dir/good/tests" "$dir/frame/"
cp "$dir/bad/data/case-fig02-spectrogram-mass.dat" "$dir/frame/data/case-fig02-spectrogram-mass.dat"
awk 'BEGIN { c = 0 } /^#/ { print; next } !c { for (i = 1; i <= NF; i++) if ($i == "sigma") c = i; print; next }
     { v = $c < 0 ? -$c : $c; if (v <= 0.05) print }' "$dir/good/data/pm1-sigma-beam.dat" > "$dir/frame/data/pm1-sigma-beam-cut.dat"
printf 'figures\tclaim\tsubject\trule\tinput\twindow\nfig02\tfading\tthe fading\tfading_mass\tCASE\t-\nfig06\tmeet\tthe meeting\troots_meet\tdata/pm1-sigma-beam-wide.dat data/pm1-sigma-beam-cut.dat\t-\n' > "$dir/frame/frame.tsv"
# frame_facts NAME: the facts of claims $dir/frame/NAME.tsv, in NAME.dat
frame_facts() { (cd "$dir/frame" && "$BIN/report-facts" -q -o "$1.dat" claims="$1.tsv" cases="$cases" count_published=no) 2> "$dir/$1.err"; }
frame_facts frame
fr() { "$BIN/datum" "$dir/frame/frame.dat" "$1" 2>&1; }
[ "$(fr @fig02_fading_outcome)" = "not checked" ] && [ "$(fr @fig06_meet_outcome)" = "not checked" ] &&
    [ "$(fr '#claims_unchecked')" = 2 ] && [ "$(fr '#claims_reproduced')" = 0 ] && [ "$(fr '#figures_unchecked')" = 2 ] &&
    fr @fig02_headline | grep -qF "The fading not checked, holding in our finer window only: a factor of 1000 in a typical beat there, against 2 in the case's window" &&
    fr @fig06_headline | grep -qF 'The meeting not checked, the last of the masses meeting only at $|\sigma|$ = 0.1' && fr @fig06_headline | grep -qF 'beyond the range drawn, $|\sigma|$ up to 0.05' &&
    [ -n "$(fr '#fig02_fading_value')" ] &&
    pass "report-facts: a fading seen in our finer window only, and roots meeting beyond the drawn range, are not checked, and say why" ||
    fail "report-facts: claims held in a frame of ours: $(fr @fig02_fading_outcome), $(fr @fig06_meet_outcome); '$(fr @fig02_headline)'; '$(fr @fig06_headline)'; $(cat "$dir/frame.err")"

# A fading is judged in a typical beat, not by the run's one deepest dip:
# the good world's finer line with a beat period of 20 (two columns, so
# that a span of three holds one), falling a hundredfold at every beat and
# once, at t = 110, a millionfold: a factor of 100 in a typical beat and
# 1e6 at the deepest dip.
mkdir -p "$dir/typ" && cp -R "$dir/good/data" "$dir/good/tests" "$dir/typ/"
sed 's/^# result tau_measured = .*/# result tau_measured = 20/' "$dir/good/data/case-fig02-match.dat" > "$dir/typ/data/case-fig02-match.dat"
printf 'figures\tclaim\tsubject\trule\tinput\twindow\nfig02\tfading\tthe fading\tfading_mass\tCASE\t-\n' > "$dir/typ/typ.tsv"
fine_typ() { # AWK-EXPRESSION of k, the column: the line's power there
    awk '/^#/ || $1 == "t" { print; next } { k = $1 / 10; if ($4 == 1 || $4 == 0.001) $4 = '"$1"'; print }' \
        "$dir/good/data/case-fig02-spectrogram-mass-fine.dat" > "$dir/typ/data/case-fig02-spectrogram-mass-fine.dat"
    (cd "$dir/typ" && "$BIN/report-facts" -q -o typ.dat claims=typ.tsv cases="$cases" count_published=no) 2> "$dir/typ.err"
}
ty() { "$BIN/datum" "$dir/typ/typ.dat" "$1" 2>&1; }
fine_typ 'k == 11 ? 1e-6 : k % 2 ? 0.01 : 1'
awk -v v="$(ty '#fig02_fading_value')" -v d="$(ty '#fig02_fading_deepest')" 'BEGIN { exit !(v == 100 && d == 1e6) }' &&
    [ "$(ty @fig02_fading_outcome)" = reproduced ] &&
    pass "report-facts: a line falling a hundredfold at each beat and once a millionfold fades by 100 in a typical beat, 1e6 at its deepest" ||
    fail "report-facts: typical fading $(ty '#fig02_fading_value'), deepest $(ty '#fig02_fading_deepest'), $(ty @fig02_fading_outcome); $(cat "$dir/typ.err")"

# An outcome within a twentieth of its threshold says so: the same line
# falling 10.2-fold at every beat, against the decade asked.
fine_typ 'k % 2 ? 1 / 10.2 : 1'
[ "$(ty @fig02_fading_outcome)" = reproduced ] && [ "$(ty @fig02_fading_marginal)" = yes ] &&
    ty @fig02_headline | grep -qF 'marginal, 2% from its threshold' &&
    pass "report-facts: a fading of 10.2 against 10 is reproduced and marked as marginal, 2% from its threshold" ||
    fail "report-facts: a marginal fading: $(ty @fig02_fading_outcome), marginal $(ty @fig02_fading_marginal), '$(ty @fig02_headline)'; $(cat "$dir/typ.err")"

# A factor short of the decade that its columns' spacing may have set is
# not a difference: a line falling eightfold at every odd column, which
# every other column never sees, is not checked; one that falls fivefold
# over two columns in every four, which every other column sees as well,
# differs.  (A factor that reaches the decade needs no such check: more
# columns can only raise it.)
fine_typ 'k % 2 ? 1 / 8 : 1'
[ "$(ty @fig02_fading_outcome)" = "not checked" ] && [ "$(ty '#fig02_fading_every_other')" = 1 ] &&
    ty @fig02_headline | grep -qF 'every other column of it gives 1: a reading not converged' &&
    pass "report-facts: a fading of 8 that every other column does not see is not checked, as not converged in the columns' spacing" ||
    fail "report-facts: an unconverged fading: $(ty @fig02_fading_outcome), every other $(ty '#fig02_fading_every_other'), '$(ty @fig02_headline)'; $(cat "$dir/typ.err")"
fine_typ 'k % 4 < 2 ? 1 : 0.2'
[ "$(ty @fig02_fading_outcome)" = differs ] && [ "$(ty '#fig02_fading_value')" = 5 ] && [ "$(ty '#fig02_fading_every_other')" = 5 ] &&
    pass "report-facts: a fading of 5 that every other column reads alike differs" ||
    fail "report-facts: a converged fading of 5: $(ty @fig02_fading_outcome), $(ty '#fig02_fading_value'), every other $(ty '#fig02_fading_every_other'); $(cat "$dir/typ.err")"

# Roots that meet only beyond small detuning, a tenth of omega_1, differ:
# the good world's wide sweep stretched threefold in sigma meets at
# |sigma| = 0.3, 15% of its omega_1 of 2, and the drawn one ends at 0.05.
awk 'BEGIN { c = 0 } /^#/ { print; next } !c { for (i = 1; i <= NF; i++) if ($i == "sigma") c = i; print; next }
     NF { $c = 3 * $c } 1' "$dir/good/data/pm1-sigma-beam-wide.dat" > "$dir/frame/data/pm1-sigma-beam-far.dat"
printf 'figures\tclaim\tsubject\trule\tinput\twindow\nfig06\tmeet\tthe meeting\troots_meet\tdata/pm1-sigma-beam-far.dat data/pm1-sigma-beam-cut.dat\t-\n' > "$dir/frame/far.tsv"
frame_facts far
fa() { "$BIN/datum" "$dir/frame/far.dat" "$1" 2>&1; }
[ "$(fa @fig06_meet_outcome)" = differs ] && fa @fig06_headline | grep -qF 'the last of the masses meeting only at $|\sigma|$ = 0.3, 15% of $\omega_1$, beyond small detuning' &&
    pass "report-facts: roots meeting only at 15% of omega_1, beyond small detuning, differ" ||
    fail "report-facts: roots meeting beyond small detuning: $(fa @fig06_meet_outcome), '$(fa @fig06_headline)'; $(cat "$dir/far.err")"

# A peak that moves by one step of its sweep has not been seen to move:
# each mass's grid peak lies within half a step of its own, so two masses
# whose grid peaks are one step apart may peak at one s_e.
awk 'BEGIN { print "# perturb-elliptic (made up)"; print "m se tau_b"
    for (b = 1; b <= 2; b++) for (i = 1; i <= 9; i++) printf "%g %g %g\n", b / 10, i / 10, 100 - (i - 2 - b) ^ 2 }' \
    > "$dir/frame/data/pm1-se-mass-step.dat"
printf 'figures\tclaim\tsubject\trule\tinput\twindow\nfig13\tpeak\tthe peak\tpeak_moves\tdata/pm1-se-mass-step.dat\tse 0.1 0.9\n' > "$dir/frame/step.tsv"
frame_facts step
st() { "$BIN/datum" "$dir/frame/step.dat" "$1" 2>&1; }
[ "$(st '#fig13_peak_value')" = 1 ] && [ "$(st '#fig13_peak_threshold')" = 1 ] && [ "$(st @fig13_peak_outcome)" = differs ] &&
    pass "report-facts: a peak moving by one step of its sweep, against more than one, differs" ||
    fail "report-facts: a one-step move: $(st '#fig13_peak_value') steps against $(st '#fig13_peak_threshold'), $(st @fig13_peak_outcome); $(cat "$dir/step.err")"

# Lines dominate their neighbours only by as much as a line stands above
# its sides, a decade: the good world's mass spectrum with its odd lines
# raised from 1e-5 to half, so that the even lines stand only about twice
# above them.
awk '/^#/ || $1 == "omega" { print; next } { if ($2 == 0.00001) $2 = 0.5; print }' "$dir/good/data/case-fig14-psd-mass.dat" > "$dir/frame/data/case-fig14-psd-mass.dat"
cp "$dir/good/data/case-fig14-numerical.dat" "$dir/frame/data/"
printf 'figures\tclaim\tsubject\trule\tinput\twindow\nfig14\tlines\tthe lines\teven_lines\tCASE\t-\n' > "$dir/frame/twice.tsv"
frame_facts twice
tw() { "$BIN/datum" "$dir/frame/twice.dat" "$1" 2>&1; }
awk -v v="$(tw '#fig14_lines_value')" -v t="$(tw '#fig14_lines_threshold')" 'BEGIN { exit !(v > 1.5 && v < 3 && t == 10) }' &&
    [ "$(tw @fig14_lines_outcome)" = differs ] &&
    pass "report-facts: even lines standing twice above the odd ones, against a decade, differ" ||
    fail "report-facts: lines twice their neighbours: $(tw '#fig14_lines_value') against $(tw '#fig14_lines_threshold'), $(tw @fig14_lines_outcome); $(cat "$dir/twice.err")"

# A line that a rule rests on past the spectrum's top (the output step's
# Nyquist frequency) is not read as no power: the good world's tip
# spectrum cut at 10.5 omega_1, the odd lines' rise near the beam's third
# frequency (9.2 omega_1, the strongest odd line at 9) has no line at 11
# to stand above, and is not checked, saying why.
awk '/^#/ || $1 == "omega" || $1 <= 10.5 * 1.0004' "$dir/good/data/case-fig14-psd-tip.dat" > "$dir/frame/data/case-fig14-psd-tip.dat"
printf 'figures\tclaim\tsubject\trule\tinput\twindow\nfig15\trise\tthe rise\todd_lines_rise\tCASE\t-\n' > "$dir/frame/top.tsv"
frame_facts top
tp() { "$BIN/datum" "$dir/frame/top.dat" "$1" 2>&1; }
[ "$(tp @fig15_rise_outcome)" = "not checked" ] && tp @fig15_headline | grep -qF 'the line at 11 $\omega_1$ it is judged against lies past the spectrum' &&
    tp @fig15_rise_detail | grep -qF 'the strongest odd line is at 5 $\omega_1$ and stands above' &&
    pass "report-facts: a line past the spectrum's top leaves the claim not checked, and says why" ||
    fail "report-facts: a line past the spectrum's top: $(tp @fig15_rise_outcome); '$(tp @fig15_headline)'; '$(tp @fig15_rise_detail)'; $(cat "$dir/top.err")"

# A band without a line is not a line: the good world's tip spectrum with
# the odd lines near the beam's third frequency (9.2 omega_1) gone, the
# band at 9 omega_1 holding background at twice the level beside it, which
# would stand above the bands at 7 and 11 by that factor: the rise there
# differs, and says why; and the dominance of the odd lines, whose band
# at 9 holds no line, differs too.
cp "$dir/frame/data/case-fig14-psd-tip.dat" "$dir/frame/cut"
awk '/^#/ || $1 == "omega" { print; next }
     { r = $1 / 1.0004; k = int(r + 0.5); d = r - k; if (d < 0) d = -d
       if (d < 0.3 && (k == 7 || k == 9 || k == 11)) $2 = k == 9 ? 2e-6 : 1e-6; print }' \
    "$dir/good/data/case-fig14-psd-tip.dat" > "$dir/frame/data/case-fig14-psd-tip.dat"
printf 'figures\tclaim\tsubject\trule\tinput\twindow\nfig15\trise\tthe rise\todd_lines_rise\tCASE\t-\nfig15\tlines\tthe lines\todd_lines\tCASE\t-\n' > "$dir/frame/noline.tsv"
frame_facts noline
nl() { "$BIN/datum" "$dir/frame/noline.dat" "$1" 2>&1; }
[ "$(nl @fig15_rise_outcome)" = differs ] && nl @fig15_rise_detail | grep -qF 'the strongest odd line is at 9 $\omega_1$, but it is no line' &&
    [ "$(nl @fig15_lines_outcome)" = differs ] && [ "$(nl '#fig15_lines_unseen')" = 7 ] &&
    pass "report-facts: background bands twice the level beside them are no lines: the rise near the third frequency and the odd lines' dominance differ" ||
    fail "report-facts: bands without lines: rise $(nl @fig15_rise_outcome), '$(nl @fig15_rise_detail)', dominance $(nl @fig15_lines_outcome), first unseen $(nl '#fig15_lines_unseen'); $(cat "$dir/noline.err")"
mv "$dir/frame/cut" "$dir/frame/data/case-fig14-psd-tip.dat"

# A spectrogram's line read past its top would read its last bin: refused.
awk '/^#/ || $1 == "t" || $2 <= 2.5' "$dir/good/data/case-fig14-spectrogram-tip-fine.dat" > "$dir/frame/data/case-fig14-spectrogram-tip-fine.dat"
printf 'figures\tclaim\tsubject\trule\tinput\twindow\nfig15\tsteady\tthe steady line\tsteady_tip11\tCASE\t-\n' > "$dir/frame/steady.tsv"
(cd "$dir/frame" && refuses "report-facts refuses a spectrogram line past the spectrum's top" "no bin within one bin's width of omega = 11" \
    report-facts -q -o "$dir/frame/steady.dat" claims=steady.tsv cases="$cases" count_published=no)

# Where xi2 steps, against the zero of eq. (28)'s factor, -2 nu2 p10: two
# masses (nu2 0.25 and 0.5, p10 0.03: zeros at -0.015 and -0.03) whose
# xi2 steps there, then the heavier's moved two steps further out.
steps() { # SIGMA_OF_THE_HEAVIER_STEP
    awk -v at="$1" 'BEGIN { print "# perturb-elliptic (made up)"; print "# p10 = 0.03  (made up)"; print "m sigma nu2 xi2"
        for (b = 1; b <= 2; b++) for (i = -40; i <= 0; i++) { x = i / 1000; z = b == 1 ? -0.015 : at
            printf "%g %.17g %g %g\n", b, x, 0.25 * b, x < z ? 1e-9 : 7e-8 } }' > "$dir/frame/steps.dat"
    (cd "$dir/frame" && "$BIN/report-facts" -q -o steps.out claims=none count_published=no root_steps_file=steps.dat &&
     "$BIN/datum" steps.out '#root_steps_at_factor')
}
[ "$(steps -0.0305)" = 2 ] && [ "$(steps -0.0325)" = 1 ] &&
    pass "report-facts: xi2's steps found at the zero of eq. (28)'s factor, and not when one lies two steps off" ||
    fail "report-facts: xi2's steps at the factor's zero: $(steps -0.0305) and $(steps -0.0325), want 2 and 1"

# How the power falls between lines, on a made-up mass spectrum whose
# background falls as the inverse sixth power of the distance from the
# line at twice omega_1, as a Hann window's leakage does: k = 6, to the
# grid's 0.005 in omega (a hundredth in k).
awk 'BEGIN { print "# stft (made up)"; print "omega psd"
    for (i = 1; i <= 3000; i++) { w = i / 200; r = w / 1.0004; k = int(r + 0.5); d = r - 2; d = d < 0 ? -d : d
        printf "%.17g %.17g\n", w, ((r - k) ^ 2 < 0.0004 && k >= 1) ? (k % 2 ? 1e-12 : 1) : 1e-3 * d ^ -6 } }' > "$dir/frame/data/case-fig14-psd-mass.dat"
printf 'figures\tclaim\tsubject\trule\tinput\twindow\nfig14\tlines\tthe lines\teven_lines\tCASE\t-\n' > "$dir/frame/leak.tsv"
leak=$(frame_facts leak && "$BIN/datum" "$dir/frame/leak.dat" '#fig14_lines_leak_exponent')
awk -v k="$leak" 'BEGIN { exit !(k > 5.99 && k < 6.01) }' &&
    pass "report-facts: power falling as the inverse sixth power of the distance from a line gives k = $leak" ||
    fail "report-facts: the leakage's exponent of a made-up inverse-sixth-power background: $leak, want 6"

# A headline says how much a reproduced claim tested: sigma with the beat
# period's difference at the published sigma and the room its printed
# digits leave it, the roots' meeting with where it happens, each the
# number the claim's own facts give.
room=$(printf '%.2g' "$("$BIN/datum" "$dir/good/facts.dat" '#fig02_sigma_period_allowed_percent' 2>&1)")
off=$(printf '%.2g' "$("$BIN/datum" "$dir/good/facts.dat" '#fig02_sigma_period_size_percent' 2>&1)")
at=$(printf '%.3g' "$(meet good meet_sigma)")
"$BIN/datum" "$dir/good/facts.dat" @fig02_headline | grep -qF "reproduced, the run's beat period $off% from PM1's at the published \$\\sigma\$, whose printed digits, with our match's tolerance, leave $room% of room" &&
    "$BIN/datum" "$dir/good/facts.dat" @fig06_headline | grep -qF "reproduced, at \$|\\sigma|\$ = $at," &&
    pass "report-facts: the headlines qualify sigma by the period's difference, $off%, and its room, $room%, and the roots' meeting by where, $at" ||
    fail "report-facts: the headlines '$("$BIN/datum" "$dir/good/facts.dat" @fig02_headline)' and '$("$BIN/datum" "$dir/good/facts.dat" @fig06_headline)' do not give room $room% and meeting $at"

# The room is PM1's own across the printed band, at the published sigma,
# not the slope at our match (which in Figures 14-17 lies a decade away):
# in the good world (published -0.0008 +- 0.00005, the run's period 100,
# the certificate's 0.01, a made-up slope of 1000 at the match) it is
# tau_b's move from -0.0008 to the band's end on the run's side, plus the
# certificate's, in percent of tau_b there, with tau_b from perturb-elliptic
# (run=summary) at the case's start; the slope's would be 0.06/100.01.
tau_pm1() { "$BIN/perturb-elliptic" -q -o "$dir/good/t.dat" run=summary m=1 se=0.5 s0=0.53 vt0=0.00001 sigma="$1" && "$BIN/datum" "$dir/good/t.dat" '#tau_b'; }
awk -v got="$("$BIN/datum" "$dir/good/facts.dat" '#fig02_sigma_period_allowed_percent')" -v pub_file="$("$BIN/datum" "$dir/good/facts.dat" '#fig02_sigma_tau_published')" \
    -v at="$(tau_pm1 -0.0008)" -v lo="$(tau_pm1 -0.00085)" -v hi="$(tau_pm1 -0.00075)" 'BEGIN {
    run = 100; a = lo - at; b = hi - at; room = 0
    if (a * (run - at) > 0) room = a < 0 ? -a : a
    if (b * (run - at) > 0 && (b < 0 ? -b : b) > room) room = b < 0 ? -b : b
    want = 100 * (room + 0.01) / pub_file; slope = 100 * (1000 * 0.00005 + 0.01) / pub_file
    d = got - want; if (d < 0) d = -d; e = got - slope; if (e < 0) e = -e
    exit !(d <= 1e-12 * want && e > 0.5 * slope) }' &&
    pass "report-facts: the room is PM1's move across the printed band at the published sigma, $("$BIN/datum" "$dir/good/facts.dat" '#fig02_sigma_period_allowed_percent')%, not the slope at the match's" ||
    fail "report-facts: the room $("$BIN/datum" "$dir/good/facts.dat" '#fig02_sigma_period_allowed_percent')% is not PM1's move across the band (tau_b $(tau_pm1 -0.00085), $(tau_pm1 -0.0008), $(tau_pm1 -0.00075))"

# A claim decided again at exact tuning (FILE ALSO) says so in its
# headline, and whether the outcome there is the same: the good world's
# Figure 12 with the bad world's sweep at sigma = 0 reproduces but
# differs there.
printf 'figures\tclaim\tsubject\trule\tinput\twindow\nfig12\tfalls\tthe fall\tfalls_outwards\tdata/pm1-se-beam.dat %s\tse 0.01 0.9\n' \
    "$dir/bad/data/pm1-se-beam-exact.dat" > "$dir/good/also.tsv"
also=$(cd "$dir/good" && "$BIN/report-facts" -q -o also.dat claims=also.tsv count_published=no && "$BIN/datum" also.dat @fig12_headline)
[ "$("$BIN/datum" "$dir/good/facts.dat" @fig12_headline)" = 'The fall towards the free end reproduced, and at $\sigma$ = 0 too' ] &&
    [ "$also" = 'The fall reproduced, but differs at $\sigma$ = 0' ] &&
    pass "report-facts: a claim decided again at sigma = 0 says whether it holds there too" ||
    fail "report-facts: the headlines of a claim decided again at sigma = 0: '$("$BIN/datum" "$dir/good/facts.dat" @fig12_headline)', '$also'"

# The energy exchange at the matched sigma, which a case's page warns on:
# PM1 within half of the run's largest mass (0.05) and tip (0.1)
# amplitudes, and of the depth of their exchange (0.9), reproduces it; a
# mass or a tip amplitude, or a depth, off by more differs.
mkdir -p "$dir/amp/data" "$dir/amp/tests"
case_files "$dir/amp/data" x 1
envelope "$dir/amp/data/x-numerical-envelope.dat" s 0.5 0.05 0.1
printf 'id\tpublished\ttolerance\tfile\tcolumn\trow\tkind\tclass\tdigits\tdocumented\tprinted\n' > "$dir/amp/tests/published.tsv"
for want in "reproduced 0.04 0.09 0.9" "reproduced 0.05 0.1 0.5" "differs 0.02 0.1 0.9" "differs 0.05 0.0001 0.9" \
            "differs 0.08 0.1 0.9" "differs 0.05 0.1 0.4" "differs 0.05 0.1 0"; do
    set -- $want
    envelope "$dir/amp/data/x-perturbation-envelope.dat" s1 0 "$2" "$3" "$4"
    got=$(cd "$dir/amp" && "$BIN/report-facts" -q -o facts.dat claims="$OLDPWD/report/case-claims.tsv" cases=case=x count_published=no &&
          "$BIN/datum" facts.dat @case_exchange_outcome)
    [ "$got" = "$1" ] && pass "report-facts: the exchange with a mass amplitude $2, a tip amplitude $3 and a depth $4 against 0.05, 0.1 and 0.9 $got" ||
        fail "report-facts: the exchange with $2, $3, depth $4 against 0.05, 0.1, 0.9: $got, want $1"
done
# The depth is read over a period: a dip of the run's tip to zero in one
# bin, shorter than a period, leaves its exchange's depth as it was.
envelope "$dir/amp/data/x-perturbation-envelope.dat" s1 0 0.05 0.1
tip_depth() { (cd "$dir/amp" && "$BIN/report-facts" -q -o facts.dat claims="$OLDPWD/report/case-claims.tsv" cases=case=x count_published=no &&
               "$BIN/datum" facts.dat '#case_exchange_tip_depth_run'); }
smooth=$(tip_depth)
awk 'NR == 15 { $4 = 0; $5 = 0 } 1' "$dir/amp/data/x-numerical-envelope.dat" > "$dir/amp/dip" && mv "$dir/amp/dip" "$dir/amp/data/x-numerical-envelope.dat"
dipped=$(tip_depth)
[ -n "$smooth" ] && [ "$dipped" = "$smooth" ] &&
    pass "report-facts: a one-bin dip of the tip to zero leaves its exchange's depth at $smooth, not 1" ||
    fail "report-facts: the tip's depth is $smooth without a one-bin dip and $dipped with it"

# A depth reading below its floor, how far sampling at the output step h
# reads a crest low, 1 - cos(omega h / 2), is no exchange: two such
# readings agree whatever their ratio, 0.0003 against 0.0001 (the mass's
# floor near omega = 5.8 at h = 0.02 is 1.7e-3, the tip's 4.2e-4), and
# the page says why; one such against a seen 0.9 differs.
exchange_at() { # RUN_DEPTH PM1_DEPTH: the exchange's outcome and depths text
    envelope "$dir/amp/data/x-numerical-envelope.dat" s 0.5 0.05 0.1 "$1"
    envelope "$dir/amp/data/x-perturbation-envelope.dat" s1 0 0.05 0.1 "$2"
    (cd "$dir/amp" && "$BIN/report-facts" -q -o facts.dat claims="$OLDPWD/report/case-claims.tsv" cases=case=x count_published=no &&
     "$BIN/datum" facts.dat @case_exchange_outcome && "$BIN/datum" facts.dat @case_exchange_depths_text)
}
exchange_at 0.0003 0.0001 > "$dir/amp/got"
[ "$(sed -n 1p "$dir/amp/got")" = reproduced ] && [ "$(grep -o 'lies below its floor' "$dir/amp/got" | wc -l)" = 4 ] &&
    pass "report-facts: depths of 0.0003 and 0.0001, below their floors, are both no exchange, and the page says so" ||
    fail "report-facts: depths below their floors: $(cat "$dir/amp/got")"
[ "$(exchange_at 0.9 0.0001 | sed -n 1p)" = differs ] &&
    pass "report-facts: a depth below its floor against a seen 0.9 differs" ||
    fail "report-facts: a depth below its floor against 0.9: $(exchange_at 0.9 0.0001)"
# Whether some detuning gives PM1 both the run's beat period and its
# exchange, on Figures 16-17's parameters (m = 1, s_e = 0.9, the energy in
# the mass), checked against perturb-elliptic's own tau_b.  A run that
# exchanges fully (mass 0.05, tip 0.1) at a period of 373.47: PM1's
# exchanging orbits beat no faster than about 387, so none; the shortest
# is PM1's tau_b at its sigma, to rounding, and a minimum (longer 0.002
# either side).  At a period of 400 one is found, whose tau_b is 400 to the
# bisection's 1e-9, and it is not the made-up match at -0.1008.  A run that
# keeps its energy in the mass (tip 1e-5) at 373.47: the orbit PM1 has at
# the match, which is found as the matched sigma itself.
mkdir -p "$dir/like/data" "$dir/like/tests"
case_files "$dir/like/data" x 1
printf 'id\tpublished\ttolerance\tfile\tcolumn\trow\tkind\tclass\tdigits\tdocumented\tprinted\n' > "$dir/like/tests/published.tsv"
printf '# galerkin-integrate (made up)\n# m = 1  (made up)\n# se = 0.9  (made up)\n# s0 = 0.95  (made up)\n# vt0 = 0.00001  (made up)\n# omega = 3.5  (made up)\n# result natural_detuning = -0.0270848\nt s tip\n0 0.95 0.00001\n' > "$dir/like/data/x-numerical.dat"
like() { # TAU TIP: the facts of a run with that period and largest tip
    printf '# sigma-match (made up)\n# result sigma = -0.10075929\n# result sigma_low = -0.1007634\n# result sigma_high = -0.1007552\n# result tau_measured = %s\n# result dtau_dsigma = 1e5\n# result tau_allowed = 0.04\n# result omega1_onemode = 1.7635424\n# result beyond_separatrix = 1\n# result separatrix_sigma = -0.0994202\n# result separatrix_percent = 98.671\nbeat t_start t_end period\n1 0 %s %s\n' "$1" "$1" "$1" > "$dir/like/data/x-match.dat"
    envelope "$dir/like/data/x-numerical-envelope.dat" s 0.9 0.05 "$2"
    (cd "$dir/like" && "$BIN/report-facts" -q -o facts.dat claims="$OLDPWD/report/case-claims.tsv" cases=case=x count_published=no)
}
tau_at() { "$BIN/perturb-elliptic" -q -o "$dir/like/s.dat" run=summary m=1 se=0.9 s0=0.95 vt0=0.00001 sigma="$1" && "$BIN/datum" "$dir/like/s.dat" "#tau_b"; }
lf() { "$BIN/datum" "$dir/like/facts.dat" "$1"; }
like 373.47 0.1
at=$(lf '#case_exchange_like_run_shortest_sigma') short=$(lf '#case_exchange_like_run_shortest')
lo=$(tau_at "$(awk -v s="$at" 'BEGIN { printf "%.17g", s - 0.002 }')") hi=$(tau_at "$(awk -v s="$at" 'BEGIN { printf "%.17g", s + 0.002 }')")
lf @case_exchange_like_run | grep -q 'no detuning gives both' &&
    awk -v a="$short" -v b="$(tau_at "$at")" -v lo="$lo" -v hi="$hi" 'BEGIN { d = a - b; if (d < 0) d = -d
        exit !(d <= 1e-12 * b && lo > a && hi > a && a > 373.47) }' &&
    pass "report-facts: no exchanging PM1 orbit beats at 373.47: the shortest, $short at sigma $at, is tau_b there and a minimum ($lo, $hi either side)" ||
    fail "report-facts: exchange at 373.47: '$(lf @case_exchange_like_run)', shortest $short at $at (tau_b there $(tau_at "$at"), either side $lo, $hi)"
like 400 0.1
root=$(lf '#case_exchange_like_run_sigma')
lf @case_exchange_like_run | grep -q 'not the matched' &&
    awk -v t="$(tau_at "$root")" 'BEGIN { d = t - 400; if (d < 0) d = -d; exit !(d <= 1e-9 * 400) }' &&
    pass "report-facts: an exchanging PM1 orbit beats at 400: sigma $root, tau_b there $(tau_at "$root")" ||
    fail "report-facts: exchange at 400: '$(lf @case_exchange_like_run)', sigma $root, tau_b there $(tau_at "$root")"
like 373.47 0.00001
# The separatrix between exact tuning and the match, as sigma-match found
# it, in the sigma claim's words; its absence where there is none (the
# Figures 14-15 world above, beyond_separatrix = 0).
[ "$(lf @case_sigma_separatrix_sentence)" = "Our match lies beyond a separatrix of PM1, a pole of its \$\\tau_b\$ at \$\\sigma\$ = -0.0994, 99% of the way from exact tuning to the match, where PM1's orbit changes kind" ] &&
    [ "$("$BIN/datum" "$dir/good/facts.dat" @fig02_sigma_separatrix_sentence)" = "PM1 has no separatrix between exact tuning and our match" ] &&
    pass "report-facts: the separatrix the match lies beyond, and none where there is none" ||
    fail "report-facts: separatrix: '$(lf @case_sigma_separatrix_sentence)', '$("$BIN/datum" "$dir/good/facts.dat" @fig02_sigma_separatrix_sentence)'"
like 373.47 0.00001
lf @case_exchange_like_run | grep -q 'the matched $\\sigma$ itself' &&
    pass "report-facts: a run that keeps its energy in the mass is matched by PM1's orbit at the matched sigma $(lf '#case_exchange_like_run_sigma')" ||
    fail "report-facts: a run without exchange: '$(lf @case_exchange_like_run)'"
# The floor bounds the reading of a constant amplitude: PM1's mass and tip
# of constant amplitudes at 2 omega_1 and omega_1 (Figures 16-17's omega_1,
# 1.7635424), sampled at 0.05 and reduced by envelope to bins of 3 as the
# case's are, read as depths above 0 (the samples miss the crests) and at
# most the floor, 1 - cos(omega_1 0.05) for the mass and
# 1 - cos(omega_1 0.025) for the tip; each is no exchange.
awk 'BEGIN { w = 1.7635424; print "t s1 tip"; for (i = 0; i <= 6000; i++) { t = 0.05 * i
    printf "%.17g %.17g %.17g\n", t, 0.05 * cos(2 * w * t + 0.3), 1e-5 * cos(w * t + 0.1) } }' > "$dir/like/h.dat"
"$BIN/envelope" -q -o "$dir/like/data/x-perturbation-envelope.dat" in="$dir/like/h.dat" columns='s1 tip' bins=100
like 373.47 0.1
awk -v r="$(lf '#case_exchange_mass_depth_pm1')" -v f="$(lf '#case_exchange_mass_floor_pm1')" \
    -v tr="$(lf '#case_exchange_tip_depth_pm1')" -v tf="$(lf '#case_exchange_tip_floor_pm1')" 'BEGIN { w = 1.7635424
    m = 1 - cos(w * 0.05); t = 1 - cos(w * 0.025)
    exit !(r > 0 && r <= f && tr > 0 && tr <= tf && (f - m) ^ 2 <= (1e-6 * m) ^ 2 && (tf - t) ^ 2 <= (1e-6 * t) ^ 2) }' &&
    [ "$(lf @case_exchange_depths_text | grep -o "PM1's [a-z]* reading, [^ ]*, lies below its floor" | wc -l)" = 2 ] &&
    pass "report-facts: constant amplitudes sampled at 0.05 read depths of $(lf '#case_exchange_mass_depth_pm1') and $(lf '#case_exchange_tip_depth_pm1'), above 0 and within their floors" ||
    fail "report-facts: constant amplitudes: mass $(lf '#case_exchange_mass_depth_pm1') floor $(lf '#case_exchange_mass_floor_pm1'), tip $(lf '#case_exchange_tip_depth_pm1') floor $(lf '#case_exchange_tip_floor_pm1'); $(lf @case_exchange_depths_text)"


# Bad claim tables: each refused with its file and line, no output left.
cd "$dir/good"
bad() { printf 'figures\tclaim\tsubject\trule\tinput\n%s\n' "$2" > bad.tsv; refuses "report-facts refuses $1" "$3" report-facts -q -o "$dir/out" claims=bad.tsv cases="$cases"; }
bad "an unknown rule" "$(printf 'fig06\tx\tx\tmagic\tdata/pm1-sigma-beam.dat')" "bad.tsv:2: no rule 'magic'"
bad "a case rule given a file" "$(printf 'fig02\tx\tx\tsigma\tdata/pm1-sigma-beam.dat')" "bad.tsv:2: rule sigma takes CASE"
bad "a file rule given CASE" "$(printf 'fig06\tx\tx\troots_meet\tCASE')" "bad.tsv:2: rule roots_meet takes a data file"
bad "a case rule of a figure no case draws" "$(printf 'fig06\tx\tx\tsigma\tCASE')" "bad.tsv:2: no case draws"
bad "an input of three files" "$(printf 'fig12\tx\tx\tfalls_outwards\tdata/pm1-se-beam.dat a b')" "is not FILE or FILE ALSO"
bad "a comparison of two cases without the second" "$(printf 'fig16\tx\tx\tweaker_high_mass\tCASE')" "takes CASE FIGURE, not 'CASE'"
bad "a comparison with a figure no case draws" "$(printf 'fig16\tx\tx\tweaker_high_mass\tCASE fig99')" "no case draws fig99"
bad "a missing input" "$(printf 'fig06\tx\tx\tcoupling_widens\tdata/none.dat')" "bad.tsv:2: data/none.dat: cannot open"
bad "the roots' meeting without its drawn sweep" "$(printf 'fig06\tx\tx\troots_meet\tdata/pm1-sigma-beam-wide.dat')" "roots_meet takes two files, WIDE DRAWN"
bad "a claim listed twice" "$(printf 'fig06\tx\tx\tunchecked\t-\nfig06\tx\tx\tunchecked\t-')" "claim x of fig06 is listed twice"
printf 'figures\tclaim\tsubject\trule\n' > bad.tsv
refuses "report-facts refuses a claims table without its input column" "has no column 'input'" report-facts -q -o "$dir/out" claims=bad.tsv cases="$cases"
# A window: the rows of a sweep that the figure draws.  The bad world's
# tau_b rises again from s_e = 0.8: measured over s_e up to 0.75 it falls
# to the end, over all of the sweep it does not.
window() { # WINDOW: the outcome of fig12's fall in the bad world over it
    printf 'figures\tclaim\tsubject\trule\tinput\twindow\nfig12\tfalls\tthe fall\tfalls_outwards\tdata/pm1-se-beam.dat\t%s\n' "$1" > w.tsv
    (cd "$dir/bad" && "$BIN/report-facts" -q -o w.dat claims="$dir/good/w.tsv" cases="$cases" && "$BIN/datum" w.dat @fig12_falls_outcome)
}
[ "$(window 'se 0.1 0.75')" = reproduced ] && [ "$(window -)" = differs ] && [ "$(window 'se 0.1 0.9')" = differs ] &&
    pass "a window decides on its rows: reproduced to s_e = 0.75, differs to 0.9 and over the whole sweep" ||
    fail "windows: $(window 'se 0.1 0.75') to 0.75, $(window -) without, $(window 'se 0.1 0.9') to 0.9"
windowed() { printf 'figures\tclaim\tsubject\trule\tinput\twindow\n%s\n' "$2" > bad.tsv; refuses "report-facts refuses $1" "$3" report-facts -q -o "$dir/out" claims=bad.tsv cases="$cases"; }
windowed "a window whose ends are reversed" "$(printf 'fig12\tx\tx\tfalls_outwards\tdata/pm1-se-beam.dat\tse 0.9 0.1')" "bad.tsv:2: window 'se 0.9 0.1' is not COLUMN LO HI"
windowed "a window of a case's rule" "$(printf 'fig02\tx\tx\tsigma\tCASE\tse 0.1 0.9')" "bad.tsv:2: a window is a sweep's rows"
windowed "a window with no row" "$(printf 'fig12\tx\tx\tfalls_outwards\tdata/pm1-se-beam.dat\tse 2 3')" "no row with se from 2 to 3"
windowed "a window of a column the file lacks" "$(printf 'fig12\tx\tx\tfalls_outwards\tdata/pm1-se-beam.dat\tnope 0 1')" "has no column 'nope'"
