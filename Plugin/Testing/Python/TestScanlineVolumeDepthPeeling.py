"""Translucent geometry of other representations and the volume in depth
order (the view's Depth Peeling For Volumes, on by default), against a
closed form and against ParaView's own Volume in the same peeling.

1. A closed form. An image on [-12, 12]^3 of constant S, coloured
   (1, 0.5, 0.25) at opacity A per unit (unit distance 1), with unlit
   Plane sources across it, looked at straight down -z in parallel
   projection over black: inside the box each pixel is the volume's slabs
   between the planes and the planes themselves, composited front to back.
   Scenes: a translucent plane inside the volume; two translucent planes
   inside and an opaque one behind them; a translucent plane in front of
   the volume. Scan-line Volume is within 2 levels of the closed form in
   95% of the pixels; so is stock Volume (its error is logged). With the
   view's peeling for volumes off, the volume is drawn over the translucent
   planes, more than 8 levels off (the test can fail). The same data as
   tetrahedra (one merged unstructured grid) are within 2 levels too; stock
   Volume's unstructured mapper, which takes no part in the peeling, is
   logged.
2. Against stock Volume, on the Wavelet's RTData in perspective: a contour
   at opacity 0.4 inside the volume; two translucent slices crossing it; a
   translucent sphere in front of it; an opaque box and the translucent
   contour together. The baseline is the two renderers' difference on the
   volume alone (their sampling differs). With the geometry, Scan-line
   Volume stays within the baseline's 95th percentile plus 3 levels of
   stock Volume, and much closer to it than when drawn without peeling.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scanline_test_utils as u
from paraview.simple import (Box, ColorBy, Contour, GetColorTransferFunction,
                             GetOpacityTransferFunction, Hide, Plane, Render, Show, Slice, Sphere,
                             Tetrahedralize, Wavelet, XMLImageDataReader)

u.hold_x_display()
u.load_plugin(globals())
check = u.check
N, SCALE = 120, 14.0
A = 0.03
COLOUR = (1.0, 0.5, 0.25)


def write_box(path):
    from vtkmodules.vtkCommonCore import vtkFloatArray
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkIOXML import vtkXMLImageDataWriter
    im = vtkImageData()
    im.SetExtent(-12, 12, -12, 12, -12, 12)
    s = vtkFloatArray()
    s.SetName("S")
    for _ in range(25 ** 3):
        s.InsertNextValue(0.5)
    im.GetPointData().AddArray(s)
    w = vtkXMLImageDataWriter()
    w.SetFileName(path)
    w.SetInputData(im)
    w.Write()


def percentile95(values):
    values = sorted(values)
    return values[int(0.95 * (len(values) - 1))] if values else 1e9


def shot(view, name):
    Render(view)
    return u.Image(u.screenshot(view, name))


def unlit(rep, rgb, opacity):
    rep.ColorArrayName = ["POINTS", ""]  # solid colour
    rep.AmbientColor = list(rgb)
    rep.DiffuseColor = list(rgb)
    rep.Ambient = 1.0
    rep.Diffuse = 0.0
    rep.Specular = 0.0
    rep.Opacity = opacity


# --- 1. the closed form ---------------------------------------------------
path = u.output_path("depth_peeling_box.vti")
write_box(path)
box = XMLImageDataReader(FileName=[path])
box.PointArrayStatus = ["S"]
view = u.make_view((N, N))
check(view.DepthPeeling == 1 and view.DepthPeelingForVolumes == 1,
      "the view peels translucent geometry and volumes (ParaView's defaults)")
tets = Tetrahedralize(Input=box)
rep = Show(box, view)
u.look_down(view, SCALE)


def box_colours(rep):
    ColorBy(rep, ("POINTS", "S"))
    lut = GetColorTransferFunction("S")
    lut.AutomaticRescaleRangeMode = "Never"
    lut.RGBPoints = [0.0] + list(COLOUR) + [1.0] + list(COLOUR)
    GetOpacityTransferFunction("S").Points = [0.0, A, 0.5, 0.0, 1.0, A, 0.5, 0.0]
    rep.ScalarOpacityUnitDistance = 1.0
    if rep.GetProperty("ScanlineScalarOpacityUnitDistance") is not None:
        rep.ScanlineScalarOpacityUnitDistance = 1.0


def closed(planes):
    """The pixel inside the box: slabs of the volume and the planes (z,
    rgb, opacity), front (high z) to back."""
    C, T, top = [0.0, 0.0, 0.0], 1.0, 1e9

    def add(rgb, alpha):
        nonlocal T
        for k in range(3):
            C[k] += T * alpha * rgb[k]
        T *= 1 - alpha

    def slab(a, b):
        return 1 - (1 - A) ** max(0.0, min(a, 12.0) - max(b, -12.0))

    for z, rgb, opacity in sorted(planes, key=lambda p: -p[0]):
        add(COLOUR, slab(top, z))
        add(rgb, opacity)
        top = z
        if opacity >= 1:
            return C
    add(COLOUR, slab(top, -1e9))
    return C


def closed_error(image, want):
    e = []
    for j in range(N):
        for i in range(N):
            x = (i + 0.5 - N / 2) / (N / 2) * SCALE
            y = (j + 0.5 - N / 2) / (N / 2) * SCALE
            if max(abs(x), abs(y)) > 11.5:
                continue
            p = image.pixels[j * N + i]
            e.append(max(abs(p[c] - 255 * want[c]) for c in range(3)))
    return percentile95(e), len(e)


SCENES = {
    "a translucent plane inside": [(0.0, (1.0, 0.0, 0.0), 0.4)],
    "two translucent planes and an opaque one": [(6.0, (1.0, 0.0, 0.0), 0.4),
                                                 (-1.0, (0.0, 1.0, 0.0), 0.3),
                                                 (-7.0, (0.0, 0.0, 1.0), 1.0)],
    "a translucent plane in front": [(16.0, (0.0, 1.0, 1.0), 0.5)],
}
for what, planes in SCENES.items():
    shown = []
    for z, rgb, opacity in planes:
        p = Plane(Origin=[-15.0, -15.0, z], Point1=[15.0, -15.0, z], Point2=[-15.0, 15.0, z])
        prep = Show(p, view)
        unlit(prep, rgb, opacity)
        shown.append(p)
    want = closed(planes)
    tag = what.replace(" ", "_")
    rep.Representation = "Scan-line Volume"
    box_colours(rep)
    with u.CapturedMessages() as m:
        e95, n = closed_error(shot(view, "ours_%s.png" % tag), want)
    check(n > 0.5 * N * N, "%s: %d pixels inside the box" % (what, n))
    check(e95 <= 2.0, "%s: Scan-line Volume within %.2f levels of the closed form in 95%% of "
          "pixels" % (what, e95))
    check("rror" not in m.text, "%s: no error (%r)" % (what, m.text[:300]))
    view.DepthPeelingForVolumes = 0
    off95, _ = closed_error(shot(view, "ours_unpeeled_%s.png" % tag), want)
    view.DepthPeelingForVolumes = 1
    check(off95 > 8.0, "%s: drawn without peeling for volumes it is %.1f levels off (the "
          "test can tell)" % (what, off95))
    rep.Representation = "Volume"
    box_colours(rep)
    s95, _ = closed_error(shot(view, "stock_%s.png" % tag), want)
    u.log("%s: stock Volume's 95th percentile against the closed form: %.2f levels" % (what, s95))
    check(s95 <= 3.0, "%s: stock Volume agrees with the closed form too (%.2f)" % (what, s95))
    # The same data as tetrahedra (merged into one unstructured grid, as a
    # CFD user's would be): ours alike; stock Volume's unstructured mapper
    # is logged (it takes no part in the peeling).
    trep = Show(tets, view)
    Hide(box, view)
    trep.Representation = "Scan-line Volume"
    box_colours(trep)
    t95, _ = closed_error(shot(view, "ours_tets_%s.png" % tag), want)
    check(t95 <= 2.0, "%s, tetrahedra: Scan-line Volume within %.2f levels of the closed form"
          % (what, t95))
    trep.Representation = "Volume"
    box_colours(trep)
    st95, _ = closed_error(shot(view, "stock_tets_%s.png" % tag), want)
    u.log("%s, tetrahedra: stock Volume's 95th percentile against the closed form: %.2f levels"
          % (what, st95))
    Hide(tets, view)
    Show(box, view)
    for p in shown:
        Hide(p, view)
Hide(box, view)

# --- 2. against stock Volume on RTData -----------------------------------
view2 = u.make_view((N, N))
wavelet = Wavelet()
wavelet.WholeExtent = [-10, 10, -10, 10, -10, 10]
wrep = Show(wavelet, view2)
Render(view2)
view2.CameraPosition = [28.0, 18.0, 52.0]
view2.CameraFocalPoint = [0.0, 0.0, 0.0]
view2.CameraViewUp = [0.0, 1.0, 0.0]
view2.CameraViewAngle = 30.0
contour = Contour(Input=wavelet, ContourBy=["POINTS", "RTData"], Isosurfaces=[190.0])
slice_x = Slice(Input=wavelet)
slice_x.SliceType.Origin = [0.0, 0.0, 0.0]
slice_x.SliceType.Normal = [1.0, 0.0, 0.0]
slice_y = Slice(Input=wavelet)
slice_y.SliceType.Origin = [0.0, 0.0, 0.0]
slice_y.SliceType.Normal = [0.0, 1.0, 0.0]
front = Sphere(Center=[7.0, 4.5, 13.0], Radius=5.0, ThetaResolution=48, PhiResolution=48)
opaque = Box(XLength=6.0, YLength=6.0, ZLength=6.0, Center=[0.0, -2.0, 0.0])


def render_both(name):
    images = {}
    for representation, key in (("Scan-line Volume", "ours"), ("Volume", "stock")):
        wrep.Representation = representation
        u.colour_volume(wrep, ("POINTS", "RTData"))
        images[key] = shot(view2, "%s_%s.png" % (key, name))
    return images


def differences(a, b):
    return [max(abs(p[c] - q[c]) for c in range(3)) for p, q in zip(a.pixels, b.pixels)]


base = render_both("volume_alone")
base95 = percentile95(differences(base["ours"], base["stock"]))
u.log("the volume alone: Scan-line Volume and stock Volume 95th percentile %.2f levels apart"
      % base95)
GEOMETRY = {
    "a contour at opacity 0.4 inside": [(contour, (1.0, 1.0, 1.0), 0.4)],
    "two translucent slices crossing": [(slice_x, (1.0, 0.2, 0.2), 0.5),
                                        (slice_y, (0.2, 0.4, 1.0), 0.5)],
    "a translucent sphere in front": [(front, (0.2, 1.0, 0.4), 0.4)],
    "an opaque box and a translucent contour": [(opaque, (0.9, 0.9, 0.2), 1.0),
                                                (contour, (1.0, 1.0, 1.0), 0.4)],
}
for what, items in GEOMETRY.items():
    for source, rgb, opacity in items:
        unlit(Show(source, view2), rgb, opacity)
    tag = what.replace(" ", "_")
    with u.CapturedMessages() as m:
        images = render_both(tag)
    d95 = percentile95(differences(images["ours"], images["stock"]))
    check(d95 <= base95 + 3.0, "%s: Scan-line Volume within %.2f levels of stock Volume in 95%% "
          "of pixels (volume alone: %.2f)" % (what, d95, base95))
    check("rror" not in m.text, "%s: no error (%r)" % (what, m.text[:300]))
    view2.DepthPeelingForVolumes = 0
    wrep.Representation = "Scan-line Volume"
    unpeeled = shot(view2, "ours_unpeeled_%s.png" % tag)
    view2.DepthPeelingForVolumes = 1
    if not any(o >= 1 for _, _, o in items) or len(items) > 1:
        off = sum(differences(unpeeled, images["stock"])) / float(N * N)
        on = sum(differences(images["ours"], images["stock"])) / float(N * N)
        check(off > 2 * on + 0.5, "%s: without peeling %.2f levels from stock Volume on average, "
              "with it %.2f" % (what, off, on))
    for source, _, _ in items:
        Hide(source, view2)

u.exit_with("DepthPeeling")
