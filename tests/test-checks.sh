#!/bin/sh
# The checks of the pipeline's outputs can fail: each is fed made-up data
# that it must refuse, beside made-up data that it must pass, so that a
# check that passes anything is caught here.
#   check-published: a "differs" row passes only at its documented
#     difference (half a unit of its last digit), not at any difference
#     outside the tolerance; a "reproduced" row only within its tolerance.
#   check-certificates: the verdict is recomputed from the three runs'
#     periods; a file whose flag says certified where its runs disagree
#     by more than tau_tolerance fails, and so does one with a single
#     certificate run or a tau_measured that is not its periods' mean.
# (tests/test-report-text.sh shows its own filter finding typed numbers.)
SUITE=checks
. tests/lib.sh
verb() { [ "$1" = PASS ] && echo passes || echo fails; }
# published: made-up match files and a table of rows about them.
for v in -0.0100 -0.0130 -0.0101; do
    printf '# made-up sources:0\n# result sigma = %s\nbeat t_start t_end period\n1 0 10 10\n' "$v" > "$dir/sigma$v.dat"
done
row() { # id published tolerance status file kind documented
    printf '%s\tmade up\tsigma\t%s\t4\t%s\t%s\t%s\t#sigma\t-\t%s\t%s\t\t%s\n' "$1" "$2" "$3" "$4" "$5" \
        "$([ "$4" = differs ] && echo 'Ours is {{'"$5"':#sigma}}.')" "$6" "$7"
}
published() { # expect(PASS|FAIL) what ROW-ARGS...
    expect=$1 what=$2; shift 2
    { head -n 1 tests/published.tsv; row "$@"; } > "$dir/published.tsv"
    PUBLISHED=$dir/published.tsv sh tests/check-published.sh > "$dir/out" 2>&1
    got=PASS; grep -q '^FAIL' "$dir/out" && got=FAIL
    [ "$got" = "$expect" ] && pass "check-published $(verb "$expect") $what: $(grep "^$expect" "$dir/out" | tail -n 1 | cut -c1-110)" ||
        fail "check-published gives $got on $what: $(cat "$dir/out")"
}
published PASS "a differing row at its documented difference" \
    r1 -0.0070 0.00005 differs "$dir/sigma-0.0100.dat" unexplained -3.0e-3
published FAIL "a differing row at another difference (any outside the tolerance once passed)" \
    r2 -0.0070 0.00005 differs "$dir/sigma-0.0130.dat" unexplained -3.0e-3
published FAIL "a differing row just outside its documented digit" \
    r3 -0.0070 0.00005 differs "$dir/sigma-0.0101.dat" unexplained -3.0e-3
published FAIL "a differing row with no documented difference" \
    r4 -0.0070 0.00005 differs "$dir/sigma-0.0100.dat" unexplained ""
published FAIL "a differing row that now agrees" \
    r5 -0.0100 0.00005 differs "$dir/sigma-0.0100.dat" unexplained +0.0e-3
published PASS "a reproduced row within its tolerance" \
    r6 -0.0100 0.00005 reproduced "$dir/sigma-0.0100.dat" reproduced ""
published FAIL "a reproduced row outside its tolerance" \
    r7 -0.0101 0.00005 reproduced "$dir/sigma-0.0100.dat" reproduced ""

# certificates: a match file as sigma-match writes one, made up.
match() { # file certified tau_measured run-taus...
    f=$1 flag=$2 tau=$3; shift 3
    {
        echo "# sigma-match sources:0"
        echo "# tau_tolerance = 1e-4  (default)"
        for t; do echo "# certificate run data/runs/x.dat: tau = $t (3 periods), sigma = -0.01"; done
        echo "# result tau_measured = $tau"
        echo "# result certified = $flag"
        echo "beat t_start t_end period"
        echo "1 0 99.99 99.99"; echo "2 99.99 200 100.01"; echo "3 200 300 100"
    } > "$dir/$f"
}
certificates() { # expect(PASS|FAIL) what file
    CERTIFIED=$dir/$3 sh tests/check-certificates.sh > "$dir/out" 2>&1
    got=PASS; grep -q '^FAIL' "$dir/out" && got=FAIL
    [ "$got" = "$1" ] && pass "check-certificates $(verb "$1") $2: $(cut -c1-120 "$dir/out")" ||
        fail "check-certificates gives $got on $2: $(cat "$dir/out")"
}
match good.dat 1 100 100.001 99.999
certificates PASS "runs within tau_tolerance" good.dat
match lie.dat 1 100 100.02 99.999
certificates FAIL "a certified flag where one run is 2e-4 off" lie.dat
match honest.dat 0 100 100.02 99.999
certificates FAIL "an uncertified match" honest.dat
match one.dat 1 100 100.001
certificates FAIL "a single certificate run" one.dat
match mean.dat 1 100.5 100.5 100.5
certificates FAIL "a tau_measured that is not its periods' mean" mean.dat
