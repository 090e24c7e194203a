#!/usr/bin/env bash
# Installs what ScanlineVolume needs to build and test on this Debian release
# (12 bookworm, 13 trixie, forky/sid), with apt-get.
#
#   setup-debian.sh [--build-only] [--vtk]
#       install the list for this machine's release
#   setup-debian.sh --list NAME
#       print the list for NAME, one package a line, installing nothing;
#       NAME is SUITE (bookworm, trixie, forky, sid) or SUITE-vtk.
#       scripts/debian-root.sh makes its system roots from these lists.
#
#   --vtk         the system VTK (libvtk9-dev) instead of ParaView, for a
#                 VTK-only build: Debian 13 cannot install libvtk9-dev beside
#                 python3-paraview (forky's ParaView is built on it, so there
#                 the ParaView list has it already)
#   --build-only  leave out the host-only tools (clang and its OpenMP for the fuzz targets,
#                 clang-format, matplotlib for the benchmark plots, mmdebstrap
#                 for the other releases' roots)
#
# paraview-dev under-declares its needs: the -dev packages of "find" below are
# what find_package(ParaView) and the VTK modules it names (IOExodus needs the
# HDF5/NetCDF targets, RemotingViews Freetype) asked for when configuring on
# each release.
set -euo pipefail

list_for() { # suite flavour(paraview|vtk) build_only(0|1)
  local suite=$1 flavour=$2 build_only=$3
  # Everything that builds and tests: the compiler, CMake, GoogleTest, an X
  # server for the rendering tests, Open MPI for the parallel plugin tests,
  # valgrind's headers for the benchmarks' callgrind markers, file for
  # cpack's Debian package (dpkg-shlibdeps).
  local build=(cmake ninja-build build-essential libgtest-dev xvfb xauth openmpi-bin
    libgl1-mesa-dri valgrind file)
  local find=(mpi-default-dev libdouble-conversion-dev liblz4-dev libtiff-dev
    libutfcpp-dev libeigen3-dev python3-dev libhdf5-dev libnetcdf-dev libx11-dev
    libfreetype-dev)
  local main=()
  case "$suite:$flavour" in
    bookworm:paraview | trixie:paraview)
      main=(paraview paraview-dev python3-paraview libglew-dev) ;;
    # ParaView 6.1 is built on the system VTK 9.6, which it does not pull in.
    forky:paraview | sid:paraview)
      main=(paraview paraview-dev python3-paraview libvtk9-dev python3-vtk9) ;;
    trixie:vtk | forky:vtk | sid:vtk)
      main=(libvtk9-dev python3-vtk9) ;;
    *)
      echo "setup-debian.sh: no package list for '$suite' ($flavour); known:" \
        "bookworm, trixie, forky, sid, trixie-vtk, forky-vtk, sid-vtk" >&2
      return 2
      ;;
  esac
  local host=()
  [ "$build_only" = 1 ] || host=(clang libomp-dev clang-format python3-matplotlib python3-numpy mmdebstrap)
  printf '%s\n' "${build[@]}" "${main[@]}" "${find[@]}" "${host[@]}"
}

build_only=0
flavour=paraview
while [ $# -gt 0 ]; do
  case "$1" in
    --list)
      name=${2:?usage: setup-debian.sh --list SUITE[-vtk]}
      case "$name" in
        *-vtk) list_for "${name%-vtk}" vtk 1 ;;
        *) list_for "$name" paraview 1 ;;
      esac
      exit
      ;;
    --build-only) build_only=1 ;;
    --vtk) flavour=vtk ;;
    *)
      echo "usage: setup-debian.sh [--build-only] [--vtk] | --list SUITE[-vtk]" >&2
      exit 2
      ;;
  esac
  shift
done

. /etc/os-release
# forky and sid share one list; a testing machine may not name its codename.
suite=${VERSION_CODENAME:-sid}
mapfile -t packages < <(list_for "$suite" "$flavour" "$build_only")
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
if [ ${#missing[@]} -gt 0 ]; then
  $SUDO apt-get update -q
  # With recommends, as in the verified installation.
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q "${missing[@]}"
fi

# Debian 13's and forky's ParaView/VTK CMake packages name each Python module
# X.so (vtkmodules/vtkCommonCore.so, paraview/modules/...), but the packages
# install X.cpython-3NN-<arch>.so, and find_package stops at the first missing
# file. Give each such module its short name, a link to the installed file
# (Python itself prefers the suffixed name, so imports are unchanged). Nothing
# is done where the names already match (Debian 12).
for targets in /usr/lib/*/cmake/paraview-*/*Python*-targets-*.cmake \
  /usr/lib/*/cmake/paraview-*/vtk/*Python*-targets-*.cmake \
  /usr/lib/*/cmake/vtk*/*Python*-targets-*.cmake; do
  [ -f "$targets" ] || continue
  sed -n 's|.*IMPORTED_LOCATION_[A-Z]* "${_IMPORT_PREFIX}/\(.*\.so\)".*|\1|p' "$targets" |
    while read -r rel; do
      short=/usr/$rel # Debian's packages install under /usr
      [ -e "$short" ] && continue
      for full in "${short%.so}".cpython-*.so; do
        [ -e "$full" ] || continue
        $SUDO ln -s "$(basename "$full")" "$short"
        break
      done
    done
done
