#!/bin/sh
# make check-fresh: the README's quick start on a machine that has never
# seen the project, as Debian's piuparts and autopkgtest try a package.
#
# Builds a minimal Debian root (debootstrap --variant=minbase of the
# running suite, from the system's own Debian mirror, with make, git,
# ca-certificates and sudo added), clones the committed HEAD into it, and
# runs there, inside chroot (proc, sys and dev mounted, resolv.conf,
# hosts and hostname copied), the two commands of the README's "Quick start" block, in
# order, each exactly as the README prints it.  Prints each command's exit
# status and time; the logs stay under build/fresh/ (debootstrap.log,
# command-1.log, command-2.log).  The mounts are undone and the root
# removed on every exit path; FRESH_KEEP=1 keeps the root for a look.
#
# It downloads and installs several hundred packages: not part of make
# check.  Run it before any change to the dependencies, the quick start or
# CI.  It needs root, debootstrap (make check-fresh installs it) and the
# network to the Debian mirror.
set -eu
top=$(git rev-parse --show-toplevel)
cd "$top"
out=$top/build/fresh
[ "$(id -u)" = 0 ] || { echo "check-fresh: debootstrap and chroot need root" >&2; exit 2; }
command -v debootstrap >/dev/null || PATH=$PATH:/usr/sbin
command -v debootstrap >/dev/null || { echo "check-fresh: debootstrap is not installed" >&2; exit 2; }

# The quick start's commands: the indented lines of the README's block.
readme_commands() {
    awk '/^## Quick start/ { on = 1; next } on && /^## / { exit }
         on && /^    [^ ]/ { sub(/^    /, ""); print }' README.md
}
[ "$(readme_commands | wc -l)" -eq 2 ] ||
    { echo "check-fresh: README.md's Quick start does not hold exactly two commands" >&2; exit 2; }

# The running suite and the system's Debian mirror (deb822 or one-line).
suite=$(. /etc/os-release && echo "$VERSION_CODENAME")
mirror=$(
    { cat /etc/apt/sources.list.d/*.sources 2>/dev/null; } | awk 'BEGIN { RS = ""; FS = "\n" }
        /(^|\n)Types:[^\n]*deb/ && /(^|\n)URIs:[^\n]*\/debian\/?(\n|$)/ {
            for (i = 1; i <= NF; i++) if ($i ~ /^URIs:/) { split($i, u, " "); print u[2]; exit } }'
    if [ -f /etc/apt/sources.list ]; then
        awk '$1 == "deb" && $0 !~ /security/ { print ($2 ~ /^\[/ ? $3 : $2); exit }' /etc/apt/sources.list
    fi
)
mirror=$(printf '%s\n' "$mirror" | sed -n 1p)
[ -n "$suite" ] && [ -n "$mirror" ] ||
    { echo "check-fresh: no Debian suite or mirror found in /etc/os-release and /etc/apt" >&2; exit 2; }

rm -rf "$out"
mkdir -p "$out"
# Outside the work tree: nothing that walks or cleans it (make clean,
# grep -r) may reach the root's bind mounts of /dev, /proc and /sys.
root=$(mktemp -d "${TMPDIR:-/var/tmp}/check-fresh-root.XXXXXX")
# The root's / as on any machine: mktemp's 0700 would keep every user but
# root (munge's, apt's) out of the whole tree.
chmod 755 "$root"
mounted=
cleanup() {
    status=$?
    for m in $mounted; do umount -R -l "$m" 2>/dev/null || true; done
    if [ "${FRESH_KEEP:-}" = 1 ]; then echo "check-fresh: the root is kept in $root"
    else rm -rf --one-file-system "$root"; fi
    exit $status
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM
trap 'exit 129' HUP

# $1 seconds since $2 (date +%s.%N), as "12.3 s".
elapsed() { awk -v a="$1" -v b="$(date +%s.%N)" 'BEGIN { printf "%.0f s", b - a }'; }

echo "check-fresh: debootstrap $suite from $mirror (log: build/fresh/debootstrap.log)"
start=$(date +%s.%N)
debootstrap --variant=minbase --include=make,git,ca-certificates,sudo "$suite" "$root" "$mirror" \
    > "$out/debootstrap.log" 2>&1 || { echo "check-fresh: debootstrap failed:" >&2; tail -n 5 "$out/debootstrap.log" >&2; exit 1; }
echo "check-fresh: the root in $(elapsed "$start")"

# The committed HEAD, as a new user's clone (no build/, no outputs).
git clone -q --no-local "$top" "$root/root/repo"
git -C "$root/root/repo" checkout -q "$(git rev-parse HEAD)"
# The machine's own names, as a machine has them (debootstrap writes none).
for f in resolv.conf hosts hostname; do cp "/etc/$f" "$root/etc/$f"; done
# /proc of its own; /sys and /dev as the machine has them, with what is
# mounted below them (/sys/fs/cgroup, which slurmd needs; /dev/pts and
# /dev/shm, which chromium needs), as slaves, so that unmounting them
# here never reaches the machine's.
mount -t proc proc "$root/proc" && mounted="$root/proc"
for m in sys dev; do
    mount --rbind "/$m" "$root/$m" && mount --make-rslave "$root/$m" && mounted="$root/$m $mounted"
done

status=0 k=0
readme_commands > "$out/commands"
while IFS= read -r command; do
    k=$((k + 1))
    echo "check-fresh: command $k: $command (log: build/fresh/command-$k.log)"
    start=$(date +%s.%N)
    rc=0
    chroot "$root" /usr/bin/env -i HOME=/root LANG=C.UTF-8 TERM=dumb \
        PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
        sh -c "cd /root/repo && $command" > "$out/command-$k.log" 2>&1 < /dev/null || rc=$?
    echo "check-fresh: command $k exited $rc after $(elapsed "$start")"
    if [ $rc -ne 0 ]; then
        tail -n 15 "$out/command-$k.log"
        status=1
        break
    fi
done < "$out/commands"
[ $status -eq 0 ] && echo "check-fresh: both commands of the README succeeded on a fresh $suite root" ||
    echo "check-fresh: FAILED"
exit $status
