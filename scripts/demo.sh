#!/usr/bin/env bash
# Set up, build, and render the built-in default scene (--demo overlap) to scanline.png.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-debian.sh
cmake --preset release
cmake --build --preset release
# Debian's VTK is GLX only: an X server is needed even for offscreen windows.
xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" build/release/bin/scanline-render --stats -o scanline.png "$@"
echo "wrote $(pwd)/scanline.png"
