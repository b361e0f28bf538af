#!/usr/bin/env bash
# Run a command inside a Debian 12 chroot that has LIGGGHTS 3.8 (and its Open MPI), so that LIGGGHTS
# can run beside cgcm on a host where Debian's `liggghts` package cannot be installed: there it
# removes libvtk9-dev (a package conflict), which cgcm needs to configure.
#
#   bench/liggghts/chroot.sh [-C ROOT] [-b DIR]... [--] CMD [ARG...]
#   e.g. cd /tmp/w && bench/liggghts/chroot.sh -b "$PWD" -- mpirun --allow-run-as-root -np 2 liggghts -in gas.in
#
#   -C ROOT  the chroot (default $LIGGGHTS_CHROOT, else /tmp/cgcm-liggghts-root). Build it once, as
#            root (about 5 minutes), with the project's fresh-machine tool:
#              FRESH_ROOT=/tmp/cgcm-liggghts-root FRESH_EXTRA_PKGS="liggghts" ../shared/tools/fresh-machine/fresh-chroot.sh
#   -b DIR   a host folder bound read-write at the same path inside the chroot, for input and
#            output (repeatable; default: the current folder). CMD runs in the current folder
#            when it is one of them (or below one), else in /.
#
# Inside: a fresh /proc (the run has its own pid namespace), /sys (hwloc reads the topology
# there for Open MPI's --bind-to core), /dev with /dev/shm (Open MPI's shared-memory transport),
# and a private tmpfs on /tmp (Open MPI's session folder). Everything runs in a private mount and
# pid namespace (unshare): the mounts and any leftover process (orted, ranks) end with the run,
# also when this script is killed, so there is nothing to unmount by hand. The environment is
# clean (PATH, HOME, LANG) plus every OMPI_* variable of the caller. Exit code: CMD's; 125 when the
# chroot is missing or the set-up failed. Needs root (chroot, mount).
set -uo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=${LIGGGHTS_CHROOT:-/tmp/cgcm-liggghts-root}
binds=()
while [ $# -gt 0 ]; do
  case $1 in
    -C) [ $# -ge 2 ] || { echo "chroot.sh: -C needs a folder" >&2; exit 125; }; root=$2; shift 2 ;;
    -b) [ $# -ge 2 ] || { echo "chroot.sh: -b needs a folder" >&2; exit 125; }; binds+=("$2"); shift 2 ;;
    -h|--help) sed -n '2,22p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    --) shift; break ;;
    *) break ;;
  esac
done
[ $# -ge 1 ] || { echo "usage: $0 [-C ROOT] [-b DIR]... [--] CMD [ARG...]  (-h for help)" >&2; exit 125; }
tool=$(cd "$here/../../../shared/tools/fresh-machine" 2>/dev/null && pwd)/fresh-chroot.sh ||
  tool="../shared/tools/fresh-machine/fresh-chroot.sh (the project's shared folder)"
build_hint="build it (as root, about 5 minutes) with:
  FRESH_ROOT=$root FRESH_EXTRA_PKGS=\"liggghts\" $tool"
if [ ! -d "$root" ]; then
  echo "chroot.sh: FAILED: no LIGGGHTS chroot at $root; $build_hint" >&2; exit 125
fi
if [ ! -x "$root/usr/bin/liggghts" ] || [ ! -x "$root/usr/bin/mpirun" ]; then
  echo "chroot.sh: FAILED: the chroot at $root has no liggghts or mpirun (usr/bin); $build_hint" >&2; exit 125
fi
[ "$(id -u)" = 0 ] || { echo "chroot.sh: FAILED: needs root (chroot and mount)" >&2; exit 125; }
root=$(cd "$root" && pwd)
[ ${#binds[@]} -gt 0 ] || binds=("$PWD")
abs=()
for d in "${binds[@]}"; do
  a=$(cd "$d" 2>/dev/null && pwd -P) || { echo "chroot.sh: FAILED: -b $d is no folder" >&2; exit 125; }
  case $a in /|/proc|/proc/*|/sys|/sys/*|/dev|/dev/*) echo "chroot.sh: FAILED: will not bind $a" >&2; exit 125 ;; esac
  abs+=("$a")
done
cwd=/
here_now=$(pwd -P)
for a in "${abs[@]}"; do case $here_now/ in "$a"/*) cwd=$here_now ;; esac; done
envs=(HOME=/root LANG=C.UTF-8 PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin)
while IFS= read -r v; do envs+=("$v"); done < <(env | grep -E '^OMPI_[A-Za-z0-9_]*=' || true)

# fresh-chroot.sh takes this lock exclusively while it rebuilds ROOT; hold it shared while we run.
{ exec 9>"$root.lock" && flock -s 9; } 2>/dev/null || true

inner='
r=$1 cwd=$2 nb=$3; shift 3
fail() { echo "chroot.sh: FAILED: $*" >&2; exit 125; }
mount -t proc proc "$r/proc" || fail "mount /proc"
mount --rbind /sys "$r/sys" || fail "bind /sys"
mount --rbind /dev "$r/dev" || fail "bind /dev"
mountpoint -q "$r/dev/shm" || { mkdir -p "$r/dev/shm" && mount --bind /dev/shm "$r/dev/shm"; } || fail "bind /dev/shm"
mount -t tmpfs -o mode=1777 tmpfs "$r/tmp" || fail "tmpfs /tmp"
for ((k = 0; k < nb; ++k)); do
  mkdir -p "$r$1" && mount --bind "$1" "$r$1" || fail "bind $1"; shift
done
ne=$1; shift
e=("${@:1:ne}"); shift "$ne"
exec chroot "$r" /usr/bin/env -i "${e[@]}" /bin/sh -c "cd \"\$0\" && exec \"\$@\"" "$cwd" "$@"
'
unshare --mount --pid --fork --kill-child --propagation private -- /bin/bash -c "$inner" inner \
  "$root" "$cwd" "${#abs[@]}" "${abs[@]}" "${#envs[@]}" "${envs[@]}" "$@" <&0 9>&- &
pid=$!
# unshare ignores TERM while it waits; KILL makes the kernel end its whole pid namespace
trap 'kill -KILL "$pid" 2>/dev/null; wait "$pid" 2>/dev/null; exit 130' INT TERM HUP
wait "$pid"
