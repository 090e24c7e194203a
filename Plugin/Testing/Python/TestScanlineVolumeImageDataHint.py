"""Scan-line Volume on image data tells the user that ParaView's Volume is
the faster choice there, once, and says nothing where it is the right one.

  - image data (a Wavelet): one warning naming ParaView's 'Volume', however
    many frames and re-executions follow, and the image still renders;
  - the same field as tetrahedra, and a multiblock of image data beside an
    unstructured grid: no such warning;
  - stock Volume on the image data prints nothing.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scanline_test_utils as u
from paraview.simple import (GroupDatasets, Hide, Render, Show, Tetrahedralize, Wavelet)

u.hold_x_display()
u.load_plugin(globals())
check = u.check
HINT = u.IMAGE_DATA_HINT

view = u.make_view((160, 160))
src = Wavelet()
src.WholeExtent = [-8, 8, -8, 8, -8, 8]

with u.CapturedMessages() as m:
    rep = Show(src, view)
    rep.Representation = "Volume"
    u.colour_volume(rep, ("POINTS", "RTData"))
    view.ResetCamera()
    Render(view)
check(m.text.strip() == "", "stock Volume on image data prints nothing")

with u.CapturedMessages() as m:
    rep.Representation = "Scan-line Volume"
    Render(view)
    Render(view)
    src.Maximum = 200.0  # re-executes the pipeline
    Render(view)
check(m.text.count(HINT) == 1, "image data: the hint is given once (%d times)"
      % m.text.count(HINT))
check("image data only (1 block(s))" in m.text, "the hint says what the input is")
u.check_volume_image(u.screenshot(view, "image_data.png"), "image data still renders")
Hide(src, view)

with u.CapturedMessages() as m:
    tets = Tetrahedralize(Input=src)
    trep = Show(tets, view)
    trep.SetRepresentationType("Scan-line Volume")
    u.colour_volume(trep, ("POINTS", "RTData"))
    Render(view)
check(HINT not in m.text, "tetrahedra: no hint")
Hide(tets, view)

with u.CapturedMessages() as m:
    mixed = GroupDatasets(Input=[src, Tetrahedralize(Input=Wavelet())])
    mrep = Show(mixed, view)
    mrep.SetRepresentationType("Scan-line Volume")
    u.colour_volume(mrep, ("POINTS", "RTData"))
    Render(view)
check(HINT not in m.text, "image data beside an unstructured grid: no hint")

u.exit_with("TestScanlineVolumeImageDataHint")
