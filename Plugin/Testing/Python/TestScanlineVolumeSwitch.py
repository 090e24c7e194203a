"""(b) Switch the representation of the demo source back and forth between
'Surface', 'Scan-line Volume' and 'Volume' (and Outline, Hide/Show, Delete),
rendering after each switch; the Scan-line images must be non-empty, the
other types must not show the Scan-line volume, and nothing may crash.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scanline_test_utils as u
from paraview.simple import *

u.load_plugin(globals())
check = u.check

view = u.make_view((300, 300))
src = ScanlineOverlapDemo()
src.Resolution = 13
rep = Show(src, view)
u.colour_volume(rep)
view.ResetCamera()
renderer = view.GetClientSideObject().GetRenderer()

sequence = ["Surface", "Scan-line Volume", "Volume", "Scan-line Volume", "Surface",
            "Volume", "Scan-line Volume", "Outline", "Scan-line Volume", "Surface"] * 2
images = {}
for step, kind in enumerate(sequence):
    rep.SetRepresentationType(kind)
    Render(view)
    check(rep.Representation == kind, "step %d: representation is %s" % (step, kind))
    check(renderer.GetUseDepthPeelingForVolumes() == bool(view.DepthPeelingForVolumes),
          "step %d: the view's DepthPeelingForVolumes setting is intact after the render" % step)
    path = u.screenshot(view, "switch_%02d_%s.png" % (step, kind.replace(" ", "_")))
    if kind == "Scan-line Volume":
        images.setdefault(kind, []).append(u.check_volume_image(path, "step %d %s" % (step, kind)))
    else:
        images.setdefault(kind, []).append(u.Image(path))

scan = images["Scan-line Volume"]
check(all(img.max_difference(scan[0]) <= 2 for img in scan),
      "every Scan-line Volume render gives the same image")
for other in ("Surface", "Volume", "Outline"):
    check(images[other][0].mean_difference(scan[0]) > 1.0,
          "%s does not look like the Scan-line Volume (no stale volume drawn)" % other)

# Hide, show, change the data, delete and show again while Scan-line is active.
rep.SetRepresentationType("Scan-line Volume")
Hide(src, view)
Render(view)
hidden = u.Image(u.screenshot(view, "switch_hidden.png"))
check(hidden.stats()["foreground_fraction"] < 0.001, "hidden: nothing drawn")
Show(src, view)
Render(view)
u.check_volume_image(u.screenshot(view, "switch_shown_again.png"), "shown again")
src.Resolution = 9
Render(view)
u.check_volume_image(u.screenshot(view, "switch_new_data.png"), "after changing the data")
src.Mode = "Single"
Render(view)
u.check_volume_image(u.screenshot(view, "switch_single.png"), "mode Single")
Delete(rep)
del rep
Render(view)
check(renderer.GetUseDepthPeelingForVolumes() == bool(view.DepthPeelingForVolumes),
      "after Delete the view's DepthPeelingForVolumes setting is intact")
rep = Show(src, view)
rep.SetRepresentationType("Scan-line Volume")
u.colour_volume(rep)
Render(view)
u.check_volume_image(u.screenshot(view, "switch_recreated.png"), "representation re-created")

# Two Scan-line representations in one view, then one of them removed.
src2 = ScanlineOverlapDemo()
src2.Resolution = 9
tr = Transform(Input=src2)
tr.Transform.Translate = [2.5, 0, 0]
rep2 = Show(tr, view)
rep2.SetRepresentationType("Scan-line Volume")
u.colour_volume(rep2)
view.ResetCamera()
Render(view)
u.check_volume_image(u.screenshot(view, "switch_two.png"), "two Scan-line representations")
Hide(tr, view)
Render(view)
u.check_volume_image(u.screenshot(view, "switch_one_left.png"), "one left after hiding the other")
check(renderer.GetUseDepthPeelingForVolumes() == bool(view.DepthPeelingForVolumes),
      "two representations: the view's DepthPeelingForVolumes setting is intact")

u.exit_with("TestScanlineVolumeSwitch")
