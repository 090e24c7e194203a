"""The Slice blend mode against the closed form and ParaView's own Volume.

A linear field s = x + 0.5 y - 0.7 z (a Calculator on a Wavelet's points) in
a grey colour map, looked at straight down -z in parallel projection, gives
each pixel's expected value where its ray meets the oblique plane. On image
data (ScanlineBlendMode and ScanlineSliceFunction, beside stock Volume's
own) and on the same field as tetrahedra (BlendMode and SliceFunction):
  - Scan-line Volume's slice is within 1 grey level of the closed form in
    95% of the pixels, and the plane moved by 2 voxels is not (the test can
    fail);
  - ParaView's Volume (GPU ray caster) draws the same outline (under 2% of
    covered pixels differ) and colours within 6 levels in 95% of pixels; its
    own error against the closed form is logged (it samples the voxels in
    texture space and was measured up to about 4 levels off);
  - on the Wavelet's RTData in viridis, at an oblique perspective view, the
    outline is stock Volume's too;
  - a plane outside the data draws nothing.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scanline_test_utils as u
from paraview.simple import (Calculator, ColorBy, GetColorTransferFunction,
                             GetOpacityTransferFunction, Hide, Render, Show, Tetrahedralize,
                             Wavelet)

u.hold_x_display()
u.load_plugin(globals())
check = u.check
ORIGIN = [1.0, -0.5, 0.5]
NORMAL = [0.6, 0.3, 0.8]
N, SCALE = 240, 14.0
LO, HI = -26.4, 26.4  # the field's range on [-12, 12]^3
LEVEL = (HI - LO) / 255.0

view = u.make_view((N, N))
wavelet = Wavelet()
wavelet.WholeExtent = [-12, 12, -12, 12, -12, 12]
src = Calculator(Input=wavelet)
src.ResultArrayName = "Linear"
src.Function = "coordsX + 0.5*coordsY - 0.7*coordsZ"


def grey(rep):
    ColorBy(rep, ("POINTS", "Linear"))
    lut = GetColorTransferFunction("Linear")
    lut.AutomaticRescaleRangeMode = "Never"
    lut.ColorSpace = "RGB"
    lut.RGBPoints = [LO, 0.0, 0.0, 0.0, HI, 1.0, 1.0, 1.0]
    GetOpacityTransferFunction("Linear").Points = [LO, 1.0, 0.5, 0.0, HI, 1.0, 0.5, 0.0]


def look_down():
    u.look_down(view, SCALE)


def place(plane, origin, normal=NORMAL):
    plane.Origin = origin
    plane.Normal = normal


def truth(i, j, origin):
    """The field where pixel (i, j)'s ray meets the plane, or None where
    that point is not well inside the data."""
    x = (i + 0.5 - N / 2) / (N / 2) * SCALE
    y = (j + 0.5 - N / 2) / (N / 2) * SCALE
    z = (sum(o * n for o, n in zip(origin, NORMAL)) - NORMAL[0] * x - NORMAL[1] * y) / NORMAL[2]
    if max(abs(x), abs(y), abs(z)) > 11.5:
        return None
    return x + 0.5 * y - 0.7 * z


def error95(image, origin=ORIGIN):
    """95th percentile of |value - closed form| in grey levels, and the
    number of pixels compared."""
    e = sorted(abs(LO + image.pixels[j * N + i][0] / 255.0 * (HI - LO) - t) / LEVEL
               for j in range(N) for i in range(N)
               for t in [truth(i, j, origin)] if t is not None)
    return e[int(0.95 * (len(e) - 1))], len(e)


def mask(image):
    bg = image.background()
    return [any(abs(a - b) > 8 for a, b in zip(p, bg)) for p in image.pixels]


def compare(a_image, b_image):
    """(fraction of covered pixels only one covers, 95th percentile of the
    colour difference where both cover, pixels covered by either)."""
    a, b = mask(a_image), mask(b_image)
    either = sum(1 for x, y in zip(a, b) if x or y)
    one = sum(1 for x, y in zip(a, b) if x != y)
    diffs = sorted(max(abs(p - q) for p, q in zip(pa, pb))
                   for pa, pb, x, y in zip(a_image.pixels, b_image.pixels, a, b) if x and y)
    return one / max(1, either), diffs[int(0.95 * (len(diffs) - 1))] if diffs else 255, either


def expect_exact(name, image):
    e95, n = error95(image)
    check(n > 0.3 * N * N, "%s: %d pixels see the plane inside the data" % (name, n))
    check(e95 <= 1.0, "%s: 95%% of pixels within %.2f grey levels of the closed form"
          % (name, e95))


# ParaView's Volume on image data.
rep = Show(src, view)
grey(rep)
look_down()
rep.Representation = "Volume"
rep.BlendMode = "Slice"
rep.SliceFunction = "Plane"
place(rep.SliceFunction, ORIGIN)
rep.Shade = 0
Render(view)
stock = u.Image(u.screenshot(view, "stock_slice.png"))
u.log("stock Volume: 95%% of pixels within %.2f grey levels of the closed form"
      % error95(stock)[0])

# Scan-line Volume on the same image data: its own names there.
rep.Representation = "Scan-line Volume"
rep.ScanlineBlendMode = "Slice"
rep.ScanlineSliceFunction = "Plane"
place(rep.ScanlineSliceFunction, ORIGIN)
Render(view)
check(u.info(rep, "BlendModeInfo") == 6, "the representation takes Slice (6)")
ours = u.Image(u.screenshot(view, "scanline_slice_image.png"))
expect_exact("image data", ours)
only, d95, either = compare(stock, ours)
check(either > 0.3 * N * N and only <= 0.02, "stock Volume's outline (%.2f%% of %d covered "
      "pixels differ)" % (100 * only, either))
check(d95 <= 6, "stock Volume's colours (95%% within %d levels)" % d95)
check(rep.BlendMode == "Slice" and list(rep.SliceFunction.Origin) == ORIGIN,
      "stock Volume's own BlendMode and SliceFunction kept their values")

# The test can fail: the plane 2 voxels along its normal.
moved = [o + 2 * n for o, n in zip(ORIGIN, NORMAL)]
place(rep.ScanlineSliceFunction, moved)
Render(view)
e95, _ = error95(u.Image(u.screenshot(view, "scanline_slice_moved.png")))
check(e95 > 1.0, "a moved plane is told apart (%.2f grey levels)" % e95)

place(rep.ScanlineSliceFunction, [30.0, 0.0, 0.0], [1.0, 0.0, 0.0])
Render(view)
empty = u.Image(u.screenshot(view, "scanline_slice_none.png"))
check(empty.stats()["foreground_fraction"] == 0.0, "a plane outside the data draws nothing")
place(rep.ScanlineSliceFunction, ORIGIN)

# The Wavelet's RTData in viridis, oblique and in perspective: stock's outline.
rep.ScanlineBlendMode = "Composite"
rep.Representation = "Volume"
lut, pwf = u.colour_volume(rep, ("POINTS", "RTData"))
pwf.Points = [lut.RGBPoints[0], 1.0, 0.5, 0.0, lut.RGBPoints[-4], 1.0, 0.5, 0.0]
view.CameraParallelProjection = 0
view.CameraPosition = [40.0, 30.0, 55.0]
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.ResetCamera()
Render(view)
stock_rt = u.Image(u.screenshot(view, "stock_slice_rtdata.png"))
rep.Representation = "Scan-line Volume"
rep.ScanlineBlendMode = "Slice"
Render(view)
only, d95, either = compare(stock_rt, u.Image(u.screenshot(view, "scanline_slice_rtdata.png")))
check(either > 0.2 * N * N and only <= 0.02, "RTData: stock Volume's outline (%.2f%% of %d "
      "covered pixels differ; colours 95%% within %d levels)" % (100 * only, either, d95))
Hide(src, view)

# The same linear field as tetrahedra (UnstructuredGridRepresentation).
tets = Tetrahedralize(Input=src)
trep = Show(tets, view)
grey(trep)
look_down()
trep.SetRepresentationType("Scan-line Volume")
trep.BlendMode = "Slice"
trep.SliceFunction = "Plane"
place(trep.SliceFunction, ORIGIN)
Render(view)
check(trep.SMProxy.GetXMLName() == "UnstructuredGridRepresentation", "tetrahedra: %s"
      % trep.SMProxy.GetXMLName())
expect_exact("tetrahedra", u.Image(u.screenshot(view, "scanline_slice_tets.png")))

u.exit_with("TestScanlineVolumeSlice")
