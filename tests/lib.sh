# What every shell test shares (. tests/lib.sh): the programs' directory,
# a scratch directory removed at exit, one PASS or FAIL line a check
# (prefixed with SUITE when the test sets it), and the check that a
# program refuses its input.
: "${BIN:=bin}"
dir=$(mktemp -d)
trap '[ -n "${KEEP:-}" ] || rm -rf "$dir"' EXIT
pass() { echo "PASS ${SUITE:+$SUITE: }$*"; }
fail() { echo "FAIL ${SUITE:+$SUITE: }$*"; }
# refuses NAME REGEX PROGRAM ARGS...: PROGRAM exits 2 with a message that
# matches REGEX, and leaves no temporary and no $dir/out behind.
refuses() {
    name=$1 pattern=$2 prog=$3; shift 3
    "$BIN/$prog" "$@" >"$dir/stdout" 2>"$dir/stderr"
    rc=$?
    left=$(find "$dir" \( -name '*.tmp.*' -o -name out \) | head -3)
    if [ "$rc" -eq 2 ] && grep -Eq -- "$pattern" "$dir/stderr" && [ -z "$left" ]; then
        pass "$name"
    else
        fail "$name: status $rc, files left: '$left', stderr: $(cat "$dir/stderr")"
    fi
}
# a_case KEY=VALUE...: the parameter file of the first case of the
# registry (params/cases/) whose file gives each KEY that VALUE, for a test
# that needs a case of a kind (one-mode and beam-started, say), not a name.
a_case() {
    for f in params/cases/*.par; do
        ok=1
        for kv; do
            grep -Eq "^${kv%%=*} *= *${kv#*=} *(#.*)?$" "$f" || { ok=; break; }
        done
        [ -n "$ok" ] && { echo "$f"; return; }
    done
    echo "tests/lib.sh: no case of params/cases/ gives $*" >&2
    echo "params/cases/no-case-gives-$(echo "$*" | tr ' =' '_-').par"
}
# The kinds of case the tests use: one mode (eq. 9) or four (eqs. 3-4),
# the energy started in the beam or in the mass.
NM1_BEAM=$(a_case model=nm1 vt0=0.1)
NM1_MASS=$(a_case model=nm1 vt0=0.00001)
NM4_BEAM=$(a_case model=nm modes=4 vt0=0.1)
NM4_MASS=$(a_case model=nm modes=4 vt0=0.00001)
# clean_tree DEST: a new user's tree in DEST: a clone of the committed
# HEAD, or with WORKTREE=1 the work tree's files (those git tracks and the
# untracked ones it does not ignore, as they are now, with their times).
# It shares one thing with this tree: the CVODE build (build/sundials,
# solvers/sundials.sh), copied in where it exists, since it takes about
# twenty seconds, nothing changes it and check-fresh builds it from
# nothing.
# user_make ARG...: make as a user runs it at the top level, with its own
# jobs and progress, not as a sub-make of the make that runs the tests
# (as solvers/build.mk's as_top_level).
user_make() { env -u MAKEFLAGS -u MAKELEVEL -u PROGRESS_FILE -u PROGRESS_TOTAL -u TOP_MAKELEVEL make "$@"; }
clean_tree() {
    if [ "${WORKTREE:-}" = 1 ]; then
        mkdir -p "$1" && git ls-files -z --cached --others --exclude-standard |
            xargs -0 cp -p --parents -t "$1"
    else
        git clone -q . "$1"
    fi || return
    if [ -f build/sundials/debian-version ]; then
        mkdir -p "$1/build" && cp -a build/sundials "$1/build/" && touch "$1/build/sundials/debian-version"
    fi
}
