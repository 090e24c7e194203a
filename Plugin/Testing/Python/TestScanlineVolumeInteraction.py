"""Interactive LOD and depth peeling.

* Interactive renders (vtkSMViewProxy::InteractiveRender, as while the camera
  moves) use InteractiveImageSampleDistance, also when ParaView's LOD
  threshold is met (USE_LOD); still renders go back to ImageSampleDistance.
* With translucent geometry in the view and DepthPeelingForVolumes on (the
  default), this single-process representation takes part in the peeling
  (TestScanlineVolumeDepthPeeling.py checks the images): it switches
  nothing off, the image is a volume image and differs from the one with
  DepthPeelingForVolumes off (translucent sphere in front of the volume
  instead of behind it), and the view's setting stays as the user set it
  through renders, hide and delete.
* Opaque geometry in front of the volume hides it.
"""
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
view.GetActiveCamera().Azimuth(20)
Render(view)
still = u.check_volume_image(u.screenshot(view, "lod_still.png"), "still")

# --- interactive renders ------------------------------------------------
check(rep.InteractiveImageSampleDistance == 4.0, "InteractiveImageSampleDistance defaults to 4")
view.SMProxy.InteractiveRender()
check(info(rep, "LastRenderInteractive") == 1, "InteractiveRender is seen as interactive")
check(info(rep, "LastRenderImageSampleDistance") == 4.0, "interactive render at sample distance 4")
view.StillRender()
check(info(rep, "LastRenderInteractive") == 0, "StillRender is seen as still")
check(info(rep, "LastRenderImageSampleDistance") == 1.0, "still render back at sample distance 1")
after = u.Image(u.screenshot(view, "lod_still_again.png"))
check(after.max_difference(still) <= 2, "the still image after interaction equals the first one")

view.LODThreshold = 0.0  # ParaView's LOD for any data size: USE_LOD in REQUEST_RENDER
Render(view)
view.SMProxy.InteractiveRender()
check(info(rep, "LastRenderImageSampleDistance") == 4.0, "LOD render (LODThreshold 0) at distance 4")
view.StillRender()
check(info(rep, "LastRenderImageSampleDistance") == 1.0, "still render after LOD at distance 1")
view.LODThreshold = 20.0

rep.ImageSampleDistance = 6
view.SMProxy.InteractiveRender()
check(info(rep, "LastRenderImageSampleDistance") == 6.0,
      "interactive renders never sample finer than ImageSampleDistance (6)")
rep.ImageSampleDistance = 1
rep.InteractiveImageSampleDistance = 1
view.SMProxy.InteractiveRender()
check(info(rep, "LastRenderImageSampleDistance") == 1.0,
      "InteractiveImageSampleDistance 1 keeps interactive renders at full resolution")
rep.InteractiveImageSampleDistance = 4
view.StillRender()

# --- depth peeling with translucent geometry ----------------------------
renderer = view.GetClientSideObject().GetRenderer()
check(view.DepthPeelingForVolumes == 1,
      "the view has DepthPeelingForVolumes on (ParaView's default)")
sphere = Sphere(Radius=0.6, Center=[0.0, 0.0, 1.2], ThetaResolution=32, PhiResolution=32)
srep = Show(sphere, view)
srep.SetRepresentationType("Surface")
srep.DiffuseColor = [1.0, 1.0, 1.0]
srep.Opacity = 0.4
Render(view)
with_peeling = u.check_volume_image(u.screenshot(view, "peel_on.png"), "translucent sphere, peeling on")
check(info(rep, "LastRenderSuspendedDepthPeelingForVolumes") == 0,
      "one process: depth peeling for volumes stays on for its render")
check(renderer.GetUseDepthPeelingForVolumes(), "the view's setting (on) is kept")
view.DepthPeelingForVolumes = 0
Render(view)
check(info(rep, "LastRenderSuspendedDepthPeelingForVolumes") == 0,
      "with the view's setting off nothing is switched")
without = u.Image(u.screenshot(view, "peel_off.png"))
diff = with_peeling.mean_difference(without)
check(diff > 1.0, "peeling on puts the translucent sphere in front of the volume, unlike peeling "
      "off (mean difference %.2f levels)" % diff)
check(not renderer.GetUseDepthPeelingForVolumes(), "the view's setting (off) is kept")
view.DepthPeelingForVolumes = 1
Render(view)

# Hidden, another type, deleted: the view's setting stays as the user set it.
Hide(src, view)
Render(view)
check(renderer.GetUseDepthPeelingForVolumes(), "hidden: the view's setting is on")
Show(src, view)
rep.SetRepresentationType("Surface")
Render(view)
check(renderer.GetUseDepthPeelingForVolumes(), "as Surface: the view's setting is on")
rep.SetRepresentationType("Scan-line Volume")
Render(view)
check(renderer.GetUseDepthPeelingForVolumes(), "as Scan-line Volume again: on after the render")

# --- opaque geometry in front -------------------------------------------
srep.Opacity = 1.0
Render(view)
both = u.Image(u.screenshot(view, "opaque_both.png"))
Hide(src, view)
Render(view)
alone = u.Image(u.screenshot(view, "opaque_sphere_only.png"))
Show(src, view)
cx, cy = both.width // 2, both.height // 2
check(max(abs(a - b) for a, b in zip(both.pixel(cx, cy), alone.pixel(cx, cy))) <= 3,
      "opaque sphere in front hides the volume (centre pixel %s vs %s)"
      % (both.pixel(cx, cy), alone.pixel(cx, cy)))
check(both.mean_difference(alone) > 1.0, "the volume is still visible around the sphere")
Delete(srep)
Delete(rep)
del rep
Render(view)
check(renderer.GetUseDepthPeelingForVolumes(), "deleted: the view's setting is on")

u.exit_with("TestScanlineVolumeInteraction")
