"""Scan-line Volume on polygonal data says why it draws nothing.

ParaView offers every representation type of a composite representation,
so 'Scan-line Volume' is in the list for a Sphere or a Slice too. There is
no volume to render there: nothing may be drawn (no grey surface that
ignores the colour array), and one warning must say why. Polygonal blocks
beside a volume are still drawn as embedded surfaces.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scanline_test_utils as u
from paraview.simple import *

u.load_plugin(globals())
check = u.check

view = u.make_view((200, 200))
wavelet = Wavelet()
wavelet.WholeExtent = [-8, 8, -8, 8, -8, 8]
sources = [("sphere", Elevation(Input=Sphere())), ("slice", Slice(Input=wavelet))]
for name, src in sources:
    rep = Show(src, view)
    view.ResetCamera()
    with u.CapturedMessages() as m:
        rep.SetRepresentationType("Scan-line Volume")
        Render(view)
    img = u.Image(u.screenshot(view, name + ".png"))
    check(img.stats()["foreground_fraction"] == 0, "%s: nothing is drawn" % name)
    check("only polygonal data" in m.text, "%s: a warning says why" % name)
    check(m.text.count("only polygonal data") == 1, "%s: said once" % name)
    with u.CapturedMessages() as m:
        Render(view)
    check("only polygonal data" not in m.text, "%s: not repeated every frame" % name)
    Hide(src, view)

# Embedded beside a volume, a polygonal block is still drawn.
demo = ScanlineOverlapDemo()
demo.Resolution = 9
demo.EmbeddedSurface = 1
rep = Show(demo, view)
rep.SetRepresentationType("Scan-line Volume")
u.colour_volume(rep)
view.ResetCamera()
with u.CapturedMessages() as m:
    Render(view)
check("only polygonal data" not in m.text, "a volume with a surface block draws, no warning")
u.check_volume_image(u.screenshot(view, "embedded.png"), "volume with an embedded surface")
u.exit_with("TestScanlineVolumePolyData")
