#!/usr/bin/env python3
"""Compare two float RGBA .vti images (e.g. a Python render and the CLI's).

Exits 0 when they have the same size and every channel of every pixel
agrees within --tolerance; prints the largest difference either way.
"""
import argparse
import sys

from vtkmodules.vtkIOXML import vtkXMLImageDataReader


def load(path):
    r = vtkXMLImageDataReader()
    r.SetFileName(path)
    r.Update()
    img = r.GetOutput()
    arr = img.GetPointData().GetScalars()
    if arr is None or arr.GetNumberOfComponents() != 4:
        sys.exit(f"{path}: no 4-component scalars")
    dims = img.GetDimensions()
    return dims, [arr.GetValue(k) for k in range(arr.GetNumberOfValues())]


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("a")
    p.add_argument("b")
    p.add_argument("--tolerance", type=float, required=True)
    p.add_argument("--min-alpha-sum", type=float, default=1.0,
                   help="the images must not be (nearly) empty")
    args = p.parse_args()
    da, va = load(args.a)
    db, vb = load(args.b)
    if da != db:
        sys.exit(f"sizes differ: {da} vs {db}")
    worst = max(abs(x - y) for x, y in zip(va, vb))
    alpha = sum(va[3::4])
    print(f"max |a - b| = {worst:.3g} over {len(va) // 4} pixels; alpha sum {alpha:.1f}")
    if alpha < args.min_alpha_sum:
        sys.exit("the image is empty")
    if worst > args.tolerance:
        sys.exit(f"difference {worst:.3g} exceeds {args.tolerance}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
