"""ParaView Volume's cropping properties on Scan-line Volume.

UseCropping renders only CroppingOrigin + DataBounds * CroppingScale, as
stock Volume does:
  - on tetrahedra of a Wavelet on [-10, 10]^3 (UseCropping, CroppingOrigin,
    CroppingScale), origin (2, 0, 0) and scale (0.5, 1, 0.7) is the box
    [-3, 7] x [-10, 10] x [-7, 7]: bit for bit the restrict box of those
    corners; with both on, their intersection; off again, the uncropped
    image; a NaN origin is refused with an error and changes nothing;
  - on the image data (ScanlineUseCropping, ScanlineCroppingOrigin,
    ScanlineCroppingScale, beside stock Volume's own), the same crop covers
    stock Volume's box on screen (the covered pixels' bounding box within 3
    pixels on each side; the translucent edges of the two renderers differ
    slightly), with a mean difference under 3 levels, and the uncropped
    image's box is far larger.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scanline_test_utils as u
from paraview.simple import Hide, Render, Show, Tetrahedralize, Wavelet

u.hold_x_display()
u.load_plugin(globals())
check = u.check
ORIGIN, SCALE = [2.0, 0.0, 0.0], [0.5, 1.0, 0.7]
LO, HI = [-3.0, -10.0, -7.0], [7.0, 10.0, 7.0]

view = u.make_view((200, 200))
src = Wavelet()
src.WholeExtent = [-10, 10, -10, 10, -10, 10]


def shoot(name):
    Render(view)
    return u.Image(u.screenshot(view, name))


def screen_box(image, threshold=24):
    """Bounding box (x0, x1, y0, y1) of the pixels that differ from the
    background by more than threshold levels."""
    bg = image.background()
    covered = [i for i, p in enumerate(image.pixels)
               if max(abs(a - b) for a, b in zip(p, bg)) > threshold]
    xs = [i % image.width for i in covered]
    ys = [i // image.width for i in covered]
    return (min(xs), max(xs), min(ys), max(ys)) if covered else None


def box_gap(a, b):
    return max(abs(x - y) for x, y in zip(a, b))


tets = Tetrahedralize(Input=src)
rep = Show(tets, view)
rep.SetRepresentationType("Scan-line Volume")
u.colour_volume(rep, ("POINTS", "RTData"))
view.CameraPosition = [35.0, 25.0, 45.0]
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraViewUp = [0.0, 1.0, 0.0]
view.ResetCamera()
whole = shoot("tets_whole.png")

rep.UseCropping = 1
rep.CroppingOrigin = ORIGIN
rep.CroppingScale = SCALE
cropped = shoot("tets_cropped.png")
rep.UseCropping = 0
rep.UseRestrictBox = 1
rep.RestrictBoxPosition = LO
rep.RestrictBoxScale = [h - l for l, h in zip(LO, HI)]
box = shoot("tets_restrict_box.png")
check(cropped.max_difference(box) == 0, "the crop is the restrict box [%s, %s] bit for bit "
      "(max difference %d)" % (LO, HI, cropped.max_difference(box)))
check(cropped.max_difference(whole) > 30, "the crop cuts the volume (%d levels)"
      % cropped.max_difference(whole))

# Both on: the intersection with the box x in [0, 10].
rep.RestrictBoxPosition = [0.0, -10.0, -10.0]
rep.RestrictBoxScale = [10.0, 20.0, 20.0]
rep.UseCropping = 1
both = shoot("tets_both.png")
rep.UseCropping = 0
rep.RestrictBoxPosition = [0.0, -10.0, -7.0]
rep.RestrictBoxScale = [7.0, 20.0, 14.0]
check(both.max_difference(shoot("tets_intersection.png")) == 0,
      "with the restrict box on too, their intersection")
rep.UseRestrictBox = 0
check(shoot("tets_off.png").max_difference(whole) == 0, "cropping off: the whole volume again")

rep.UseCropping = 1
with u.CapturedMessages() as m:
    rep.CroppingOrigin = [float("nan"), 0.0, 0.0]
    Render(view)
check("CroppingOrigin cannot be NaN" in m.text, "a NaN CroppingOrigin gives an error")
check(u.info3(rep, "CroppingOriginInfo") == ORIGIN, "and the origin is kept")
check(shoot("tets_nan.png").max_difference(cropped) == 0, "the image is the crop's")
Hide(tets, view)

# Image data beside stock Volume: the same crop, the same outline.
irep = Show(src, view)
u.colour_volume(irep, ("POINTS", "RTData"))
irep.Representation = "Volume"
irep.UseCropping = 1
irep.CroppingOrigin = ORIGIN
irep.CroppingScale = SCALE
stock = shoot("stock_cropped.png")
irep.Representation = "Scan-line Volume"
irep.ScanlineUseCropping = 1
irep.ScanlineCroppingOrigin = ORIGIN
irep.ScanlineCroppingScale = SCALE
ours = shoot("scanline_cropped.png")
stock_box, our_box = screen_box(stock), screen_box(ours)
check(stock_box is not None and our_box is not None and box_gap(stock_box, our_box) <= 3,
      "image data: stock Volume's box on screen (%s, stock %s)" % (our_box, stock_box))
check(stock.mean_difference(ours) < 3.0, "image data: mean difference %.2f levels"
      % stock.mean_difference(ours))
irep.ScanlineUseCropping = 0
whole_box = screen_box(shoot("scanline_uncropped.png"))
check(box_gap(whole_box, our_box) > 20, "image data: uncropped, the box is far larger (%s)"
      % (whole_box,))

u.exit_with("TestScanlineVolumeCropping")
