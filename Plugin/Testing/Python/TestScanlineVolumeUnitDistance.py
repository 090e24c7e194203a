"""A refused Scalar Opacity Unit Distance does not stay in the property.

0, -1, NaN and infinity are not a unit distance. Scan-line Volume refuses
them with an error, and the property goes back to the value in use, so the
panel, pvpython and a saved state show what the renderer uses. Checked on
the two ways the property is exposed: ScalarOpacityUnitDistance on a mixed
multiblock (GeometryRepresentation) and ScanlineScalarOpacityUnitDistance
where ParaView's Volume owns ScalarOpacityUnitDistance (structured grids).
The image after each refused value equals the image before it.
"""
import math
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scanline_test_utils as u
from paraview.simple import *

u.load_plugin(globals())
check = u.check

view = u.make_view((200, 200))
demo = ScanlineOverlapDemo()
demo.Resolution = 9
single = ScanlineOverlapDemo()
single.Mode = "Single"
single.Resolution = 9
mixed = GroupDatasets(Input=[demo, Tetrahedralize(Input=single)])
cases = [(demo, "StructuredGridRepresentation", "ScanlineScalarOpacityUnitDistance"),
         (mixed, "GeometryRepresentation", "ScalarOpacityUnitDistance")]

for src, xml_name, prop in cases:
    rep = Show(src, view)
    check(rep.GetXMLName() == xml_name, "%s shown with %s" % (prop, rep.GetXMLName()))
    rep.SetRepresentationType("Scan-line Volume")
    u.colour_volume(rep)
    view.ResetCamera()
    setattr(rep, prop, 0.25)
    Render(view)
    before = u.Image(u.screenshot(view, "%s_before.png" % xml_name))
    for bad in (0.0, -1.0, float("nan"), float("inf")):
        with u.CapturedMessages() as m:
            setattr(rep, prop, bad)
            Render(view)
        check("must be a positive number" in m.text, "%s = %r: refused with an error" % (prop, bad))
        value = getattr(rep, prop)
        check(value == 0.25, "%s = %r: the property went back to 0.25 (reads %r)"
              % (prop, bad, value))
        img = u.Image(u.screenshot(view, "%s_after_%s.png" % (xml_name, bad)))
        check(img.max_difference(before) == 0, "%s = %r: the image is unchanged" % (prop, bad))
    state = u.output_path("%s.pvsm" % xml_name)
    SaveState(state)
    with open(state) as f:
        text = f.read()
    saved = re.search(r'name="%s"[^>]*>\s*<Element index="0" value="([^"]+)"' % prop, text)
    check(saved is not None and float(saved.group(1)) == 0.25,
          "the saved state holds %s = 0.25 (%s)" % (prop, saved.group(1) if saved else "absent"))
    setattr(rep, prop, 0.5)
    check(getattr(rep, prop) == 0.5, "%s = 0.5 is taken" % prop)
    Hide(src, view)

u.exit_with("TestScanlineVolumeUnitDistance")
