#!/usr/bin/env bash
# Builds and tests the current HEAD against Debian 12's own VTK 9.1 (libvtk9-dev), which cannot
# be installed beside the ParaView SDK, in a debootstrap root of its own. Run as root on Debian 12.
#
#   scripts/check-vtk91.sh [--root DIR] [--mirror URL] [--jobs N]
#
#   --root DIR    the bookworm root (default /var/tmp/confocaldvr-vtk91); made by debootstrap
#                 (--variant=minbase) if absent, reused otherwise
#   --mirror URL  Debian mirror for debootstrap (default http://deb.debian.org/debian)
#   --jobs N      build and test jobs (default: the number of cores)
#
# Installs debootstrap on the host if it is missing (nothing else on the host changes), mounts
# /proc, /sys, /dev, /dev/pts and /dev/shm in the root (unmounted on exit), copies a clean clone of
# HEAD to DIR/src/ConfocalDVR (uncommitted changes are not checked), runs
# `scripts/setup-debian.sh --vtk91` there, then configures the release preset with warnings as
# errors, checks that CMake found VTK 9.1 and no ParaView, builds and runs ctest. Exits non-zero
# on any failure.
set -euo pipefail

root=/var/tmp/confocaldvr-vtk91
mirror=http://deb.debian.org/debian
jobs=$(nproc)
usage() { sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//'; }
while [ $# -gt 0 ]; do
  case "$1" in
    --root) root="${2:?--root needs a directory}"; shift 2 ;;
    --mirror) mirror="${2:?--mirror needs a URL}"; shift 2 ;;
    --jobs) jobs="${2:?--jobs needs a number}"; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "check-vtk91.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done

say() { echo "check-vtk91: $*"; }
die() { echo "check-vtk91: error: $*" >&2; exit 1; }
run() { echo "+ $*"; "$@"; }
elapsed() { printf '%d min %02d s' $(($1 / 60)) $(($1 % 60)); }
# True if something is mounted on or below $1.
mounted_below() {
  awk -v p="$1" '$2 == p || index($2, p "/") == 1 { f = 1 } END { exit !f }' /proc/mounts
}

[ "$(id -u)" -eq 0 ] || die "run as root (debootstrap, mount and chroot need it)"
[[ "$jobs" =~ ^[1-9][0-9]*$ ]] || die "--jobs must be a positive number, not '$jobs'"
case "$root" in /*) ;; *) root="$PWD/$root" ;; esac
root="${root%/}"
[ -n "$root" ] || die "--root must not be /"

repo=$(git -C "$(dirname "$0")/.." rev-parse --show-toplevel)
head=$(git -C "$repo" rev-parse HEAD)
say "checking $(git -C "$repo" log -1 --format='%h %s' "$head")"
if [ -n "$(git -C "$repo" status --porcelain --untracked-files=no)" ]; then
  say "note: $repo has uncommitted changes; they are not part of the check"
fi

# A directory this script did not make is never touched (not even by a lock file beside it).
marker="$root/.confocaldvr-vtk91-root"
if [ ! -e "$marker" ] && [ -e "$root" ] && [ -n "$(ls -A "$root")" ]; then
  die "$root exists but was not made by this script (no $marker):" \
    "remove it or pass another --root"
fi
# One check per root at a time.
mkdir -p "$(dirname "$root")"
exec 9>"$root.lock"
flock -n 9 || die "another check-vtk91.sh is using $root ($root.lock)"

# On exit, whatever happened: undo our mounts (in reverse order), say if the check failed.
mounts=()
cleanup() {
  local status=$? i _
  for ((i = ${#mounts[@]} - 1; i >= 0; i--)); do
    echo "+ umount ${mounts[i]}"
    # After an interrupt, compilers may still be exiting: give them a few seconds.
    for _ in 1 2 3 4 5 6; do
      umount "${mounts[i]}" 2>/dev/null && continue 2
      sleep 1
    done
    echo "check-vtk91: ${mounts[i]} still busy, detaching it (umount -l)" >&2
    umount -l "${mounts[i]}" || true
  done
  if [ "$status" -ne 0 ]; then echo "check-vtk91: FAILED (exit status $status)" >&2; fi
  exit "$status"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

start=$SECONDS

# 1. The root: made once, reused after. debootstrap writes to DIR.partial, renamed when complete,
# so an interrupted run leaves nothing that looks finished.
if [ -e "$marker" ]; then
  say "reusing the bookworm root $root"
else
  if ! command -v debootstrap >/dev/null 2>&1; then
    say "installing debootstrap on the host"
    export DEBIAN_FRONTEND=noninteractive
    run apt-get update -q
    run apt-get install -y -q --no-install-recommends debootstrap
  fi
  [ -r /usr/share/keyrings/debian-archive-keyring.gpg ] ||
    die "debootstrap needs /usr/share/keyrings/debian-archive-keyring.gpg (debian-archive-keyring)"
  partial="$root.partial"
  if [ -e "$partial" ]; then
    mounted_below "$partial" && die "something is still mounted below $partial: unmount it first"
    say "removing the unfinished root $partial"
    rm -rf --one-file-system "$partial"
  fi
  say "creating a Debian 12 root in $root (debootstrap, a few minutes)"
  t=$SECONDS
  run debootstrap --variant=minbase bookworm "$partial" "$mirror"
  # The updates and security suites, as on an installed Debian 12.
  cat >"$partial/etc/apt/sources.list" <<EOF
deb $mirror bookworm main
deb $mirror bookworm-updates main
deb http://deb.debian.org/debian-security bookworm-security main
EOF
  touch "$partial/.confocaldvr-vtk91-root"
  mounted_below "$partial" && die "debootstrap left something mounted below $partial"
  rmdir "$root" 2>/dev/null || true
  run mv "$partial" "$root"
  say "root made in $(elapsed $((SECONDS - t)))"
fi

# 2. Mounts in the root (undone on exit); what was already mounted is left alone. A bind mount
# is made a slave: on a host whose mounts are shared (systemd), a mount below it (/dev/shm)
# would otherwise show up on the host's /dev too.
mount_in_root() { # <target below the root> <mount arguments...>
  local target="$root$1"
  shift
  if mountpoint -q "$target"; then
    say "$target is already mounted; leaving it as it is"
    return
  fi
  mkdir -p "$target"
  run mount "$@" "$target"
  mounts+=("$target")
  if [ "$1" = --bind ]; then run mount --make-slave "$target"; fi
}
mount_in_root /proc -t proc proc
mount_in_root /sys -t sysfs sysfs
mount_in_root /dev --bind /dev
mount_in_root /dev/pts --bind /dev/pts
mount_in_root /dev/shm -t tmpfs -o mode=1777,nosuid,nodev tmpfs
run cp -L --remove-destination /etc/resolv.conf "$root/etc/resolv.conf"

# 3. A clean clone of HEAD (no hard links into the host's repository).
src="$root/src/ConfocalDVR"
if [ -e "$src" ]; then
  mounted_below "$src" && die "something is mounted below $src"
  run rm -rf --one-file-system "$src"
fi
mkdir -p "$root/src"
run git clone --quiet --no-hardlinks --no-checkout "$repo" "$src"
run git -C "$src" checkout --quiet --detach "$head"

# 4. Inside the root: VTK 9.1 instead of the ParaView SDK, configure, build, test.
# A clean environment (no host PATH, no VTK_SMP_BACKEND_IN_USE), proxies excepted.
root_env=(HOME=/root LANG=C.UTF-8 "TERM=${TERM:-dumb}"
  PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin)
for v in http_proxy https_proxy no_proxy; do
  if [ -n "${!v:-}" ]; then root_env+=("$v=${!v}"); fi
done
in_root() {
  echo "+ (in $root) $*"
  chroot "$root" /usr/bin/env -i "${root_env[@]}" /bin/bash -c "cd /src/ConfocalDVR && $*"
}
t=$SECONDS
in_root scripts/setup-debian.sh --vtk91
say "packages ready in $(elapsed $((SECONDS - t)))"

t=$SECONDS
configure_log="$src/build-configure.log"
in_root cmake --preset release -DCMAKE_COMPILE_WARNING_AS_ERROR=ON 2>&1 | tee "$configure_log"
grep -q '^-- ConfocalDVR: VTK 9\.1\.' "$configure_log" ||
  die "CMake did not pick Debian's VTK 9.1 (see $configure_log)"
grep -q '^-- ConfocalDVR: ParaView not found' "$configure_log" ||
  die "CMake found ParaView: this is not the VTK-only build (see $configure_log)"
in_root cmake --build --preset release -j "$jobs"
say "built in $(elapsed $((SECONDS - t))) (warnings are errors)"

t=$SECONDS
in_root ctest --preset release -j "$jobs"
say "tests ran in $(elapsed $((SECONDS - t)))"

say "PASSED: $(git -C "$repo" log -1 --format=%h "$head") builds and passes its tests against" \
  "Debian's VTK 9.1 ($(elapsed $((SECONDS - start))) in all)"
