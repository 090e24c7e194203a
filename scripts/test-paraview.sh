#!/usr/bin/env bash
# Builds and tests against this machine's ParaView (run by scripts/test.sh on
# the Debian 12 host, and inside each Debian root by scripts/debian-root.sh):
#   1. the release preset (plugin, VTK modules, Python package,
#      scanline-render) and every test of it, the plugin's GUI, client-server
#      and MPI tests included;
#   2. where this release has a system VTK beside ParaView (forky), the
#      VTK-only preset against it, and its tests;
#   3. the Debian package (deb preset), installed, loaded by name in pvpython
#      and removed again (scripts/check-deb.sh).
# Set-up is the caller's (scripts/setup-debian.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
. /etc/os-release
where="Debian ${VERSION_ID:+$VERSION_ID }($VERSION_CODENAME)"

echo "== $where: ParaView build (release preset)"
cmake --preset release
cmake --build --preset release
bash scripts/run-ctest.sh release

if ls /usr/lib/*/cmake/vtk-9.*/vtk-config.cmake >/dev/null 2>&1; then
  bash scripts/test-vtk.sh
fi

echo "== $where: Debian package (deb preset), installed and loaded by name"
cmake --preset deb
cmake --build --preset deb
bash scripts/check-deb.sh "$(ls -t build/${SCANLINE_BUILD_TAG:-}deb/package/*.deb | head -n 1)"
