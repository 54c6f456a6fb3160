#!/usr/bin/env bash
# The fresh-machine check: run a command in a clean clone of this repository inside a pristine
# Debian 12 (minbase) root, so a package that only this machine has installed by hand cannot make
# CI green (it did once: ./run.sh failed on a fresh Debian 12 while CI passed).
#
#   .ci/fresh-root.sh 'COMMAND' [LOG]
#
# - The root is made by mmdebstrap from this machine's own apt sources, once, and cached as a
#   tarball in $TAMARIN_FRESH_CACHE (default /var/cache/tamarin-fresh-root); every run unpacks a
#   new copy, so nothing installed in an earlier run leaks into the next.
# - The clone is of the committed HEAD (git clone of this repository): uncommitted files and ignored
#   build folders never reach it. ../shared, when present, is copied beside it, as CI lays it.
# - /proc, /sys, /dev and /dev/pts are bound, /tmp is a tmpfs; all are unmounted (and checked
#   unmounted) before the copy is deleted, whatever the command did.
# Needs root (chroot, mount). Exit code: the command's, or 3 when the root cannot be made.
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
cmd=${1:?usage: fresh-root.sh COMMAND [LOG]}
log=${2:-/dev/stdout}
cache=${TAMARIN_FRESH_CACHE:-/var/cache/tamarin-fresh-root}
tarball=$cache/bookworm-minbase.tar
[ "$(id -u)" -eq 0 ] || { echo "fresh-root: needs root (chroot and mount)" >&2; exit 3; }
mkdir -p "$cache"

# The archive this machine uses; the same mirror serves the pristine root.
mirror() {
  local uri=""
  if [ -r /etc/apt/sources.list.d/debian.sources ]; then
    uri=$(awk '/^URIs:/ {print $2; exit}' /etc/apt/sources.list.d/debian.sources)
  fi
  if [ -z "$uri" ] && [ -r /etc/apt/sources.list ]; then
    uri=$(awk '$1 == "deb" {print $2; exit}' /etc/apt/sources.list)
  fi
  echo "${uri:-http://deb.debian.org/debian}"
}

if [ ! -s "$tarball" ]; then
  command -v mmdebstrap >/dev/null || {
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends mmdebstrap >/dev/null
  }
  m=$(mirror)
  echo "fresh-root: making a pristine Debian 12 root from $m (cached in $cache)" >&2
  rm -f "$tarball.new"
  # Written to a temporary name and renamed, so an interrupted run never leaves a half cache.
  if ! mmdebstrap --variant=minbase --format=tar bookworm "$tarball.new" \
      "deb $m bookworm main" "deb $m bookworm-updates main" >"$cache/mmdebstrap.log" 2>&1; then
    echo "fresh-root: mmdebstrap failed; see $cache/mmdebstrap.log" >&2
    rm -f "$tarball.new"
    exit 3
  fi
  mv "$tarball.new" "$tarball"
fi

root=$(mktemp -d "$cache/run.XXXXXX")
mounted=()
unmount_all() {
  local i
  for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do
    umount "${mounted[i]}" 2>/dev/null || umount -l "${mounted[i]}" 2>/dev/null || true
  done
  mounted=()
  # Deleting while anything is still bound inside would delete the host's /dev or /sys.
  if grep -q " $root/" /proc/mounts; then
    echo "fresh-root: something is still mounted under $root; left in place" >&2
  elif [ -z "${TAMARIN_FRESH_KEEP:-}" ]; then
    rm -rf "$root"
  else
    echo "fresh-root: kept $root" >&2
  fi
}
trap unmount_all EXIT

tar -C "$root" -xf "$tarball"
cp /etc/resolv.conf "$root/etc/resolv.conf"
git clone -q "$repo" "$root/root/tamarin"
if [ -d "$repo/../shared" ]; then cp -r "$repo/../shared" "$root/root/shared"; fi
for d in proc sys dev dev/pts; do
  mount --bind "/$d" "$root/$d"
  mounted+=("$root/$d")
done
mount -t tmpfs tmpfs "$root/tmp"
mounted+=("$root/tmp")

set +e
chroot "$root" /usr/bin/env -i HOME=/root PATH=/usr/sbin:/usr/bin:/sbin:/bin TERM=dumb LANG=C.UTF-8 \
  ${CI:+CI=$CI} bash -c "cd /root/tamarin && $cmd" >"$log" 2>&1
rc=$?
set -e
exit $rc
