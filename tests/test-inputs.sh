#!/bin/sh
# Every reader against inputs that are not files it may read: a
# directory, a FIFO (which would block), a link to /dev/zero (which never
# ends), a file with a NUL byte, and a sparse file larger than INPUT_MAX
# (solvers/core/textin.h).  Each reader, as each program reaches it (a
# parameter file, a data file read as a table, datum's data file and
# template, an atlas's family file), must exit 2 at once with the path
# and why, within a bound that a blocking or endless read would overrun.
SUITE=inputs
. tests/lib.sh
mkdir "$dir/adir"
mkfifo "$dir/fifo"
ln -s /dev/zero "$dir/zero"
printf 'm = 1\0\nse = 0.5\n' > "$dir/nul"
truncate -s 3G "$dir/big"
# READER: the command line, with X for the input (BEAMCASE: a case's file).
readers='fem-frequencies X
perturb-elliptic X
galerkin-integrate X
stft X
sigma-match X
envelope X
atlas-plan X
atlas-point X
atlas-collect X
stft BEAMCASE in=X column=tip
sigma-match BEAMCASE in=X
envelope BEAMCASE in=X columns=tip
datum X #rtol
datum -t X
atlas-plan ATLAS'
printf 'families = X\nmodels = nm1\nm_list = 0.4\nsigma_min = -0.02\nsigma_max = 0.02\nsigma_points = 2\nse_min = 0.2\nse_max = 0.8\nse_points = 2\nbeat_periods = 6\nt_max = 3000\n' > "$dir/atlas.tmpl"
printf '%s\n' "$readers" | while read -r reader; do
    for kind in adir fifo zero nul big; do
        x=$dir/$kind
        # The NUL file is a parameter file or a table: refused for its byte.
        case $kind in nul) why='binary data|NUL' ;; adir) why='a directory' ;; fifo) why='a FIFO' ;;
                      zero) why='a device' ;; big) why='larger than' ;; esac
        args=$(printf '%s' "$reader" | sed "s|X|$x|g; s|BEAMCASE|$NM1_BEAM|")
        case $reader in *ATLAS) sed "s|X|$x|" "$dir/atlas.tmpl" > "$dir/atlas-$kind.par"
                                args="atlas-plan $dir/atlas-$kind.par -o $dir/plan.dat" ;; esac
        set -- $args
        prog=$1; shift
        timeout 10 "$BIN/$prog" "$@" > "$dir/stdout" 2> "$dir/stderr" < /dev/null
        rc=$?
        if [ $rc -eq 2 ] && grep -Eq -- "$why" "$dir/stderr" && grep -q -- "$x" "$dir/stderr"; then
            pass "$prog ${reader#* }: $kind refused: $(head -c 100 "$dir/stderr")"
        else
            fail "$prog ${reader#* }: $kind: status $rc, stderr: $(head -c 200 "$dir/stderr")"
        fi
        rm -f "$dir/plan.dat"
    done
done
