#!/bin/sh
# Wall time of each stage of `make -j2 figures report` from a clean clone
# of the committed tree (after make deps), on this machine, and each
# stage's share of the total, and the size of data/.  The goals (issue 11):
# the whole pipeline in at most 60 s, data/ at most 50 MB.  Then the same
# outputs are rebuilt serially from clean and compared byte for byte with
# the -j2 ones.
src=$(pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
git clone -q "$src" "$dir/c" && cd "$dir/c" || exit 1
now() { date +%s.%N; }
: > "$dir/times"
stage() { # name make-targets...
    name=$1; shift
    t0=$(now)
    make -j2 "$@" >"$dir/log" 2>&1 || { echo "bench-pipeline: stage '$name' failed:"; tail -5 "$dir/log"; exit 1; }
    awk -v n="$name" -v a="$t0" -v b="$(now)" 'BEGIN { printf "%s %.1f\n", n, b - a }' >> "$dir/times"
}
stage build all
stage sweeps $(ls params/pm1-*.par | sed 's|params/\(.*\)\.par|data/\1.dat|') data/table3-se0.9.dat data/table3-se0.5.dat
stage integrations $(for c in fig02-03 fig04-05 fig14-15 fig16-17; do echo data/$c-numerical.dat; done)
stage matches-and-spectra histories
stage readings readings
stage figures figures
stage report report
data_mb=$(du -sm data | cut -f1)
# Reproducibility: the same outputs again from clean, serially this time,
# must be byte-identical to the -j2 ones.
sums() { find data figures report -type f \( -name '*.dat' -o -name '*.pdf' \
    -o -name '*.png' -o -name '*.md' -o -name '*.html' \) | sort | xargs md5sum; }
sums > "$dir/sums.j2"
make clean >/dev/null && make figures report >"$dir/log" 2>&1 || { echo "bench-pipeline: serial rebuild failed"; exit 1; }
sums > "$dir/sums.serial"
if cmp -s "$dir/sums.j2" "$dir/sums.serial"; then
    echo "pipeline: $(wc -l < "$dir/sums.j2") outputs byte-identical between make -j2 and a serial clean rebuild"
else
    echo "pipeline: outputs that differ between make -j2 and a serial clean rebuild:"
    diff "$dir/sums.j2" "$dir/sums.serial" | awk '/^[<>]/ { print "  " $3 }' | sort -u
fi
# The dependency graph: touching one parameter file rebuilds exactly the
# outputs that depend on it.
touch "$dir/marker"
sleep 1
touch params/pm1-se-beam.par
make -j2 figures report >"$dir/log" 2>&1
rebuilt=$(find data figures report -type f -newer "$dir/marker" | sort | tr '\n' ' ')
expected="data/pm1-se-beam.dat figures/fig08.pdf figures/fig08.png figures/fig12.pdf figures/fig12.png report/report.html report/report.md "
if [ "$rebuilt" = "$expected" ]; then
    echo "pipeline: touching params/pm1-se-beam.par rebuilt exactly its dependents: $rebuilt"
else
    echo "pipeline: touching params/pm1-se-beam.par rebuilt: $rebuilt (expected: $expected)"
fi
awk '{ t[NR] = $2; n[NR] = $1; s += $2 } END {
    for (i = 1; i <= NR; i++) { printf "pipeline: %-20s %6.1f s  %4.0f%%\n", n[i], t[i], 100 * t[i] / s; if (t[i] > t[m]) m = i }
    printf "pipeline: total %.1f s (goal <= 60 s: %s); the largest stage is %s\n", s, s <= 60 ? "met" : "missed", n[m] }' "$dir/times"
echo "pipeline: data/ after it: $data_mb MB (goal <= 50 MB: $([ "$data_mb" -le 50 ] && echo met || echo missed))"
