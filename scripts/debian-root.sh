#!/usr/bin/env bash
# A Debian system root for building and testing against another release's
# ParaView, made on this (Debian 12) host as root.
#
#   debian-root.sh make NAME      make the root NAME if it is missing, and print
#                                 its path; NAME is a Debian suite (trixie,
#                                 forky: its ParaView) or SUITE-vtk (its system
#                                 VTK, without ParaView)
#   debian-root.sh run NAME CMD   run CMD (bash -c) inside it, in this checkout,
#                                 with SCANLINE_BUILD_TAG=NAME/: the presets
#                                 build in build/NAME/<preset>
#
# The root holds exactly `setup-debian.sh --list NAME` and is keyed by that
# list: a later run on the same machine reuses it, and a changed list makes a
# new one. Each run first runs `setup-debian.sh --build-only` inside, which
# installs nothing when the list is there and completes Debian's CMake
# packages. Roots live under $SCANLINE_ROOTS
# (/var/cache/scanlinevolume/roots). The checkout's parent folder (this
# checkout and ../shared beside it) is bind-mounted at the same path inside,
# so relative paths and the test data resolve as on the host.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/.." && pwd)
parent=$(cd "$top/.." && pwd)
roots=${SCANLINE_ROOTS:-/var/cache/scanlinevolume/roots}

# Debian's served Release files are past their Valid-Until date; apt refuses
# the suite without this.
apt_opt='Acquire::Check-Valid-Until "false"'

suite_of() { echo "${1%-vtk}"; } # name
flavour_flag() { case "$1" in *-vtk) echo --vtk ;; esac; } # name

root_of() { # name
  local key
  key=$( (echo "$1"; bash "$here/setup-debian.sh" --list "$1" | sort) | sha256sum | cut -c1-12)
  echo "$roots/$1-$key"
}

make_root() { # name
  local name=$1 root packages
  root=$(root_of "$name")
  if [ ! -e "$root/.complete" ]; then
    command -v mmdebstrap >/dev/null || {
      apt-get update -q
      DEBIAN_FRONTEND=noninteractive apt-get install -y -q mmdebstrap
    }
    packages=$(bash "$here/setup-debian.sh" --list "$name" | paste -sd, -)
    mkdir -p "$roots"
    if [ -e "$root.partial" ]; then
      # An interrupted mmdebstrap may leave /proc, /sys and /dev mounted in it.
      awk -v p="$root.partial/" 'index($2, p) == 1 {print $2}' /proc/mounts | sort -r |
        xargs -r -n1 umount -l
      rm -rf --one-file-system "$root.partial"
    fi
    echo "debian-root.sh: making $root (mmdebstrap $(suite_of "$name"))" >&2
    mmdebstrap --quiet --variant=apt --aptopt="$apt_opt" --include="$packages" \
      "$(suite_of "$name")" "$root.partial" >&2
    echo "$apt_opt;" \
      >"$root.partial/etc/apt/apt.conf.d/99scanline-valid-until"
    touch "$root.partial/.complete"
    mv "$root.partial" "$root"
  fi
  echo "$root"
}

run_in_root() { # name cmd
  local name=$1 cmd=$2 root m
  root=$(make_root "$name")
  mounts=()
  cleanup() {
    local i
    for ((i = ${#mounts[@]} - 1; i >= 0; i--)); do
      umount -l "${mounts[$i]}" 2>/dev/null || true
    done
  }
  trap cleanup EXIT
  # ../shared may be a link (to a folder outside the parent): its target too.
  local extra=()
  if [ -L "$parent/shared" ]; then
    extra=("$(realpath "$parent/shared")")
  fi
  for m in /proc /sys /dev /dev/pts "$parent" "${extra[@]}"; do
    mkdir -p "$root$m"
    mount --bind "$m" "$root$m"
    mounts+=("$root$m")
  done
  # A private /tmp: X servers' sockets and locks stay apart from the host's.
  mkdir -p "$root/tmp" && chmod 1777 "$root/tmp"
  chroot "$root" /usr/bin/env -i HOME=/root PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
    LANG=C.UTF-8 TERM=dumb SCANLINE_BUILD_TAG="$name/" CI="${CI:-}" \
    bash -c "cd '$top' && bash scripts/setup-debian.sh --build-only $(flavour_flag "$name") && $cmd"
}

case "${1:-}" in
  make) make_root "${2:?usage: debian-root.sh make NAME}" ;;
  run) run_in_root "${2:?usage: debian-root.sh run NAME CMD}" "${3:?usage: debian-root.sh run NAME CMD}" ;;
  *)
    echo "usage: debian-root.sh make NAME | run NAME CMD" >&2
    exit 2
    ;;
esac
