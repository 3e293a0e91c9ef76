#!/bin/sh
# Reruns give byte-identical outputs: every program twice on the same
# input, and a figure drawn twice (PDF and PNG).  Names the output that
# changed when one does.
. tests/lib.sh
twice() { # name command... (the command writes to $out)
    name=$1; shift
    for k in 1 2; do
        out="$dir/$name.$k"
        eval "$@" 2>/dev/null || { echo "FAIL $name: the command failed"; return; }
    done
    if cmp -s "$dir/$name.1" "$dir/$name.2"; then
        echo "PASS $name: two runs, identical bytes"
    else
        echo "FAIL $name: the output changed between two runs:"; cmp "$dir/$name.1" "$dir/$name.2"
    fi
}
twice fem-frequencies '"$BIN/fem-frequencies" -o "$out" params/table3-se0.5.par'
twice perturb-sweep '"$BIN/perturb-elliptic" -o "$out" params/pm1-sigma-mass.par sweep_points=41'
twice perturb-history '"$BIN/perturb-elliptic" -o "$out" "$NM1_MASS" t_end=500'
twice galerkin-integrate '"$BIN/galerkin-integrate" -q -o "$out" "$NM4_BEAM" t_end=50'
# The pipeline's histories keep only some columns: the same column line
# and numbers as the full history's, in the order named.
"$BIN/galerkin-integrate" -q -o "$dir/all.dat" "$NM4_BEAM" t_end=50
"$BIN/galerkin-integrate" -q -o "$dir/some.dat" "$NM4_BEAM" t_end=50 "columns=tip s"
awk '!/^#/ { print $1, $12, $2 }' "$dir/all.dat" > "$dir/picked.rows"
grep -v '^#' "$dir/some.dat" > "$dir/some.rows"
if cmp -s "$dir/picked.rows" "$dir/some.rows"; then
    echo "PASS galerkin-integrate columns='tip s': t, tip and s of the full history, digit for digit"
else
    echo "FAIL galerkin-integrate columns='tip s' differs from the full history's columns"
fi
# The largest model has 2 x 40 + 5 columns, every one named.
"$BIN/galerkin-integrate" -q -o "$dir/forty.dat" "$NM4_BEAM" modes=40 t_end=0.1 dt_out=0.05
if [ "$(grep -v '^#' "$dir/forty.dat" | awk 'NR == 1 { print NF, $2, $83, $84, $85 }')" = "85 s alphadot40 tip energy" ]; then
    echo "PASS galerkin-integrate modes=40: all 85 columns named"
else
    echo "FAIL galerkin-integrate modes=40: $(grep -v '^#' "$dir/forty.dat" | head -1)"
fi
"$BIN/perturb-elliptic" -o "$dir/h.dat" "$NM1_BEAM"
twice stft '"$BIN/stft" -o "$out" in="$dir/h.dat" mode=spectrogram'
twice envelope '"$BIN/envelope" -o "$out" in="$dir/h.dat" columns="s1 tip"'
twice sigma-match '"$BIN/sigma-match" -o "$out" "$NM1_BEAM" in="$dir/h.dat"'
for term in pdf png; do
    twice "figure-1-$term" 'SOURCE_DATE_EPOCH=0 gnuplot -e "terminal='"'$term'"'; output='"'"'$out'"'"'" figures/fig01.gp && { [ '"$term"' = png ] || sh figures/pin-pdf-date.sh "$out"; }'
done
