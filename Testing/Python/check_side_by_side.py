#!/usr/bin/env python3
"""Checks the overlap-vs-Volume picture: two non-empty halves that differ,
and (with a second argument) a left half equal to scanline-render's float
image of the same view and transfer function within 1.5/255 (8-bit rounding
plus blending over the black background).

The left half (scan-line, overlap integrated once) and the right half (the
merged grids, overlap integrated twice by the stock Volume representation)
must both show the volume and must differ clearly: a mean difference over
2/255 per channel (the stock mapper's own sampling noise alone is smaller).
"""
import sys

from vtkmodules.vtkIOImage import vtkPNGReader

r = vtkPNGReader()
r.SetFileName(sys.argv[1])
r.Update()
img = r.GetOutput()
w, h, _ = img.GetDimensions()
px = img.GetPointData().GetScalars()
nc = px.GetNumberOfComponents()
half = w // 2
lit = [0, 0]
diff = 0.0
for j in range(h):
    for i in range(half):
        a = [px.GetComponent(j * w + i, c) for c in range(3)]
        b = [px.GetComponent(j * w + i + half, c) for c in range(3)]
        lit[0] += sum(a) > 30
        lit[1] += sum(b) > 30
        diff += sum(abs(x - y) for x, y in zip(a, b)) / 3
mean = diff / (half * h)
print(f"{w}x{h}, {nc} channels; lit pixels {lit}; mean |left - right| = {mean:.2f}/255")
if w % 2 or min(lit) < half * h // 4:
    sys.exit("a half is (nearly) empty or the image is not two halves")
if mean < 2.0:
    sys.exit("the two renderings do not differ: the overlap is not visible")
if len(sys.argv) > 2:
    from vtkmodules.vtkIOXML import vtkXMLImageDataReader

    f = vtkXMLImageDataReader()
    f.SetFileName(sys.argv[2])
    f.Update()
    ref = f.GetOutput()
    if ref.GetDimensions()[:2] != (half, h):
        sys.exit(f"float image is {ref.GetDimensions()}, expected {half}x{h}")
    rgba = ref.GetPointData().GetScalars()
    worst = 0.0
    for j in range(h):
        for i in range(half):
            for c in range(3):
                shot = px.GetComponent(j * w + i, c) / 255.0
                worst = max(worst, abs(shot - rgba.GetComponent(j * half + i, c)))
    print(f"left half vs scanline-render: max difference {worst * 255:.2f}/255")
    if worst > 1.5 / 255:
        sys.exit("the Scan-line Volume half differs from scanline-render")
