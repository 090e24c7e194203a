"""(c) Incorrect property values: out-of-range sample distances are clamped
(negative ImageSampleDistance -> 1), NaN and non-positive values are refused
with an error, an unknown or wrongly associated ColorArrayName gives a clear
error naming the array, solid colouring a warning; nothing crashes and the
representation renders again once the values are fixed.
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scanline_test_utils as u
from paraview.simple import *

u.load_plugin(globals())
check = u.check
info = u.info

view = u.make_view((300, 300))
src = ScanlineOverlapDemo()
src.Resolution = 11
rep = Show(src, view)
rep.SetRepresentationType("Scan-line Volume")
u.colour_volume(rep)
view.ResetCamera()
Render(view)
good = u.check_volume_image(u.screenshot(view, "bad_reference.png"), "reference")

u.log("ImageSampleDistance = -3")
rep.ImageSampleDistance = -3
Render(view)
check(info(rep, "ImageSampleDistanceInfo") == 1.0,
      "negative ImageSampleDistance clamped to 1 (got %g)" % info(rep, "ImageSampleDistanceInfo"))
check(info(rep, "LastRenderImageSampleDistance") == 1.0, "the render used 1")
img = u.check_volume_image(u.screenshot(view, "bad_isd_negative.png"), "ImageSampleDistance -3")
check(img.max_difference(good) <= 2, "clamped render equals the ImageSampleDistance 1 render")

u.log("ImageSampleDistance = 1000")
rep.ImageSampleDistance = 1000
Render(view)
check(info(rep, "ImageSampleDistanceInfo") == 32.0, "ImageSampleDistance 1000 clamped to 32")

u.log("ImageSampleDistance = NaN")
rep.ImageSampleDistance = 2
with u.CapturedMessages() as m:
    rep.ImageSampleDistance = float("nan")
    Render(view)
check("ImageSampleDistance cannot be NaN" in m.text, "NaN ImageSampleDistance gives an error")
check(info(rep, "ImageSampleDistanceInfo") == 2.0, "NaN ImageSampleDistance kept the previous value 2")
rep.ImageSampleDistance = 1

u.log("InteractiveImageSampleDistance = 0, then 99")
rep.InteractiveImageSampleDistance = 0
view.SMProxy.InteractiveRender()
check(info(rep, "LastRenderImageSampleDistance") == 1.0,
      "InteractiveImageSampleDistance 0 clamped to 1 (interactive render at 1)")
rep.InteractiveImageSampleDistance = 99
view.SMProxy.InteractiveRender()
check(info(rep, "LastRenderImageSampleDistance") == 32.0,
      "InteractiveImageSampleDistance 99 clamped to 32")
rep.InteractiveImageSampleDistance = 4
Render(view)

u.log("EarlyTerminationOpacity = 7 and -1 (clamped), ScalarOpacityUnitDistance = -1 (refused)")
rep.EarlyTerminationOpacity = 7
Render(view)
u.check_volume_image(u.screenshot(view, "bad_eto_7.png"), "EarlyTerminationOpacity 7")
rep.EarlyTerminationOpacity = -1
Render(view)  # terminates every ray at once: may be empty, must not crash
rep.EarlyTerminationOpacity = 0.99
with u.CapturedMessages() as m:
    rep.ScalarOpacityUnitDistance = -1.0
    Render(view)
check("ScalarOpacityUnitDistance must be a positive number" in m.text,
      "negative ScalarOpacityUnitDistance gives an error")
rep.ScalarOpacityUnitDistance = 0.15

u.log("ColorArrayName = ['POINTS', 'NoSuchArray']")
with u.CapturedMessages() as m:
    rep.ColorArrayName = ["POINTS", "NoSuchArray"]
    Render(view)
    Render(view)  # reported once, not per frame
check("no block of the input has the point array 'NoSuchArray'" in m.text,
      "unknown colour array: the error names it")
check("'Field'" in m.text, "unknown colour array: the error lists the arrays there are")
check(m.text.count("NoSuchArray") == 1, "unknown colour array: reported once, not per frame")
empty = u.Image(u.screenshot(view, "bad_unknown_array.png"))
check(empty.stats()["foreground_fraction"] < 0.001, "unknown colour array: nothing drawn")

u.log("ColorArrayName = ['CELLS', 'Field'] (a point array)")
with u.CapturedMessages() as m:
    rep.ColorArrayName = ["CELLS", "Field"]
    Render(view)
check("no block of the input has the cell array 'Field'" in m.text,
      "point array asked as cell data: the error says so")
check("cell arrays: 'CellField'" in m.text, "the error lists the cell arrays")

u.log("solid colour (no array)")
with u.CapturedMessages() as m:
    ColorBy(rep, None)
    Render(view)
check("no colour array is selected" in m.text, "solid colouring gives a warning")

u.log("fixed again")
u.colour_volume(rep)
Render(view)
fixed = u.check_volume_image(u.screenshot(view, "bad_fixed.png"), "after fixing the values")

u.log("IntegrationMethod: clamped, and each method renders")
rep.IntegrationMethod = 7
Render(view)
check(info(rep, "IntegrationMethodInfo") == 2, "IntegrationMethod 7 clamped to 2 (Subdivided)")
rep.Subdivisions = 0  # clamped to 1: Subdivided then equals Homogeneous
rep.PreIntegrationTableSize = 3  # clamped to 16
for method in (1, 2, 0):
    rep.IntegrationMethod = method
    Render(view)
    check(info(rep, "IntegrationMethodInfo") == method, "IntegrationMethod %d in effect" % method)
    img = u.check_volume_image(u.screenshot(view, "integration_%d.png" % method),
                               "IntegrationMethod %d" % method)
    # The same field and transfer function; `fixed` used the default,
    # Pre-integrated with a 256^2 table. Measured: with the clamped 16^2
    # table it differs by 1 level; Homogeneous (and one Subdivided step,
    # which is Homogeneous) by up to 45 levels at 256^2 (the segments are
    # long, the transfer function is not linear).
    limit = 3 if method == 1 else 64
    check(img.max_difference(fixed) <= limit,
          "method %d: at most %d levels from the default, Pre-integrated (%d)"
          % (method, limit, img.max_difference(fixed)))
    if method == 0:
        check(img.max_difference(fixed) > 0, "Homogeneous is not the default's image")
rep.Subdivisions = 8
rep.PreIntegrationTableSize = 256

u.log("QuadSplit: 2 or 4")
rep.QuadSplit = 4
Render(view)
check(info(rep, "QuadSplitInfo") == 4, "QuadSplit 4 in effect")
u.check_volume_image(u.screenshot(view, "quad_split_4.png"), "QuadSplit 4")
rep.QuadSplit = 2
Render(view)
check(info(rep, "QuadSplitInfo") == 2, "QuadSplit back to 2")

u.log("BlendMode: clamped, and each mode renders its own image")
composite = u.check_volume_image(u.screenshot(view, "blend_before.png"), "before BlendMode")
rep.BlendMode = 9
Render(view)
check(info(rep, "BlendModeInfo") == 6, "BlendMode 9 clamped to 6 (Slice)")
for mode in (1, 2, 3, 4):
    rep.BlendMode = mode
    Render(view)
    check(info(rep, "BlendModeInfo") == mode, "BlendMode %d in effect" % mode)
    img = u.check_volume_image(u.screenshot(view, "blend_%d.png" % mode), "BlendMode %d" % mode,
                               min_colours=2, min_std=0.5)
    check(img.max_difference(composite) > 8, "BlendMode %d is not the composite image (%d levels)"
          % (mode, img.max_difference(composite)))
rep.BlendMode = 0
Render(view)
check(u.check_volume_image(u.screenshot(view, "blend_0.png"), "BlendMode 0")
      .max_difference(composite) == 0, "back to Composite: the same image")

u.log("a block without the array")
other = ScanlineOverlapDemo()
other.Mode = "Single"
other.Resolution = 5
calc = Calculator(Input=other)
calc.ResultArrayName = "Other"
calc.Function = "coordsX"
renamed = PassArrays(Input=calc)
renamed.PointDataArrays = ["Other"]
renamed.CellDataArrays = []
group = GroupDatasets(Input=[src, renamed])
Hide(src, view)
grep = Show(group, view)
grep.SetRepresentationType("Scan-line Volume")
with u.CapturedMessages() as m:
    u.colour_volume(grep)
    Render(view)
check("lack the point array 'Field'" in m.text, "a block without the array gives a warning")
u.check_volume_image(u.screenshot(view, "bad_partial_array.png"), "the other blocks still render")

u.exit_with("TestScanlineVolumeBadProperties")
