"""(d) GUI smoke test, run as `paraview --dr --script=CheckScanlineVolumeGUI.py`
under Xvfb: load the plugin in the GUI's session, show the demo source as
'Scan-line Volume' in the GUI's render view, render, check the screenshot;
then the Scan-line K-d Tree filter with a restrict box, and the box widget the
properties panel made for it; the cropping box's widget and the slice
plane's; quit with the result as exit status (os._exit:
the GUI would keep running).
"""
import os
import sys
import traceback

here = os.environ.get("SCANLINE_TEST_PYTHON_DIR") or \
    (os.path.dirname(os.path.abspath(__file__)) if "__file__" in globals() else os.getcwd())
sys.path.insert(0, here)

# The GUI sends print() to its Python shell: log to a file, copied to the
# process's stdout (fd 1) at the end for ctest.
log_dir = os.environ.get("SCANLINE_TEST_OUTPUT") or os.getcwd()
os.makedirs(log_dir, exist_ok=True)
log_path = os.path.join(log_dir, "gui_check.log")
real_stdout, real_stderr = sys.stdout, sys.stderr
sys.stdout = sys.stderr = open(log_path, "w")

code = 1
try:
    import scanline_test_utils as u
    from paraview.simple import *

    u.load_plugin(globals())
    check = u.check
    src = ScanlineOverlapDemo()
    src.Resolution = 13
    view = GetActiveViewOrCreate("RenderView")
    u.log("GUI view: %s" % view.GetXMLName())
    rep = Show(src, view)
    check("Scan-line Volume" in list(rep.Representation.Available), "'Scan-line Volume' offered in the GUI")
    rep.SetRepresentationType("Scan-line Volume")
    u.colour_volume(rep)
    rep.SetScalarBarVisibility(view, True)
    view.ResetCamera()
    Render(view)
    view.OrientationAxesVisibility = 0
    if view.GetProperty("UseColorPaletteForBackground") is not None:
        view.UseColorPaletteForBackground = 0
    view.Background = [0.0, 0.0, 0.0]
    path = u.output_path("gui_render.png")
    SaveScreenshot(path, view, ImageResolution=[400, 400], TransparentBackground=0)
    u.check_volume_image(path, "GUI render")
    view.SMProxy.InteractiveRender()
    check(u.info(rep, "LastRenderImageSampleDistance") == 4.0, "GUI interactive render at distance 4")
    view.StillRender()
    check(u.info(rep, "LastRenderImageSampleDistance") == 1.0, "GUI still render at distance 1")

    # The Scan-line K-d Tree filter and the restrict box's box widget: the
    # properties panel of the active representation creates ParaView's box
    # widget (pqBoxPropertyWidget) for the "Scan-line Restrict Box" group and
    # adds its widget proxy to the view's HiddenRepresentations.
    kd = ScanlineKdTree(Input=src)
    Hide(src, view)
    krep = Show(kd, view)
    krep.SetRepresentationType("Scan-line Volume")
    u.colour_volume(krep)
    SetActiveSource(kd)
    krep.UseRestrictBox = 1
    krep.RestrictBoxPosition = [-1.0, -1.0, -1.0]
    krep.RestrictBoxScale = [1.0, 2.0, 1.5]
    Render(view)
    check(u.info(krep, "LastRenderKdTreeInUse") == 1, "GUI: the k-d tree is in use")
    check(u.info(krep, "LastRenderCulledTriangleCount") > 0, "GUI: the restrict box culls triangles")
    path = u.output_path("gui_restrict_box.png")
    SaveScreenshot(path, view, ImageResolution=[400, 400], TransparentBackground=0)
    u.check_volume_image(path, "GUI restrict box", min_fraction=0.05)
    widgets = [w for w in view.GetProperty("HiddenRepresentations")
               if w.GetXMLName() == "BoxWidgetRepresentation" and
               list(w.Position) == [-1.0, -1.0, -1.0] and list(w.Scale) == [1.0, 2.0, 1.5]]
    check(len(widgets) == 1, "GUI: a box widget follows RestrictBoxPosition and RestrictBoxScale")
    if widgets:
        bounds = list(widgets[0].GetClientSideObject().GetRepresentation().GetBounds())
        want = [-1.0, 0.0, -1.0, 1.0, -1.0, 0.5]
        check(max(abs(a - b) for a, b in zip(bounds, want)) < 1e-9,
              "GUI: the widget's box %s is [Position, Position + Scale] %s" % (bounds, want))
    # The cropping group's box widget and the slice plane's widget, which the
    # panel makes from the groups' panel_widget and the Plane proxy.
    krep.UseRestrictBox = 0
    krep.UseCropping = 1
    krep.CroppingOrigin = [0.25, 0.0, 0.0]
    krep.CroppingScale = [0.5, 1.0, 1.0]
    Render(view)
    boxes = [w for w in view.GetProperty("HiddenRepresentations")
             if w.GetXMLName() == "BoxWidgetRepresentation" and
             list(w.Position) == [0.25, 0.0, 0.0] and list(w.Scale) == [0.5, 1.0, 1.0]]
    check(len(boxes) == 1, "GUI: a box widget follows CroppingOrigin and CroppingScale")
    path = u.output_path("gui_cropping.png")
    SaveScreenshot(path, view, ImageResolution=[400, 400], TransparentBackground=0)
    u.check_volume_image(path, "GUI cropping", min_fraction=0.05)
    krep.UseCropping = 0
    krep.BlendMode = "Slice"
    krep.SliceFunction.Origin = [0.2, 0.0, 0.0]
    krep.SliceFunction.Normal = [1.0, 0.0, 0.2]
    Render(view)
    planes = [w for w in view.GetProperty("HiddenRepresentations")
              if w.GetXMLName().endswith("ImplicitPlaneWidgetRepresentation") and
              list(w.Origin) == [0.2, 0.0, 0.0]]
    check(len(planes) == 1, "GUI: a plane widget follows SliceFunction (%s)"
          % sorted(set(w.GetXMLName() for w in view.GetProperty("HiddenRepresentations"))))
    check(u.info(krep, "BlendModeInfo") == 6, "GUI: BlendMode Slice in effect")
    path = u.output_path("gui_slice.png")
    SaveScreenshot(path, view, ImageResolution=[400, 400], TransparentBackground=0)
    u.check_volume_image(path, "GUI slice", min_fraction=0.05, min_colours=10)
    code = u.finish("CheckScanlineVolumeGUI")
except BaseException as e:  # SystemExit too: the GUI must not keep running
    traceback.print_exc()
    print("CheckScanlineVolumeGUI: stopped by %r" % e, flush=True)
    code = 1
sys.stdout.flush()
sys.stdout, sys.stderr = real_stdout, real_stderr
with open(log_path) as f:
    os.write(1, f.read().encode())
os.write(1, ("CheckScanlineVolumeGUI: exit status %d\n" % code).encode())
os._exit(code)
