#!/usr/bin/env bash
# check-deb.sh DEB: installs the Debian package DEB on this machine (or root)
# with apt, checks that ParaView lists the plugin and pvpython loads it by
# name (Plugin/Testing/Python/CheckInstalledPackage.py), then removes it and
# checks that it is no longer listed. Needs root; leaves the machine as it was.
set -euo pipefail
cd "$(dirname "$0")/.."
deb=$(realpath "${1:?usage: check-deb.sh DEB}")
out=$(dirname "$deb")/check
mkdir -p "$out"
check() { # [env...]
  env -u PV_PLUGIN_PATH PYTHONDONTWRITEBYTECODE=1 SCANLINE_TEST_OUTPUT="$out" "$@" \
    xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" \
    pvpython Plugin/Testing/Python/CheckInstalledPackage.py
}
package=$(dpkg-deb --field "$deb" Package)
echo "== $(basename "$deb"): $(dpkg-deb --field "$deb" Depends)"
dpkg-deb --contents "$deb" | awk '{print "   " $6 ($7 ? " " $7 " " $8 : "")}' | grep -E "plugins|paraview.conf" || true
DEBIAN_FRONTEND=noninteractive apt-get install -y -q "$deb"
status=0
check || status=1
DEBIAN_FRONTEND=noninteractive apt-get purge -y -q "$package"
check SCANLINE_EXPECT_ABSENT=1 || status=1
[ $status -eq 0 ] && echo "check-deb.sh: $(basename "$deb") installs, loads by name and removes cleanly"
exit $status
