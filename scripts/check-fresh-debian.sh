#!/usr/bin/env bash
# The README's two commands on a fresh, minimal Debian 12, as a new user would run them:
# a minbase root made by debootstrap, a fresh clone of this repository's committed HEAD in it,
# then ./scripts/run-default.sh and ./scripts/run-tests.sh in that order, each timed.
#
#   sudo ./scripts/check-fresh-debian.sh [--dir DIR] [--keep]
#
# Needs root (debootstrap, chroot, mounts) and the Debian mirror; installs debootstrap if it
# is missing. DIR (default /var/tmp/activesurf-fresh-debian) gets the root and the logs;
# the root is removed at the end unless --keep. Mirror: ACTIVESURF_DEBIAN_MIRROR (default
# http://deb.debian.org/debian). Takes 20-40 minutes on 2 cores: a developer's check before
# a release or a change of dependencies, not part of CI (which runs the test command only).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
dir=/var/tmp/activesurf-fresh-debian
keep=0
while (($#)); do
  case "$1" in
    --dir) dir="$2"; shift 2 ;;
    --keep) keep=1; shift ;;
    -h|--help) sed -n '2,12p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "check-fresh-debian: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[[ $(id -u) -eq 0 ]] || { echo "check-fresh-debian: needs root (debootstrap, chroot, mounts)" >&2; exit 2; }
mirror="${ACTIVESURF_DEBIAN_MIRROR:-http://deb.debian.org/debian}"
root="$dir/root"
logs="$dir/logs"
[[ -e "$root" ]] && { echo "check-fresh-debian: $root exists; remove it first" >&2; exit 2; }
mkdir -p "$logs"

mounted=()
cleanup() {
  for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do umount -l "${mounted[i]}" 2>/dev/null || true; done
  ((keep == 0)) && [[ -d "$root" ]] || return 0
  # Never remove through a mount that is still there (the host's /dev, /proc, /sys).
  if grep -q " $root/" /proc/mounts; then
    echo "check-fresh-debian: something is still mounted under $root; not removing it" >&2
  else
    rm -rf --one-file-system "$root"
  fi
}
trap cleanup EXIT

seconds() { date +%s; }
step() {  # step NAME COMMAND...: runs, logs to $logs/NAME.log, prints the time and the result
  local name="$1"; shift
  local t0 rc=0
  t0=$(seconds)
  "$@" >"$logs/$name.log" 2>&1 || rc=$?
  printf '%-16s %5d s  exit %d  (log: %s)\n' "$name" $(($(seconds) - t0)) "$rc" "$logs/$name.log"
  return "$rc"
}

command -v debootstrap >/dev/null || { apt-get update -qq && apt-get install -y -qq debootstrap >/dev/null; }
step debootstrap debootstrap --variant=minbase bookworm "$root" "$mirror"
# A fresh install also has the updates and security suites.
cat >"$root/etc/apt/sources.list" <<EOF
deb $mirror bookworm main
deb $mirror bookworm-updates main
deb ${mirror%/debian}/debian-security bookworm-security main
EOF
cp /etc/resolv.conf "$root/etc/resolv.conf"
for m in proc sys dev dev/pts; do
  case "$m" in
    proc) mount -t proc proc "$root/proc" ;;
    sys) mount -t sysfs sys "$root/sys" ;;
    *) mount --bind "/$m" "$root/$m" ;;
  esac
  mounted+=("$root/$m")
done
# Open MPI's shared-memory transport needs a /dev/shm of its own.
mkdir -p "$root/dev/shm" && mount -t tmpfs tmpfs "$root/dev/shm" && mounted+=("$root/dev/shm")

git clone -q "$here" "$root/root/activesurf"
echo "commit $(git -C "$root/root/activesurf" rev-parse --short HEAD) on a minbase Debian $(cat "$root/etc/debian_version")"
in_root() { chroot "$root" /usr/bin/env -i HOME=/root TERM=dumb PATH=/usr/sbin:/usr/bin:/sbin:/bin \
              /bin/bash -c "cd /root/activesurf && $1"; }
status=0
step run-default in_root ./scripts/run-default.sh || status=1
step run-tests in_root ./scripts/run-tests.sh || status=1
tail -n 3 "$logs/run-tests.log"
in_root "build/drivers/activesurf-run --version" | tail -n 1
exit "$status"
