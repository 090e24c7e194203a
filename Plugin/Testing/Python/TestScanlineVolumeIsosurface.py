"""The Isosurface blend mode against ParaView's own Volume.

On image data (a Wavelet), ParaView's Volume with BlendMode Isosurface and
Shade off draws each iso-value as a flat surface in the colour map's colour
at that value, opaque where the opacity function is 1 there. Scan-line
Volume's Isosurface, on the same data (ScanlineBlendMode and
ScanlineIsosurfaceValues there, beside stock Volume's own) and on the
same field as tetrahedra (BlendMode and IsosurfaceValues), must draw the
same surface:
  - the same colour, within 2 levels, and the colour map's at the value;
  - the same silhouette: pixels covered by one image and not by the other
    under 3% of those covered by either (the GPU ray caster samples the
    trilinear field in steps, this renderer crosses it exactly per cell, and
    tetrahedra interpolate linearly);
with ScanlineShade on, the surface is lit (another image, the same
outline); and an iso-value outside the data draws nothing.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scanline_test_utils as u
from paraview.simple import (GetColorTransferFunction, Hide, Render, Show, Tetrahedralize,
                             Wavelet)

u.hold_x_display()
u.load_plugin(globals())
check = u.check
ISO = 160.0

view = u.make_view((240, 240))
src = Wavelet()
src.WholeExtent = [-12, 12, -12, 12, -12, 12]


def setup(rep):
    lut, pwf = u.colour_volume(rep, ("POINTS", "RTData"))
    lo, hi = lut.RGBPoints[0], lut.RGBPoints[-4]
    pwf.Points = [lo, 1.0, 0.5, 0.0, hi, 1.0, 0.5, 0.0]  # every surface opaque
    view.CameraPosition = [40.0, 30.0, 55.0]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.ResetCamera()
    return lut


def mask(image):
    bg = image.background()
    return [any(abs(a - b) > 8 for a, b in zip(p, bg)) for p in image.pixels]


def dominant(image):
    counts = {}
    for p, m in zip(image.pixels, mask(image)):
        if m:
            counts[p] = counts.get(p, 0) + 1
    return max(counts, key=counts.get) if counts else None


def compare(name, stock, ours, tolerance):
    a, b = mask(stock), mask(ours)
    either = sum(1 for x, y in zip(a, b) if x or y)
    one = sum(1 for x, y in zip(a, b) if x != y)
    check(either > 0.1 * len(a), "%s: the surface covers %.0f%% of the view"
          % (name, 100.0 * either / len(a)))
    check(one <= tolerance * either, "%s: silhouettes agree (%d of %d covered pixels differ, "
          "%.1f%%)" % (name, one, either, 100.0 * one / max(1, either)))
    ca, cb = dominant(stock), dominant(ours)
    check(ca is not None and cb is not None and max(abs(x - y) for x, y in zip(ca, cb)) <= 2,
          "%s: the same flat colour (stock %s, Scan-line %s)" % (name, ca, cb))
    return cb


# ParaView's Volume on image data.
rep = Show(src, view)
lut = setup(rep)
rep.Representation = "Volume"
rep.BlendMode = "Isosurface"
rep.IsosurfaceValues = [ISO]
rep.Shade = 0
Render(view)
stock = u.Image(u.screenshot(view, "stock_isosurface.png"))

# Scan-line Volume on the same image data: its own names there.
rep.Representation = "Scan-line Volume"
rep.ScanlineBlendMode = "Isosurface"
rep.ScanlineIsosurfaceValues = [ISO]
Render(view)
check(u.info(rep, "BlendModeInfo") == 5, "the representation takes Isosurface (5)")
ours = u.Image(u.screenshot(view, "scanline_isosurface_image.png"))
colour = compare("image data", stock, ours, 0.03)
mapped = [0.0, 0.0, 0.0]
GetColorTransferFunction("RTData").GetClientSideObject().GetColor(ISO, mapped)
want = [int(round(255 * c)) for c in mapped]
check(colour is not None and max(abs(x - y) for x, y in zip(colour, want)) <= 2,
      "the colour is the colour map's at %g: %s (map %s)" % (ISO, colour, want))
check(rep.BlendMode == "Isosurface", "stock Volume's own BlendMode kept its value")

# Shade on: the surface is lit by the field's gradient; its outline stays.
rep.ScanlineShade = 1
Render(view)
shaded = u.Image(u.screenshot(view, "scanline_isosurface_shaded.png"))
a, b = mask(ours), mask(shaded)
check(sum(1 for x, y in zip(a, b) if x != y) == 0 and shaded.max_difference(ours) > 8,
      "ScanlineShade lights the surface (%d levels) and keeps its outline"
      % shaded.max_difference(ours))
rep.ScanlineShade = 0

rep.ScanlineIsosurfaceValues = [1000.0]
Render(view)
empty = u.Image(u.screenshot(view, "scanline_isosurface_none.png"))
check(empty.stats()["foreground_fraction"] == 0.0, "an iso-value outside the data draws nothing")
Hide(src, view)

# The same field as tetrahedra (UnstructuredGridRepresentation): the plain names.
tets = Tetrahedralize(Input=src)
trep = Show(tets, view)
setup(trep)
trep.SetRepresentationType("Scan-line Volume")
trep.BlendMode = "Isosurface"
trep.IsosurfaceValues = [ISO]
Render(view)
check(trep.SMProxy.GetXMLName() == "UnstructuredGridRepresentation", "tetrahedra: %s"
      % trep.SMProxy.GetXMLName())
tet_image = u.Image(u.screenshot(view, "scanline_isosurface_tets.png"))
compare("tetrahedra", stock, tet_image, 0.03)

u.exit_with("TestScanlineVolumeIsosurface")
