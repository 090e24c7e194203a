#!/usr/bin/env bash
# Installs everything ScanlineVolume needs on a fresh Debian 12 machine.
# paraview-dev under-declares its needs; the extra -dev packages below are
# what find_package(ParaView) requires (see ../shared/PLATFORM.md), plus the
# HDF5/NetCDF headers whose CMake targets VTK::IOExodus names; clang for the
# fuzz target (libFuzzer), clang-format for the format check and matplotlib
# for the benchmark plots.
set -euo pipefail
packages=(
  paraview paraview-dev python3-paraview
  mpi-default-dev libdouble-conversion-dev liblz4-dev libtiff-dev libglew-dev
  libutfcpp-dev libeigen3-dev python3-dev
  libhdf5-dev libnetcdf-dev libx11-dev libgl1-mesa-dri
  cmake ninja-build build-essential libgtest-dev xvfb xauth openmpi-bin
  clang clang-format python3-matplotlib python3-numpy
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO=sudo
  $SUDO apt-get update -q
  # With recommends, as in the verified installation.
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q "${missing[@]}"
fi
