#!/usr/bin/env python3
"""Runs the pvpython blunt-fin example, then scanline-render with the view and
transfer function the example used, and compares the screenshot with the
tool's float image: one renderer end to end (ParaView plugin, C++ tool).

Tolerance 1.5/255 per channel: the screenshot is 8 bits (half a level of
rounding, plus one of blending over the background); 0.5/255 is seen.
"""
import argparse
import json
import os
import subprocess
import sys


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--source-dir", required=True)
    p.add_argument("--pvpython", required=True)
    p.add_argument("--plugin", required=True)
    p.add_argument("--cli", required=True)
    p.add_argument("--data", required=True)
    p.add_argument("--out", required=True)
    args = p.parse_args()
    os.makedirs(args.out, exist_ok=True)
    shot = os.path.join(args.out, "bluntfin_pvpython.png")
    settings = os.path.join(args.out, "bluntfin_settings.json")
    subprocess.run([args.pvpython, os.path.join(args.source_dir, "Examples", "pvpython_bluntfin.py"),
                    "--plugin", args.plugin, "--data", args.data, "-o", shot,
                    "--settings", settings], check=True)
    with open(settings) as f:
        s = json.load(f)
    fmt = lambda values: ",".join(repr(v) for v in values)
    preset = os.path.join(args.out, "bluntfin_preset.json")
    with open(preset, "w") as f:
        json.dump([s["preset"]], f)
    opacity = ",".join(f"{s['opacity'][i]!r}:{s['opacity'][i + 1]!r}" for i in range(0, len(s["opacity"]), 2))
    cam = s["camera"]
    floats = os.path.join(args.out, "bluntfin_cli.vti")
    d = os.path.join(args.data, "bluntfin")
    subprocess.run([args.cli, "--xyz", os.path.join(d, "bluntfinxyz.bin"),
                    "--q", os.path.join(d, "bluntfinq.bin"), "--plot3d-binary", "1",
                    "--multigrid", "0", "--byte-count", "0", "--iblanking", "0",
                    "--byte-order", "big", "--array", "Density",
                    "--size", f"{s['size'][0]}x{s['size'][1]}",
                    "--camera-position", fmt(cam["position"]), "--focal-point", fmt(cam["focal"]),
                    "--view-up", fmt(cam["up"]), "--view-angle", repr(cam["angle"]),
                    "--preset", preset, "--opacity", opacity,
                    "--scalar-range", fmt(s["range"]),
                    "--unit-distance", repr(s["unitDistance"]), "--output-float", floats,
                    "-o", os.path.join(args.out, "bluntfin_cli.png")], check=True)
    return subprocess.run([sys.executable, os.path.join(args.source_dir, "Testing", "Python",
                                                        "compare_screenshot_with_float.py"),
                           shot, floats, "--tolerance", str(1.5 / 255)]).returncode


if __name__ == "__main__":
    sys.exit(main())
