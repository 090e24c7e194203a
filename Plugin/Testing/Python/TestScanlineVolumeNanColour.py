"""NaN colour: cells touching a NaN value are drawn in the colour map's NaN
Color at its NaN Opacity (per unit distance), as ParaView draws NaN on
surfaces, against a closed form.

An image on [-12, 12]^3 holds "S": 0.5 where x <= 0 and NaN where x > 0, so
every cell with x >= 0 touches NaN. Looked at straight down -z in parallel
projection over black, with a constant colour map (0.2, 0.4, 0.8) at
opacity A per unit and unit distance 1, each pixel has a closed form over
the box's depth of 24:
  - x < 0: (0.2, 0.4, 0.8) (1 - (1 - A)^24);
  - x > 0: NaN Color (1, 1, 0) (1 - (1 - B)^24) for NaN Opacity B;
  - NaN Opacity 0: nothing where x > 0.
Scan-line Volume must be within 1 level of these in 95% of pixels, on the
image and on the same data as tetrahedra. ParaView's own Volume does not
colour NaN (VTK's volume mappers take NaN through their texture lookup);
its finite half is compared with ours and its NaN half logged.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scanline_test_utils as u
from paraview.simple import (ColorBy, GetColorTransferFunction, GetOpacityTransferFunction, Hide,
                             Render, Show, Tetrahedralize, XMLImageDataReader)

u.hold_x_display()
u.load_plugin(globals())
check = u.check
N, SCALE, DEPTH = 160, 14.0, 24.0
A, B = 0.03, 0.05
COLOUR, NAN_COLOUR = (0.2, 0.4, 0.8), (1.0, 1.0, 0.0)


def write_data(path):
    from vtkmodules.vtkCommonCore import vtkFloatArray
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkIOXML import vtkXMLImageDataWriter
    im = vtkImageData()
    im.SetExtent(-12, 12, -12, 12, -12, 12)
    s = vtkFloatArray()
    s.SetName("S")
    for k in range(-12, 13):
        for j in range(-12, 13):
            for i in range(-12, 13):
                s.InsertNextValue(0.5 if i <= 0 else float("nan"))
    im.GetPointData().AddArray(s)
    w = vtkXMLImageDataWriter()
    w.SetFileName(path)
    w.SetInputData(im)
    w.Write()


path = u.output_path("nan_colour.vti")
write_data(path)
src = XMLImageDataReader(FileName=[path])
src.PointArrayStatus = ["S"]
view = u.make_view((N, N))


def look_down():
    u.look_down(view, SCALE)


def total(a):
    return 1 - (1 - a) ** DEPTH


def setup(rep, nan_opacity):
    ColorBy(rep, ("POINTS", "S"))
    lut = GetColorTransferFunction("S")
    lut.AutomaticRescaleRangeMode = "Never"
    lut.RGBPoints = [0.0] + list(COLOUR) + [1.0] + list(COLOUR)
    lut.NanColor = list(NAN_COLOUR)
    lut.NanOpacity = nan_opacity
    pwf = GetOpacityTransferFunction("S")
    pwf.Points = [0.0, A, 0.5, 0.0, 1.0, A, 0.5, 0.0]
    rep.ScalarOpacityUnitDistance = 1.0
    if rep.GetProperty("ScanlineScalarOpacityUnitDistance") is not None:
        rep.ScanlineScalarOpacityUnitDistance = 1.0


def closed(x, nan_opacity):
    if x < 0:
        return tuple(c * total(A) for c in COLOUR)
    return tuple(c * total(nan_opacity) for c in NAN_COLOUR)


def error95(image, nan_opacity, side=None):
    """95th percentile of the worst channel's |pixel - closed form| in
    levels, over pixels well inside the box (and on one side of x = 0)."""
    e = []
    for j in range(N):
        for i in range(N):
            x = (i + 0.5 - N / 2) / (N / 2) * SCALE
            y = (j + 0.5 - N / 2) / (N / 2) * SCALE
            if max(abs(x), abs(y)) > 11.5 or abs(x) < 0.5:
                continue
            if side is not None and (x > 0) != (side > 0):
                continue
            p = image.pixels[j * N + i]
            e.append(max(abs(p[c] - 255 * w) for c, w in enumerate(closed(x, nan_opacity))))
    e.sort()
    return e[int(0.95 * (len(e) - 1))], len(e)


def shot(name):
    Render(view)
    return u.Image(u.screenshot(view, name))


def expect_closed(what, rep, nan_opacity, name):
    setup(rep, nan_opacity)
    with u.CapturedMessages() as m:
        image = shot(name)
    e95, n = error95(image, nan_opacity)
    check(n > 0.5 * N * N, "%s: %d pixels inside the box" % (what, n))
    check(e95 <= 1.0, "%s, NaN Opacity %g: 95%% of pixels within %.2f levels of the closed form"
          % (what, nan_opacity, e95))
    check("NaN" not in m.text and "Inf" not in m.text,
          "%s: NaN values are data, not a warning (%r)" % (what, m.text[:200]))
    return image


rep = Show(src, view)
look_down()
rep.Representation = "Scan-line Volume"
for b in (B, 0.0):
    expect_closed("image data", rep, b, "scanline_nan_%g.png" % b)
# A NaN colour of its own is told apart from leaving the cells out.
setup(rep, B)
e95, _ = error95(shot("scanline_nan_told_apart.png"), 0.0, side=1)
check(e95 > 50, "NaN Opacity %g is told apart from 0 (%.0f levels)" % (B, e95))

# ParaView's Volume: the finite half alike, the NaN half logged.
rep.Representation = "Volume"
setup(rep, B)
stock = shot("stock_nan.png")
s95, _ = error95(stock, B, side=-1)
u.log("stock Volume, finite half: 95th percentile %.2f levels from the closed form" % s95)
check(s95 <= 3.0, "stock Volume's finite half agrees within 3 levels (%.2f)" % s95)
n95, _ = error95(stock, B, side=1)
u.log("stock Volume, NaN half: 95th percentile %.2f levels from the NaN colour" % n95)
Hide(src, view)

tets = Tetrahedralize(Input=src)
trep = Show(tets, view)
trep.Representation = "Scan-line Volume"
for b in (B, 0.0):
    expect_closed("tetrahedra", trep, b, "scanline_nan_tets_%g.png" % b)

u.exit_with("NanColour")
