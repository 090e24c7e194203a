"""(e) Effects in the panel: embedded surfaces and volume shading.

A polydata block (the demo's EmbeddedSurface sphere) is drawn inside the
volume; the Surface representation's Opacity, shared by Scan-line Volume,
reaches it: at 0 the image is the image without the block, exactly. Shade
with the shared Ambient/Diffuse/Specular changes the image, and turning it
off again restores it exactly.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scanline_test_utils as u
from paraview.simple import *

u.load_plugin(globals())
check = u.check

view = u.make_view((240, 240))
# With the surface block the output mixes block types: ParaView's Geometry
# representation, whose Surface part shares Opacity, Ambient, ... with
# Scan-line Volume.
src = ScanlineOverlapDemo()
src.Resolution = 9
src.EmbeddedSurface = 1
rep = Show(src, view)
rep.SetRepresentationType("Scan-line Volume")
u.colour_volume(rep)
view.ResetCamera()
Render(view)
with_surface = u.check_volume_image(u.screenshot(view, "effects_surface.png"), "with surface")
rep.Opacity = 0.0
Render(view)
clear = u.check_volume_image(u.screenshot(view, "effects_surface_clear.png"), "opacity 0")
src.EmbeddedSurface = 0
Render(view)
plain = u.check_volume_image(u.screenshot(view, "effects_plain.png"), "no surface")
u.log("EmbeddedSurface: a translucent sphere block")
check(with_surface.max_difference(plain) > 8,
      "the sphere shows (%d levels)" % with_surface.max_difference(plain))
check(clear.max_difference(plain) == 0, "Opacity 0: the image without the block, exactly")

u.log("Shade: gradient Phong shading of the volume")
rep.Shade = 1
rep.Ambient = 0.2
rep.Diffuse = 0.7
rep.Specular = 0.3
Render(view)
shaded = u.check_volume_image(u.screenshot(view, "effects_shaded.png"), "shaded")
check(shaded.max_difference(plain) > 8, "Shade changes the image (%d levels)"
      % shaded.max_difference(plain))
rep.Shade = 0
Render(view)
unshaded = u.check_volume_image(u.screenshot(view, "effects_unshaded.png"), "Shade off")
check(unshaded.max_difference(plain) == 0, "Shade off again: the same image")

u.log("Shade on a structured-grid representation (no surface block)")
src2 = ScanlineOverlapDemo()
src2.Resolution = 9
Hide(src, view)
rep2 = Show(src2, view)
rep2.SetRepresentationType("Scan-line Volume")
u.colour_volume(rep2)
Render(view)
before = u.check_volume_image(u.screenshot(view, "effects_sg.png"), "structured, unshaded")
rep2.Shade = 1
Render(view)
after = u.check_volume_image(u.screenshot(view, "effects_sg_shaded.png"), "structured, shaded")
check(after.max_difference(before) > 8, "Shade changes the structured-grid representation's "
      "image (%d levels)" % after.max_difference(before))

u.exit_with("TestScanlineVolumeEffects")
