"""Map Scalars, Multi Components Mapping and Use Separate Opacity Array
against closed forms and ParaView's own Volume.

An image on [-12, 12]^3 (written here with exact values) holds:
  - "RGBA": unsigned char (204, 10 (x + 12), 10 (z + 12), 64 + 4 (y + 12));
  - "CO": two components (x + 0.5 y, y);
  - "C": x + 0.5 y; "O": y.
Looked at straight down -z in parallel projection over black, with the
opacity unit distance 1 (see below), each pixel has a closed form, a
sample opacity a giving 1 - (1 - a)^24 over the box's depth:
  - Map Scalars off, "RGBA" (direct colours; the opacity function a / 255
    of component 3): red 0.8 and green 10 (x + 12) / 255 at that opacity,
    and blue running linearly from 240/255 at the front to 0 at the back;
  - Multi Components Mapping, "CO": the grey map of component 0 at the
    opacity function of component 1 (a ramp in y);
  - Use Separate Opacity Array, "C" coloured and "O" for opacity: the grey
    map of x + 0.5 y at the opacity function of y.
Scan-line Volume must be within 1 level of each in 95% of pixels, on the
image, on the same data as tetrahedra (separate opacity), and in a
multiblock (GeometryRepresentation exposes the opacity array itself); with
the setting off the image must be told apart. ParaView's Volume renders
the same settings on the image; the difference is logged and bounded.
With dependent components (all three settings make them in stock Volume)
VTK's GPU ray caster takes the unit distance of the opacity's component,
which ParaView never sets (it sets component 0's), so stock Volume renders
them at unit distance 1 whatever the panel says; Scan-line Volume applies
the panel's. At 1 the two agree (within 1 level for two components and
the separate opacity array; direct RGBA see below).
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scanline_test_utils as u
from paraview.simple import (ColorBy, GetColorTransferFunction, GetOpacityTransferFunction,
                             GroupDatasets, Hide, Render, Show, Tetrahedralize,
                             XMLImageDataReader)

u.hold_x_display()
u.load_plugin(globals())
check = u.check
N, SCALE, DEPTH, UNIT = 200, 14.0, 24.0, 1.0
CLO, CHI = -18.0, 18.0  # x + 0.5 y on the box


def write_data(path):
    from vtkmodules.vtkCommonCore import vtkFloatArray, vtkUnsignedCharArray
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkIOXML import vtkXMLImageDataWriter
    im = vtkImageData()
    im.SetExtent(-12, 12, -12, 12, -12, 12)
    rgba, co, c, o = vtkUnsignedCharArray(), vtkFloatArray(), vtkFloatArray(), vtkFloatArray()
    for a, name, nc in ((rgba, "RGBA", 4), (co, "CO", 2), (c, "C", 1), (o, "O", 1)):
        a.SetName(name)
        a.SetNumberOfComponents(nc)
        im.GetPointData().AddArray(a)
    for k in range(-12, 13):
        for j in range(-12, 13):
            for i in range(-12, 13):
                rgba.InsertNextTuple4(204, 10 * (i + 12), 10 * (k + 12), 64 + 4 * (j + 12))
                co.InsertNextTuple2(i + 0.5 * j, j)
                c.InsertNextValue(i + 0.5 * j)
                o.InsertNextValue(j)
    w = vtkXMLImageDataWriter()
    w.SetFileName(path)
    w.SetInputData(im)
    w.Write()


path = u.output_path("colour_mapping.vti")
write_data(path)
src = XMLImageDataReader(FileName=[path])
src.PointArrayStatus = ["RGBA", "CO", "C", "O"]
view = u.make_view((N, N))


def look_down():
    u.look_down(view, SCALE)


def total(a):
    """The opacity over the box's depth of sample opacity a per unit."""
    return 1 - (1 - a) ** (DEPTH / UNIT)


def opacity_ramp(y):
    """The opacity function of y: 0.01 at y = -12 to 0.08 at 12."""
    return 0.01 + 0.07 * (y + 12) / 24


RAMP = [-12.0, opacity_ramp(-12), 0.5, 0.0, 12.0, opacity_ramp(12), 0.5, 0.0]


def colour_by(rep, name, lo=CLO, hi=CHI, opacity=None, mode="Component"):
    ColorBy(rep, ("POINTS", name))
    lut = GetColorTransferFunction(name)
    lut.AutomaticRescaleRangeMode = "Never"
    lut.ColorSpace = "RGB"
    lut.VectorMode = mode
    lut.VectorComponent = 0
    lut.RGBPoints = [lo, 0.0, 0.0, 0.0, hi, 1.0, 1.0, 1.0]
    pwf = GetOpacityTransferFunction(name)
    pwf.Points = opacity or [-1000.0, 0.5, 0.5, 0.0, 1000.0, 0.5, 0.5, 0.0]
    rep.ScalarOpacityUnitDistance = UNIT
    if rep.GetProperty("ScanlineScalarOpacityUnitDistance") is not None:
        rep.ScanlineScalarOpacityUnitDistance = UNIT


def pixel_xy(i, j):
    return ((i + 0.5 - N / 2) / (N / 2) * SCALE, (j + 0.5 - N / 2) / (N / 2) * SCALE)


def linear_colour(c0, c1, alpha):
    """Composite of a colour running linearly from c0 to c1 over the depth,
    of total opacity alpha."""
    tau = -math.log(1 - alpha)
    return c0 * alpha + (c1 - c0) * (alpha / tau - (1 - alpha))


def rgba_opacity(y):
    return total(0.12 * (64 + 4 * (y + 12)) / 255)


def closed_rgba(x, y):
    a = rgba_opacity(y)
    return (0.8 * a, 10 * (x + 12) / 255 * a, linear_colour(240 / 255, 0.0, a))


def closed_grey(x, y, alpha=0.5):
    g = (x + 0.5 * y - CLO) / (CHI - CLO)
    return (g * alpha,) * 3


def closed_separate(x, y):
    return closed_grey(x, y, total(opacity_ramp(y)))


def error95(image, want):
    """95th percentile of the worst channel's |pixel - closed form| in
    levels, over pixels well inside the box, and how many those are."""
    e = []
    for j in range(N):
        for i in range(N):
            x, y = pixel_xy(i, j)
            if max(abs(x), abs(y)) > 11.5:
                continue
            p = image.pixels[j * N + i]
            e.append(max(abs(p[c] - 255 * w) for c, w in enumerate(want(x, y))))
    e.sort()
    return e[int(0.95 * (len(e) - 1))], len(e)


def expect_exact(name, image, want, tolerance=1.0):
    e95, n = error95(image, want)
    check(n > 0.5 * N * N, "%s: %d pixels inside the box" % (name, n))
    check(e95 <= tolerance, "%s: 95%% of pixels within %.2f levels of the closed form"
          % (name, e95))
    return e95


def differs(name, image, want):
    e95, _ = error95(image, want)
    check(e95 > 3, "%s: told apart from the closed form (%.1f levels)" % (name, e95))


def shot(name):
    Render(view)
    return u.Image(u.screenshot(view, name))


rep = Show(src, view)
look_down()
names = ["MapScalars", "MultiComponentsMapping", "UseSeparateOpacityArray",
         "OpacityArrayName", "OpacityComponent"]
check(all(rep.GetProperty(n) is not None for n in names),
      "image data's representation has stock Volume's colour-mapping properties")


def both(setup, name, want, stock_bound):
    """Renders with stock Volume and Scan-line Volume under the same
    settings; checks ours against the closed form and stock's against ours."""
    rep.Representation = "Volume"
    setup()
    stock = shot("stock_%s.png" % name)
    rep.Representation = "Scan-line Volume"
    setup()
    ours = shot("scanline_%s.png" % name)
    expect_exact(name, ours, want)
    s95, _ = error95(stock, want)
    u.log("%s: stock Volume's 95th percentile against the closed form: %.2f levels" % (name, s95))
    check(s95 <= stock_bound, "%s: stock Volume agrees within %d levels (%.2f)"
          % (name, stock_bound, s95))
    return ours


# Map Scalars off: direct RGBA.
RGBA_RAMP = [0.0, 0.0, 0.5, 0.0, 255.0, 0.12, 0.5, 0.0]


def direct():
    colour_by(rep, "RGBA", 0, 255, opacity=RGBA_RAMP)
    rep.MapScalars = 0
    rep.MultiComponentsMapping = 0
    rep.UseSeparateOpacityArray = 0


# Stock Volume's opacity over component 3 of unsigned char RGBA does not
# follow the opacity function: measured on 5.11, 0.043 per unit where the
# function gives 0.030 (byte 64) and 0.057 where it gives 0.075 (byte 160),
# so its pixels are up to about 20 levels off; its colours follow.
both(direct, "direct_rgba", closed_rgba, 24)
rep.MapScalars = 1
differs("Map Scalars on again (the colour map)", shot("scanline_rgba_mapped.png"), closed_rgba)


# Multi Components Mapping: component 0 coloured, component 1 for opacity.
def multi():
    # The colour map shows the magnitude: dependent components take
    # component 0 whatever it shows.
    colour_by(rep, "CO", mode="Magnitude", opacity=RAMP)
    rep.MapScalars = 1
    rep.MultiComponentsMapping = 1
    rep.UseSeparateOpacityArray = 0


both(multi, "two_components", closed_separate, 8)
rep.MultiComponentsMapping = 0
differs("Multi Components Mapping off (the magnitude)", shot("scanline_co_magnitude.png"),
        closed_separate)


# Use Separate Opacity Array: "C" coloured, "O" for opacity.


def separate():
    colour_by(rep, "C", opacity=RAMP)
    rep.MultiComponentsMapping = 0
    rep.UseSeparateOpacityArray = 1
    rep.OpacityArrayName = ["POINTS", "O"]
    rep.OpacityComponent = 0


both(separate, "separate_opacity", closed_separate, 8)
rep.UseSeparateOpacityArray = 0
differs("Use Separate Opacity Array off", shot("scanline_separate_off.png"), closed_separate)
Hide(src, view)

# The same on tetrahedra (ours; stock's unstructured Volume logged).
tets = Tetrahedralize(Input=src)
trep = Show(tets, view)
trep.Representation = "Scan-line Volume"
colour_by(trep, "C", opacity=RAMP)
trep.UseSeparateOpacityArray = 1
trep.OpacityArrayName = ["POINTS", "O"]
expect_exact("tetrahedra, separate opacity", shot("scanline_separate_tets.png"), closed_separate)
trep.Representation = "Volume"
colour_by(trep, "C", opacity=RAMP)
trep.UseSeparateOpacityArray = 1
trep.OpacityArrayName = ["POINTS", "O"]
u.log("tetrahedra: stock Volume's 95th percentile against the closed form: %.2f levels"
      % error95(shot("stock_separate_tets.png"), closed_separate)[0])
Hide(tets, view)

# A multiblock: GeometryRepresentation, whose Surface has no opacity array,
# exposes the representation's own.
group = GroupDatasets(Input=[src])
grep_ = Show(group, view)
grep_.Representation = "Scan-line Volume"
check(all(grep_.GetProperty(n) is not None for n in names),
      "a multiblock's representation has the colour-mapping properties too")
colour_by(grep_, "C", opacity=RAMP)
grep_.UseSeparateOpacityArray = 1
grep_.OpacityArrayName = ["POINTS", "O"]
expect_exact("multiblock, separate opacity", shot("scanline_separate_multiblock.png"),
             closed_separate)
colour_by(grep_, "RGBA", 0, 255, opacity=RGBA_RAMP)
grep_.UseSeparateOpacityArray = 0
grep_.MapScalars = 0
expect_exact("multiblock, direct RGBA", shot("scanline_rgba_multiblock.png"), closed_rgba)

# A separate opacity array of another association: an error, nothing drawn.
grep_.MapScalars = 1
colour_by(grep_, "C", opacity=RAMP)
grep_.UseSeparateOpacityArray = 1
grep_.OpacityArrayName = ["CELLS", "O"]
with u.CapturedMessages() as m:
    empty = shot("scanline_separate_wrong_association.png")
covered = sum(1 for p in empty.pixels if max(p) > 8)
check(covered == 0, "an opacity array of another association draws nothing (%d pixels)" % covered)
check("must be of the colour array's kind" in m.text, "... with an error saying why")

u.exit_with("ColourMapping")
