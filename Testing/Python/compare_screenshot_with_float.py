#!/usr/bin/env python3
"""Compare an 8-bit screenshot with a float premultiplied RGBA image.

The screenshot must equal C + (1 - A) * background per channel within
--tolerance (in 0..1 units); prints the largest difference.
"""
import argparse
import sys

from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkIOXML import vtkXMLImageDataReader


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("png")
    p.add_argument("vti")
    p.add_argument("--background", default="0,0,0")
    p.add_argument("--tolerance", type=float, required=True)
    args = p.parse_args()
    bg = [float(v) for v in args.background.split(",")]
    png = vtkPNGReader()
    png.SetFileName(args.png)
    png.Update()
    vti = vtkXMLImageDataReader()
    vti.SetFileName(args.vti)
    vti.Update()
    a, b = png.GetOutput(), vti.GetOutput()
    if a.GetDimensions()[:2] != b.GetDimensions()[:2]:
        sys.exit(f"sizes differ: {a.GetDimensions()} vs {b.GetDimensions()}")
    pix = a.GetPointData().GetScalars()
    rgba = b.GetPointData().GetScalars()
    nc = pix.GetNumberOfComponents()
    worst, lit = 0.0, 0
    for k in range(rgba.GetNumberOfTuples()):
        alpha = rgba.GetComponent(k, 3)
        lit += alpha > 0.05
        for c in range(3):
            expected = rgba.GetComponent(k, c) + (1 - alpha) * bg[c]
            worst = max(worst, abs(pix.GetComponent(k, c) / 255.0 - expected))
    print(f"max |screenshot - float| = {worst * 255:.2f}/255 over {rgba.GetNumberOfTuples()} pixels, "
          f"{lit} with alpha > 0.05 ({nc} channels)")
    if lit < rgba.GetNumberOfTuples() // 20:
        sys.exit("the float image is (nearly) empty")
    if worst > args.tolerance:
        sys.exit(f"difference {worst:.4f} exceeds {args.tolerance}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
