# A file's temporary of this process's own, for the scripts that write
# through one and rename it into place (`. solvers/temporary.sh`, then
# `temporary OUTPUT`): $tmp, OUTPUT.tmp.PID, removed when the script exits
# and on every signal that ends it (its status then 128 + the signal's
# number), so that no failed or interrupted step leaves one; what kill -9
# leaves, the next step of the same output removes (solvers/step.sh).
temporary() {
    tmp=$1.tmp.$$
    trap 'rm -f "$tmp"' EXIT
    trap 'exit 129' HUP; trap 'exit 130' INT; trap 'exit 131' QUIT; trap 'exit 141' PIPE
    trap 'exit 142' ALRM; trap 'exit 143' TERM; trap 'exit 138' USR1; trap 'exit 140' USR2
    trap 'exit 152' XCPU; trap 'exit 153' XFSZ; trap 'exit 154' VTALRM; trap 'exit 155' PROF
}
