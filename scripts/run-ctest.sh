#!/usr/bin/env bash
# run-ctest.sh PRESET: ctest --preset PRESET under an X server. Rendering
# tests open (offscreen) windows and Debian's VTK needs an X server for them;
# a 24-bit screen (the default 8-bit one aborts ParaView); -noreset: Xvfb
# otherwise resets when its last client leaves, and a client connecting
# during the reset fails ("bad X server connection").
set -euo pipefail
cd "$(dirname "$0")/.."
exec xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" ctest --preset "${1:?usage: run-ctest.sh PRESET}"
