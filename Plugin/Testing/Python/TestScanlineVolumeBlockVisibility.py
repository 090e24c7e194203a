"""The Multiblock Inspector's block visibility and opacity act on Scan-line Volume.

Hiding blocks (BlockSelectors) must draw exactly what ExtractBlock of the
remaining blocks draws, for each representation that offers Scan-line
Volume for multiblocks: structured (the overset demo), unstructured
(tetrahedralized) and mixed (GeometryRepresentation). A block opacity of 0
hides a block too; hiding every block draws nothing, silently; showing all
again gives the first image back. Block colour and opacity apply to an
embedded surface block.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scanline_test_utils as u
from paraview.simple import *

u.load_plugin(globals())
check = u.check

view = u.make_view((240, 240))
demo = ScanlineOverlapDemo()
demo.Resolution = 11
single = ScanlineOverlapDemo()
single.Mode = "Single"
single.Resolution = 9
# Beside the demo, not inside it: the single grid holds the demo's own field,
# so where the two overlap hiding one would hardly show.
beside = Transform(Input=single)
beside.Transform.Translate = [2.2, 0.0, 0.0]
cases = [
    ("structured", demo, ["/Root/grid0", "/Root/grid2"], "/Root/grid1"),
    ("unstructured", Tetrahedralize(Input=demo), ["/Root/grid0", "/Root/grid2"], "/Root/grid1"),
    ("mixed", GroupDatasets(Input=[demo, Tetrahedralize(Input=beside)]),
     ["/Root/ScanlineOverlapDemo1"], "/Root/Tetrahedralize3"),
]


lut = None


def scanline(src):
    """src as Scan-line Volume, coloured by Field with one fixed colour and
    opacity map (set up on the first call, then never rescaled)."""
    global lut
    rep = Show(src, view)
    rep.SetRepresentationType("Scan-line Volume")
    if lut is None:
        lut, _ = u.colour_volume(rep)
        lut.AutomaticRescaleRangeMode = "Never"
    else:
        ColorBy(rep, ("POINTS", "Field"))
    # The default follows each input's cell size: one value for all.
    rep.ScalarOpacityUnitDistance = 0.3
    return rep


camera = None


def shoot(name):
    """A screenshot from the camera of the first one (Show may move it)."""
    global camera
    if camera is None:
        view.ResetCamera()
        camera = (list(view.CameraPosition), list(view.CameraFocalPoint),
                  list(view.CameraViewUp), view.CameraViewAngle)
    view.CameraPosition, view.CameraFocalPoint, view.CameraViewUp, view.CameraViewAngle = camera
    return u.screenshot(view, name)


for name, src, keep, hide in cases:
    src.UpdatePipeline()
    if name == "mixed":  # GroupDatasets names its blocks after its inputs
        h = src.GetDataInformation().DataInformation.GetHierarchy()
        children = [h.GetNodePath(c) for c in h.GetChildNodes(0, False)]
        u.log("mixed blocks: %s" % children)
        keep, hide = children[:1], children[1]
    rep = scanline(src)
    # The session's very first frame differs from the next by up to 2 levels
    # (measured, not yet explained; logged): the baseline is the second.
    first = u.check_volume_image(shoot("%s_all.png" % name), "%s, all blocks" % name)
    full = u.Image(shoot("%s_all_second.png" % name))
    u.log("  %s: the first frame against the second: max difference %d"
          % (name, first.max_difference(full)))
    rep.BlockSelectors = keep
    with u.CapturedMessages() as m:
        Render(view)
    check("rror" not in m.text and "arning" not in m.text,
          "%s: hiding a block prints nothing" % name)
    hidden = u.Image(shoot("%s_hidden.png" % name))
    Hide(src, view)

    ref = ExtractBlock(Input=src, Selectors=keep)
    rrep = scanline(ref)
    expected = u.Image(shoot("%s_extract.png" % name))
    Hide(ref, view)
    Show(src, view)
    check(hidden.max_difference(expected) <= 1,
          "%s: hiding %s draws what ExtractBlock of %s draws (max difference %d)"
          % (name, hide, keep, hidden.max_difference(expected)))
    check(hidden.max_difference(full) > 8, "%s: hiding a block changes the image" % name)

    rep.BlockSelectors = ["/"]
    rep.BlockOpacities = [hide, "0"]
    Render(view)
    zero = u.Image(shoot("%s_opacity0.png" % name))
    check(zero.max_difference(expected) <= 1,
          "%s: block opacity 0 hides the block (max difference %d)"
          % (name, zero.max_difference(expected)))
    rep.BlockOpacities = []

    rep.BlockSelectors = []
    with u.CapturedMessages() as m:
        Render(view)
    none = u.Image(shoot("%s_none.png" % name))
    check(none.stats()["foreground_fraction"] == 0, "%s: no block selected draws nothing" % name)
    check("arning" not in m.text and "rror" not in m.text, "%s: ... silently" % name)

    rep.BlockSelectors = ["/"]
    Render(view)
    again = u.Image(shoot("%s_all_again.png" % name))
    check(again.max_difference(full) == 0, "%s: showing all blocks again restores the image (max difference %d)"
          % (name, again.max_difference(full)))
    Hide(src, view)

# An embedded surface block without the colour array (a sphere) takes its
# colour and opacity from the inspector.
sphere = Sphere(Radius=0.35, ThetaResolution=24, PhiResolution=24)
with_surface = GroupDatasets(Input=[demo, sphere])
with_surface.UpdatePipeline()
h = with_surface.GetDataInformation().DataInformation.GetHierarchy()
surface_block = [h.GetNodePath(c) for c in h.GetChildNodes(0, False)][1]
rep = scanline(with_surface)
base = u.Image(shoot("surface_base.png"))
rep.BlockColors = [surface_block, "1", "0", "0"]
Render(view)
red = u.Image(shoot("surface_red.png"))
check(red.max_difference(base) > 8, "a block colour changes the surface block %s" % surface_block)
rep.BlockOpacities = [surface_block, "0.2"]
Render(view)
faint = u.Image(shoot("surface_faint.png"))
check(faint.max_difference(red) > 8, "a block opacity changes the surface block")
rep.BlockColors = []
rep.BlockOpacities = []
Render(view)
check(u.Image(shoot("surface_reset.png")).max_difference(base) == 0,
      "removing the block colour and opacity restores the image")
u.exit_with("TestScanlineVolumeBlockVisibility")
