#!/bin/sh
# make bench-pipeline: the pipeline's cost and incrementality, from a clean
# clone of the committed tree (after make deps; the CVODE build in
# build/sundials is copied in, as make clean would keep it).
#  1. `make -j2 figures report`: its wall time, and the time of its steps
#     by kind (solvers/step.sh's STEP_LOG), with CVODE's share (the
#     certificates' second runs).  Goals: at most 120 s, data/ at most 50 MB.
#  2. The same outputs again from clean, serially: byte-identical.
#  3. Touching one parameter file rebuilds exactly its dependents.
#  4. Commits that change no program's numbers rerun nothing they need
#     not: a README-only commit leaves `make -q figures report` at 0 and
#     nothing to do; a report-script-only commit reruns no program; a
#     comment in solvers/stft.c reruns no galerkin-integrate.
src=$(pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
git clone -q "$src" "$dir/c" && cd "$dir/c" || exit 1
[ -d "$src/build/sundials" ] && mkdir -p build && cp -a "$src/build/sundials" build/
now() { date +%s.%N; }
fail() { echo "bench-pipeline: $1"; tail -5 "$dir/log"; exit 1; }
make -j2 all >"$dir/log" 2>&1 || fail "the build failed"
t0=$(now)
STEP_LOG=$dir/steps make -j2 figures report >"$dir/log" 2>&1 || fail "make -j2 figures report failed"
wall=$(awk -v a="$t0" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }')
data_mb=$(du -sm data | cut -f1)
awk -v wall="$wall" '
    { k = "other"
      if ($1 == "RUN" && $2 ~ /-second\.dat$/) k = "certificates: CVODE runs"
      else if ($1 == "RUN" && $2 ~ /-tight\.dat$/) k = "certificates: tight runs"
      else if ($1 == "RUN" && $2 ~ /reading/) k = "readings: runs"
      else if ($1 == "RUN") k = "cases: runs"
      else if ($1 == "MATCH") k = "matches (sigma-match)"
      else if ($1 == "STFT" || $1 == "ENVEL") k = "spectra and envelopes"
      else if ($1 == "PM1" || $1 == "FEM") k = "sweeps and perturbation histories"
      else if ($1 == "PLOT") k = "figures"
      else if ($1 == "TEXT" || $1 == "HTML") k = "tables and report"
      t[k] += $3; n[k]++; total += $3 }
    END { printf "pipeline: make -j2 figures report: %.1f s wall (goal <= 120 s: %s), %.1f s of steps (%.2f cores busy)\n",
              wall, wall <= 120 ? "met" : "missed", total, total / wall
          for (k in t) printf "pipeline:   %-36s %3d steps %7.1f s  %4.1f%%\n", k, n[k], t[k], 100 * t[k] / total
    }' "$dir/steps"
echo "pipeline: data/ after it: $data_mb MB (goal <= 50 MB: $([ "$data_mb" -le 50 ] && echo met || echo missed))"

sums() { find data figures report -type f \( -name '*.dat' -o -name '*.pdf' \
    -o -name '*.png' -o -name '*.md' -o -name '*.html' \) | sort | xargs md5sum; }
sums > "$dir/sums.j2"
make clean >/dev/null
make -j1 figures report >"$dir/log" 2>&1 || fail "the serial rebuild failed"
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
expected="data/pm1-se-beam.dat figures/fig08-narrow.png figures/fig08.pdf figures/fig08.png figures/fig12-narrow.png figures/fig12.pdf figures/fig12.png report/report.html report/report.md "
if [ "$rebuilt" = "$expected" ]; then
    echo "pipeline: touching params/pm1-se-beam.par rebuilt exactly its dependents: $rebuilt"
else
    echo "pipeline: touching params/pm1-se-beam.par rebuilt: $rebuilt (expected: $expected)"
fi

# Commits on the built tree, as a pull would bring them: what make would
# then do (make -n), counted.
commit() { # file, text to append, message
    echo "$2" >> "$1" && git -c user.name=bench -c user.email=bench@localhost commit -qam "$3"
}
commit README.md "" "bench: README only"
make -q figures report; q=$?
n=$(make -n figures report | grep -c 'solvers/step.sh')
echo "pipeline: a README-only commit: make -q figures report = $q, $n steps to do (goal 0 and 0)"
make -j2 figures report >"$dir/log" 2>&1
commit report/make-report.sh "" "bench: report script only"
n=$(make -n figures report | grep 'solvers/step.sh' | grep -c -e ' bin/' -e '/bin/')
echo "pipeline: a report-script-only commit: $n program runs (goal 0), $(make -n figures report | grep -c 'solvers/step.sh') steps"
make -j2 figures report >"$dir/log" 2>&1
commit solvers/stft.c "/* a comment */" "bench: a comment in stft.c"
n=$(make -n figures report | grep -c 'bin/galerkin-integrate ')
echo "pipeline: a comment-only commit in solvers/stft.c: $n galerkin-integrate runs (goal 0), $(make -n figures report | grep -c 'bin/stft ') stft runs"
