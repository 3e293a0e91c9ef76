#!/bin/sh
# atlas-facts decides what a family of the atlas shows; here on a made-up
# family table of two masses, five points each, for the first model, and
# one row of a second model that must not count.  With the bands at 1% and
# 10%: mass 0.4 has r = 0.005, 0.005, -0.05, 0.2 and a point without a
# beat; mass 1 a point not computed, r = 0.0099 uncertified (moved 0.001:
# across the 1% edge), 0.02 made again at rtol 1e-12, 0.3 and 0.3.  Every
# count, each band's runs of neighbouring points, the largest difference,
# the refined and the uncertified points follow from that by hand.  Bad
# tables are refused: exit 2, no file.
SUITE=atlas-facts
. tests/lib.sh
printf '# result atlas_close = 0.01\n# result atlas_far = 0.1\n' > "$dir/settings.dat"
printf 'run = sweep\nsweep = se\np10 = 1e-5\np20 = 0.05\n' > "$dir/family.par"
header="# sweep: se
# family_file: $dir/family.par"
table() { # FILE HEADER-LINE COLUMNS
    {
        printf '# atlas-collect (made up)\n# models = nm1, nm-4  (made up)\n%s\n' "$2"
        echo "$3"
        # m se model computed measured certified tau tau_relative tau_change rtol
        cat <<'ROWS'
0.4 0.2 1 1 1 1 100 0.005 0 1e-10
0.4 0.35 1 1 1 1 100 0.005 0 1e-10
0.4 0.5 1 1 1 1 100 -0.05 0 1e-10
0.4 0.65 1 1 1 1 100 0.2 0 1e-10
0.4 0.8 1 1 0 NaN NaN NaN NaN 1e-10


1 0.2 1 0 NaN NaN NaN NaN NaN NaN
1 0.35 1 1 1 0 100 0.0099 0.1 1e-10
1 0.5 1 1 1 1 100 0.02 0 1e-12
1 0.65 1 1 1 1 100 0.3 0 1e-10
1 0.8 1 1 1 1 100 0.3 0 1e-10
1 0.8 2 1 1 1 100 0.5 0 1e-10
ROWS
    } > "$1"
}
columns="m se model computed measured certified tau tau_relative tau_change rtol"
table "$dir/family.dat" "$header" "$columns"
"$BIN/atlas-facts" -q -o "$dir/facts.dat" in="$dir/family.dat" settings_file="$dir/settings.dat"
f() { "$BIN/datum" "$dir/facts.dat" "$1"; }
counts="$(f '#points') $(f '#near') $(f '#middle') $(f '#far') $(f '#nobeat') $(f '#missing') $(f '#measured') $(f '#certified')"
[ "$counts" = "10 3 2 3 1 1 8 7" ] &&
    pass "counts of the first model: 10 points, 3 near, 2 middle, 3 far, 1 without a beat, 1 not computed, 8 measured, 7 certified" ||
    fail "counts: $counts"
expect() { # N TEXT
    got=$(f "@finding_$1")
    [ "$got" = "$2" ] && pass "finding $1: $2" || fail "finding $1: '$got', not '$2'"
}
[ "$(f @start)" = beam ] && [ "$(f @sweep)" = se ] && pass "p20 = 0.05 > p10 = 1e-5: the energy starts in the beam" ||
    fail "start $(f @start), sweep $(f @sweep)"
[ "$(f @masses)" = "0.4 1" ] && [ "$(f @models)" = "nm1 nm-4" ] && pass "the masses and models, for the figure: $(f @masses); $(f @models)" ||
    fail "masses '$(f @masses)', models '$(f @models)'"
[ "$(f '#findings')" = 5 ] && pass "five findings" || fail "$(f '#findings') findings"
expect 1 "Of 8 points of nm1 with a measured beat, PM1's beat period is within 1% of nm1's at 3, within 1%-10% at 2 and further at 3; 1 more had no beat within their run; 1 was not computed."
expect 2 "m = 0.4: within 1% at \$s_e\$ from 0.2 to 0.35; within 10% at \$s_e\$ from 0.2 to 0.5. Largest difference +20.0%, nm1's period longer, at \$s_e\$ = 0.65; 1 point without a beat."
expect 3 "m = 1: within 1% at \$s_e\$ = 0.35; within 10% at \$s_e\$ from 0.35 to 0.5. Largest difference +30.0%, nm1's period longer, at \$s_e\$ = 0.65."
expect 4 "1 point missed the certificate at rtol 1e-10 and was made again at tighter tolerances, down to rtol 1e-12: 1 of them was then certified."
expect 5 "1 measured point is not certified: its period moved by 0.001 to 0.001 of itself under the certificate; within that change of a band's edge, so that their band is uncertain: m = 1, \$s_e\$ = 0.35."
table "$dir/bad.dat" "$header" "m se model computed measured certified tau tau_rel tau_change rtol"
refuses "a table without tau_relative" "no column 'tau_relative'" atlas-facts -o "$dir/out" in="$dir/bad.dat" settings_file="$dir/settings.dat"
table "$dir/bad.dat" "# family_file: $dir/family.par" "$columns"
refuses "a table that names no sweep" "sweep" atlas-facts -o "$dir/out" in="$dir/bad.dat" settings_file="$dir/settings.dat"
printf 'run = sweep\np10 = 1e-5\n' > "$dir/nop20.par"
table "$dir/bad.dat" "# sweep: se
# family_file: $dir/nop20.par" "$columns"
refuses "a family file without p20" "p20" atlas-facts -o "$dir/out" in="$dir/bad.dat" settings_file="$dir/settings.dat"
table "$dir/bad.dat" "$header" "$columns"
sed -i 's/^0.4 0.5 /NaN 0.5 /' "$dir/bad.dat"
refuses "a mass that is NaN" "row 3 of 'm' is 'NaN'" atlas-facts -o "$dir/out" in="$dir/bad.dat" settings_file="$dir/settings.dat"

# The atlas's counts summed over its families' facts (family_facts=), for the
# report's abstract: two made-up facts files of one model add up; a second
# model among them, or in= and family_facts= together, are refused.
facts() { # FILE MODEL POINTS NEAR MIDDLE FAR NOBEAT
    printf '# atlas-facts (made up)\n# result points = %s\n# result near = %s\n# result middle = %s\n# result far = %s\n# result nobeat = %s\n# result missing = 0\n# result measured = %s\n# result certified = %s\n# result near_percent = 1\n# result far_percent = 10\n# model: %s\n' \
        "$3" "$4" "$5" "$6" "$7" "$(($4 + $5 + $6))" "$(($4 + $5 + $6))" "$2" > "$1"
}
facts "$dir/f1.dat" nm1 10 1 5 3 1; facts "$dir/f2.dat" nm1 8 2 5 1 0
"$BIN/atlas-facts" -q -o "$dir/sum.dat" family_facts="$dir/f1.dat $dir/f2.dat"
s() { "$BIN/datum" "$dir/sum.dat" "$1"; }
[ "$(s '#points')" = 18 ] && [ "$(s '#near')" = 3 ] && [ "$(s '#middle')" = 10 ] && [ "$(s '#far')" = 4 ] &&
    [ "$(s '#nobeat')" = 1 ] && [ "$(s '#measured')" = 17 ] && [ "$(s '#families')" = 2 ] && [ "$(s @model)" = nm1 ] &&
    pass "atlas-facts: two families' counts summed (18 points, 3 near, 10 middle, 4 far, 1 without a beat)" ||
    fail "atlas-facts: sums $(s '#points') points, $(s '#near') near, $(s '#middle') middle, $(s '#far') far, model $(s @model)"
facts "$dir/f3.dat" lagrangian-1 8 2 5 1 0
refuses "families of two models" "model 'lagrangian-1', where the other families have 'nm1'" atlas-facts -o "$dir/out" family_facts="$dir/f1.dat $dir/f3.dat"
refuses "in= and family_facts= together" "either in=" atlas-facts -o "$dir/out" in="$dir/bad.dat" family_facts="$dir/f1.dat"
