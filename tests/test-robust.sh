#!/bin/sh
# Interrupted runs leave no partial file; valgrind finds no invalid access
# and no leak in a small run of every program.  (valgrind is skipped in the
# sanitizer build, which checks the same things its own way.)
. tests/lib.sh
long="model=nm modes=8 m=1 se=0.9 s0=0.90001 vt0=0.1 omega=3.5 t_end=1e6 dt_out=0.01 max_rows=1000000000"
# Every signal that ends a process by default and can be caught, sent as
# make or a terminal sends it (to the writer and what it runs): the
# program and the scripts that write through a temporary
# (solvers/temporary.sh) end with status 128 + the signal and leave no file.
printf 'echo $$ > "$1"\necho partial\nexec sleep 30\n' > "$dir/../slow-$$.sh"
signals="HUP:1 INT:2 QUIT:3 USR1:10 USR2:12 PIPE:13 ALRM:14 TERM:15 XCPU:24 XFSZ:25 VTALRM:26 PROF:27"
for s in $signals; do
    name=${s%%:*} n=${s#*:}
    for writer in program script; do
        # (a script started with & ignores INT and QUIT, as POSIX has it for
        # a shell's asynchronous commands, and cannot trap them: make's jobs
        # are not started so)
        case $writer:$name in script:INT|script:QUIT) continue;; esac
        mkdir -p "$dir/w" && rm -rf "$dir/w/"*
        case $writer in
        program) "$BIN/galerkin-integrate" -q -o "$dir/w/out" $long & ;;
        script) sh report/markdown.sh "$dir/w/out" "$dir/../slow-$$.sh" "$dir/child" & ;;
        esac
        pid=$!
        sleep 0.3
        kill -s "$name" "$pid" $(cat "$dir/child" 2>/dev/null)
        rm -f "$dir/child"
        wait $pid
        rc=$?
        left=$(ls "$dir/w")
        if [ $rc -eq $((128 + n)) ] && [ -z "$left" ]; then
            echo "PASS signal $name during a long $writer: status $rc, no file left"
        else
            echo "FAIL signal $name during a long $writer: status $rc (want $((128 + n))), left: $left"
        fi
    done
done
rm -f "$dir/../slow-$$.sh"
# kill -9 runs no handler: what it leaves, the next step of the same
# output removes (solvers/step.sh), and never takes for the result; a
# temporary whose writer lives is kept (another make's, at work).
mkdir -p "$dir/k"
"$BIN/galerkin-integrate" -q -o "$dir/k/x.dat" $long &
pid=$!
sleep 0.5
kill -s KILL "$pid"
wait $pid 2>/dev/null
killed=$(ls "$dir/k" | grep -c '\.tmp\.')
: > "$dir/k/x.dat.tmp.$$" # this shell's: alive
sh solvers/step.sh RUN "$dir/k/x.dat" "$BIN/galerkin-integrate" -q -o "$dir/k/x.dat" \
    model=nm1 m=1 se=0.5 s0=0.50001 vt0=0.1 omega_from=onemode t_end=1 > /dev/null 2>&1
left=$(ls "$dir/k" | grep '\.tmp\.' | grep -v "\.tmp\.$$\$" | paste -sd ' ')
if [ "$killed" -ge 1 ] && [ -z "$left" ] && [ -e "$dir/k/x.dat.tmp.$$" ] && "$BIN/datum" "$dir/k/x.dat" @t_end > /dev/null; then
    echo "PASS after kill -9: the next step removed the $killed temporary left, kept a live writer's, and wrote its own result"
else
    echo "FAIL after kill -9: $killed temporaries left by the kill, still there: '$left'"
fi
rm -f "$dir/k/x.dat.tmp.$$"
case "$BIN" in *sanitize*) exit 0;; esac
command -v valgrind >/dev/null || { echo "FAIL valgrind is not installed (make deps)"; exit 0; }
vg() { # name status program args...: the program must exit with status
    name=$1 status=$2; shift 2
    valgrind -q --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite \
        --log-file="$dir/vg.log" "$@" >/dev/null 2>"$dir/err"
    rc=$?
    if [ $rc -eq "$status" ] && [ ! -s "$dir/vg.log" ]; then
        echo "PASS valgrind: $name (status $rc, nothing reported)"
    else
        echo "FAIL valgrind: $name"; sed 's/^/     /' "$dir/vg.log" | head -20
    fi
}
vg fem-frequencies 0 "$BIN/fem-frequencies" -o "$dir/f.dat" m=1 se=0.37 elements=8
vg "perturb-elliptic summary" 0 "$BIN/perturb-elliptic" -o "$dir/p.dat" m=1 se=0.5 p10=0.03 p20=5e-6 sigma=-0.01
vg "perturb-elliptic history" 0 "$BIN/perturb-elliptic" -o "$dir/h.dat" run=history m=1 se=0.5 s0=0.50001 vt0=0.1 sigma=-0.0002 t_end=1200 dt_out=0.5
vg "perturb-elliptic sweep" 0 "$BIN/perturb-elliptic" -o "$dir/s.dat" run=sweep sweep=se sweep_min=0.1 sweep_max=0.9 sweep_points=9 "m_list=0.5, 1" sigma=-0.01 p10=1e-5 p20=0.05
vg galerkin-integrate 0 "$BIN/galerkin-integrate" -q -o "$dir/g.dat" m=1 se=0.9 s0=0.90001 vt0=0.1 omega_from=fem t_end=2 modes=3
vg "stft spectrogram" 0 "$BIN/stft" -o "$dir/st.dat" in="$dir/h.dat" column=tip mode=spectrogram segment=64 segments=4
vg envelope 0 "$BIN/envelope" -o "$dir/e.dat" in="$dir/h.dat" columns="s1 tip" bins=100
vg sigma-match 0 "$BIN/sigma-match" -o "$dir/m.dat" in="$dir/h.dat" m=1 se=0.5 s0=0.50001 vt0=0.1
vg "an input error" 2 "$BIN/stft" -o "$dir/x.dat" in="$dir/h.dat" column=nosuch
