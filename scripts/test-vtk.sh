#!/usr/bin/env bash
# Builds the VTK modules and tools against this machine's system VTK, without
# ParaView (vtk-only preset), and runs their tests. Run by scripts/test.sh
# inside a SUITE-vtk root (scripts/debian-root.sh): Debian 13 cannot install
# its libvtk9-dev beside its ParaView.
set -euo pipefail
cd "$(dirname "$0")/.."
. /etc/os-release
echo "== Debian ${VERSION_ID:+$VERSION_ID }($VERSION_CODENAME): VTK-only build against the system VTK"
cmake --preset vtk-only
cmake --build --preset vtk-only
bash scripts/run-ctest.sh vtk-only
