"""Switching to Scan-line Volume picks a point array, as ParaView's Volume does.

A multiblock coloured by block (vtkBlockColors, a field array) or by solid
colour has no scalars to volume render. Switching it from solid colour to
'Volume' colours it by its first point array; switching to 'Scan-line
Volume' must do the same, from block colours too
(and draw the volume, with no error), whichever way the switch is made:
SetRepresentationType (the panel's selector) or the property itself. An
array the user chose is kept.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scanline_test_utils as u
from paraview.simple import *

u.load_plugin(globals())
check = u.check

view = u.make_view((200, 200))
demo = ScanlineOverlapDemo()
demo.Resolution = 9
calc = Calculator(Input=demo)
calc.ResultArrayName = "Other"
calc.Function = "coordsX"


def colour_by(rep, how):
    if how == "block colours":
        ColorBy(rep, ("FIELD", "vtkBlockColors"))
    elif how == "solid colour":
        ColorBy(rep, None)


rep = Show(calc, view)
view.ResetCamera()
for how in ("block colours", "solid colour"):
    for switch in ("SetRepresentationType", "property"):
        for kind in ("Volume", "Scan-line Volume"):
            rep.SetRepresentationType("Surface")
            colour_by(rep, how)
            check(rep.ColorArrayName[1] in ("", "vtkBlockColors"), "%s: set up" % how)
            with u.CapturedMessages() as m:
                if switch == "SetRepresentationType":
                    rep.SetRepresentationType(kind)
                else:
                    rep.Representation = kind
                Render(view)
            picked = list(rep.ColorArrayName)
            what = "%s, %s via %s" % (how, kind, switch)
            if kind == "Volume" and (switch == "property" or how == "block colours"):
                continue  # stock ParaView picks only there, and only for solid colour
            check(picked == ["POINTS", "Field"], "%s: coloured by the first point array (%s)"
                  % (what, picked))
            if kind == "Scan-line Volume":
                check("rror" not in m.text, "%s: no error" % what)
                u.check_volume_image(u.screenshot(view, "pick_%s_%s.png" % (how[:5], switch)),
                                     what, min_fraction=0.05, min_colours=10)

# A point array the user chose stays chosen.
rep.SetRepresentationType("Surface")
ColorBy(rep, ("POINTS", "Other"))
rep.SetRepresentationType("Scan-line Volume")
check(list(rep.ColorArrayName) == ["POINTS", "Other"], "a chosen array is kept")
u.exit_with("TestScanlineVolumePickArray")
