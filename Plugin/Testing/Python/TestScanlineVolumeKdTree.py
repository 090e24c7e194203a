"""The Scan-line K-d Tree filter and the representation's k-d tree settings.

* The filter proxy (filters/ScanlineKdTree, "Scan-line K-d Tree"): defaults,
  domains, menu, information properties after an update.
* Culling never changes the image: the tree's output equals the source
  rendered directly.
* The restrict box (UseRestrictBox, RestrictBoxPosition, RestrictBoxScale):
  half the data renders differently, the tree culls triangles, a negative
  scale gives the same box; the box widget group (InteractiveBox) is declared
  in all four representation extensions.
* PreviewDepth: the tree's approximation, different from the exact image but
  close; PreviewTolerance draws nodes whole.
* InteractivePreviewDepth: interactive renders draw the preview at
  ImageSampleDistance instead of the coarser InteractiveImageSampleDistance;
  the next still render is exact again; without a tree the coarser distance
  stays.
* Bad values are clamped or refused (as TestScanlineVolumeBadProperties.py).
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scanline_test_utils as u
from paraview import servermanager
from paraview.simple import *

u.load_plugin(globals())
check = u.check
info = u.info

# Measured on this scene (Resolution 11, 300x300, azimuth 20, elevation 15;
# llvmpipe under Xvfb), in 1/255 per channel, against the exact image:
#   PreviewDepth 0: 1 box, mean difference 12.2; 3: 8 boxes, mean 3.3,
#   max 102; 4: 16 boxes, mean 3.1.
# The tree itself and the restrict box's culling change nothing (max 0); the
# interactive preview equals the still preview of the same depth (max 0).
SAME = 1  # images that must be equal (as computed: 0 seen)
PREVIEW_MEAN_MAX = 6.0  # "close": about twice the 3.3 seen at depth 3
PREVIEW_DIFFERENT = 10  # "different": some pixel off by more than this (102 seen)


def filter_info(proxy, name):
    proxy.SMProxy.UpdatePropertyInformation()
    return proxy.SMProxy.GetProperty(name).GetElement(0)


# --- the filter proxy ----------------------------------------------------
src = ScanlineOverlapDemo()
src.Resolution = 11
kd = ScanlineKdTree(Input=src)
check(kd.SMProxy.GetXMLGroup() == "filters", "ScanlineKdTree is in the proxy group 'filters'")
check(kd.SMProxy.GetXMLLabel() == "Scan-line K-d Tree", "its label is 'Scan-line K-d Tree'")
check(kd.SMProxy.GetVTKClassName() == "vtkScanlineKdTreeFilter", "its class is vtkScanlineKdTreeFilter")
hints = kd.SMProxy.GetHints()
menu = hints.FindNestedElementByName("ShowInMenu") if hints else None
check(menu is not None and menu.GetAttribute("category") == "Scan-line Volume",
      "it is in the 'Scan-line Volume' menu category")
check(kd.LeafThreshold == 256, "LeafThreshold defaults to 256 (got %s)" % kd.LeafThreshold)
check(kd.MaxDepth == 24, "MaxDepth defaults to 24 (got %s)" % kd.MaxDepth)
leaf_domain = kd.GetProperty("LeafThreshold").FindDomain("vtkSMIntRangeDomain")
check(leaf_domain is not None and leaf_domain.GetMinimum(0) == 1 and
      leaf_domain.GetMaximum(0) == 10000000, "LeafThreshold's domain is 1..10000000")
depth_domain = kd.GetProperty("MaxDepth").FindDomain("vtkSMIntRangeDomain")
check(depth_domain is not None and depth_domain.GetMinimum(0) == 1 and
      depth_domain.GetMaximum(0) == 64, "MaxDepth's domain is 1..64")
check(kd.GetProperty("MaxDepth").GetPanelVisibility() == "advanced", "MaxDepth is advanced")
input_domain = kd.GetProperty("Input").FindDomain("vtkSMDataTypeDomain")
description = input_domain.GetDomainDescription() if input_domain else ""
u.log("  Input domain: %s" % " ".join(description.split()))
check("vtkDataSet" in description and "vtkDataObjectTree" in description,
      "Input's data types are vtkDataSet and vtkDataObjectTree")
wavelet = Wavelet()
check(input_domain is not None and input_domain.IsInDomain(src.SMProxy) and
      input_domain.IsInDomain(wavelet.SMProxy), "the demo (multiblock) and image data are accepted")
Delete(wavelet)
del wavelet

kd.UpdatePipeline()
kd.SMProxy.UpdatePropertyInformation()
nodes = kd.SMProxy.GetProperty("NumberOfNodes").GetElement(0)
triangles = kd.SMProxy.GetProperty("NumberOfTriangles").GetElement(0)
tree_depth = kd.SMProxy.GetProperty("TreeDepth").GetElement(0)
build_time = kd.SMProxy.GetProperty("BuildTime").GetElement(0)
u.log("  tree: %d nodes, %d triangles, depth %d, %.4f s" % (nodes, triangles, tree_depth, build_time))
check(nodes > 0, "NumberOfNodes > 0 after an update (%d)" % nodes)
check(triangles > 0, "NumberOfTriangles > 0 (%d)" % triangles)
check(1 <= tree_depth <= 24, "TreeDepth within 1..MaxDepth (%d)" % tree_depth)
check(build_time >= 0.0 and math.isfinite(build_time), "BuildTime is a time (%g s)" % build_time)
check(kd.GetDataInformation().GetDataSetTypeAsString() == "vtkMultiBlockDataSet",
      "the output keeps the input's type (multiblock)")

kd.LeafThreshold = 32
kd.UpdatePipeline()
kd.SMProxy.UpdatePropertyInformation()
finer = kd.SMProxy.GetProperty("NumberOfNodes").GetElement(0)
check(finer > nodes, "LeafThreshold 32 gives more nodes (%d > %d)" % (finer, nodes))
kd.LeafThreshold = 0
kd.UpdatePipeline()
check(filter_info(kd, "LeafThresholdInfo") == 1, "LeafThreshold 0 clamped to 1")
kd.LeafThreshold = 10 ** 8
kd.UpdatePipeline()
check(filter_info(kd, "LeafThresholdInfo") == 10000000, "LeafThreshold 10^8 clamped to 10^7")
kd.MaxDepth = 99
kd.UpdatePipeline()
check(filter_info(kd, "MaxDepthInfo") == 64, "MaxDepth 99 clamped to 64")
kd.MaxDepth = 24
kd.LeafThreshold = 256
kd.UpdatePipeline()

# --- the box widget group in every extension -----------------------------
pxm = servermanager.ProxyManager()
for xml_name in ["GeometryRepresentation", "UnstructuredGridRepresentation",
                 "StructuredGridRepresentation", "UniformGridRepresentation"]:
    proxy = pxm.SMProxyManager.NewProxy("representations", xml_name)
    groups = [proxy.GetPropertyGroup(i) for i in range(proxy.GetNumberOfPropertyGroups())]
    boxes = [g for g in groups if g.GetPanelWidget() == "InteractiveBox" and
             g.GetXMLLabel() == "Scan-line Restrict Box"]
    ok = len(boxes) == 1
    if ok:
        g = boxes[0]
        pos, scale = g.GetProperty("Position"), g.GetProperty("Scale")
        ok = (pos is not None and scale is not None and g.GetProperty("Rotation") is None and
              g.GetProperty("Input") is None and
              proxy.GetPropertyName(pos) == "RestrictBoxPosition" and
              proxy.GetPropertyName(scale) == "RestrictBoxScale")
    check(ok, "%s: group 'Scan-line Restrict Box' (InteractiveBox) with Position = "
          "RestrictBoxPosition, Scale = RestrictBoxScale, no Rotation or Input" % xml_name)
    missing = [n for n in ["UseRestrictBox", "UseKdTree", "PreviewDepth", "PreviewTolerance",
                           "InteractivePreviewDepth", "LastRenderPreviewDepth",
                           "LastRenderCulledTriangleCount", "LastRenderPreviewBoxCount",
                           "LastRenderPreviewError", "LastRenderKdTreeInUse"]
               if proxy.GetProperty(n) is None]
    check(not missing, "%s exposes the k-d tree properties (missing: %s)" % (xml_name, missing))
    proxy.UnRegister(None)

# --- the tree changes nothing --------------------------------------------
view = u.make_view((300, 300))
rep = Show(kd, view)
rep.SetRepresentationType("Scan-line Volume")
u.colour_volume(rep)
view.ResetCamera()
view.GetActiveCamera().Azimuth(20)
view.GetActiveCamera().Elevation(15)
check(rep.UseRestrictBox == 0, "UseRestrictBox defaults to 0")
check(list(rep.RestrictBoxPosition) == [0.0, 0.0, 0.0], "RestrictBoxPosition defaults to 0 0 0")
check(list(rep.RestrictBoxScale) == [1.0, 1.0, 1.0], "RestrictBoxScale defaults to 1 1 1")
check(rep.UseKdTree == 1, "UseKdTree defaults to 1")
check(rep.PreviewDepth == -1, "PreviewDepth defaults to -1 (exact)")
check(rep.PreviewTolerance == 0.0, "PreviewTolerance defaults to 0")
check(rep.InteractivePreviewDepth == -1, "InteractivePreviewDepth defaults to -1")
Render(view)
exact = u.check_volume_image(u.screenshot(view, "kd_exact.png"), "with the tree")
check(info(rep, "LastRenderKdTreeInUse") == 1, "the representation uses the tree")
check(info(rep, "LastRenderPreviewBoxCount") == 0, "an exact render draws no preview boxes")
check(info(rep, "LastRenderPreviewDepth") == -1, "the mapper got PreviewDepth -1")

Hide(kd, view)
srep = Show(src, view)
srep.SetRepresentationType("Scan-line Volume")
u.colour_volume(srep)
Render(view)
plain = u.Image(u.screenshot(view, "kd_source.png"))
check(info(srep, "LastRenderKdTreeInUse") == 0, "the source alone has no tree")
d = exact.max_difference(plain)
check(d <= SAME, "the image with the tree equals the image without (max difference %d)" % d)

# --- the restrict box ----------------------------------------------------
# The data cover [-1, 1]^3: the box [-1, 0] x [-1, 1] x [-1, 1] is half of it.
srep.UseRestrictBox = 1
srep.RestrictBoxPosition = [-1.0, -1.0, -1.0]
srep.RestrictBoxScale = [1.0, 2.0, 2.0]
Render(view)
half_plain = u.Image(u.screenshot(view, "kd_half_source.png"))
check(info(srep, "LastRenderCulledTriangleCount") == 0, "without a tree nothing is culled")
Hide(src, view)
Show(kd, view)
rep.UseRestrictBox = 1
rep.RestrictBoxPosition = [-1.0, -1.0, -1.0]
rep.RestrictBoxScale = [1.0, 2.0, 2.0]
Render(view)
half = u.check_volume_image(u.screenshot(view, "kd_half.png"), "restrict box, half the data",
                            min_fraction=0.05)
culled = info(rep, "LastRenderCulledTriangleCount")
u.log("  restrict box: %d of %d triangles culled; mean difference to the full image %.2f"
      % (culled, triangles, half.mean_difference(exact)))
check(info(rep, "LastRenderKdTreeInUse") == 1, "restrict box: the tree is in use")
check(culled > 0, "restrict box: the tree culled triangles (%d)" % culled)
check(half.max_difference(exact) > PREVIEW_DIFFERENT and half.mean_difference(exact) > 1.0,
      "restrict box: the image differs from the full one")
d = half.max_difference(half_plain)
check(d <= SAME, "restrict box: culling does not change the image (max difference %d)" % d)
rep.RestrictBoxPosition = [0.0, 1.0, 1.0]
rep.RestrictBoxScale = [-1.0, -2.0, -2.0]
Render(view)
flipped = u.Image(u.screenshot(view, "kd_half_negative.png"))
check(flipped.max_difference(half) <= SAME and info(rep, "LastRenderCulledTriangleCount") == culled,
      "a negative scale spans the same box")
rep.UseRestrictBox = 0
Render(view)
check(u.Image(u.screenshot(view, "kd_full_again.png")).max_difference(exact) <= SAME,
      "UseRestrictBox 0: the full image again")
rep.RestrictBoxPosition = [0.0, 0.0, 0.0]
rep.RestrictBoxScale = [1.0, 1.0, 1.0]

# --- PreviewDepth --------------------------------------------------------
rep.PreviewDepth = 0
Render(view)
root = u.Image(u.screenshot(view, "kd_preview0.png"))
root_error = info(rep, "LastRenderPreviewError")
check(info(rep, "LastRenderPreviewBoxCount") == 1, "PreviewDepth 0 draws the root box")
rep.PreviewDepth = 3
Render(view)
preview = u.check_volume_image(u.screenshot(view, "kd_preview3.png"), "PreviewDepth 3")
boxes = info(rep, "LastRenderPreviewBoxCount")
error = info(rep, "LastRenderPreviewError")
mean3, max3 = preview.mean_difference(exact), preview.max_difference(exact)
u.log("  PreviewDepth 3: %d boxes, error term %.3f; against the exact image max %d, mean %.2f "
      "(depth 0: mean %.2f, error term %.3f)" % (boxes, error, max3, mean3,
                                                 root.mean_difference(exact), root_error))
check(boxes > 1, "PreviewDepth 3 draws preview boxes (%d)" % boxes)
check(info(rep, "LastRenderPreviewDepth") == 3, "the mapper got PreviewDepth 3")
check(max3 > PREVIEW_DIFFERENT, "the preview differs from the exact image (max %d)" % max3)
check(mean3 <= PREVIEW_MEAN_MAX, "the preview is close to the exact image (mean %.2f <= %.1f)"
      % (mean3, PREVIEW_MEAN_MAX))
check(mean3 < root.mean_difference(exact), "depth 3 is closer than the root box alone")
check(error <= root_error, "the preview's error term does not grow with depth")
rep.PreviewDepth = 8
rep.PreviewTolerance = 1e6  # every node is within it: the root is drawn whole
Render(view)
check(info(rep, "LastRenderPreviewBoxCount") == 1, "PreviewTolerance 1e6: one box, the root")
rep.PreviewTolerance = 0.0
rep.PreviewDepth = -1
Render(view)
check(u.Image(u.screenshot(view, "kd_exact_again.png")).max_difference(exact) <= SAME,
      "PreviewDepth -1: the exact image again")

# --- InteractivePreviewDepth ---------------------------------------------
rep.PreviewDepth = 4
Render(view)
preview4 = u.Image(u.screenshot(view, "kd_preview4.png"))
boxes4 = info(rep, "LastRenderPreviewBoxCount")
rep.PreviewDepth = -1
rep.InteractivePreviewDepth = 4
view.SMProxy.InteractiveRender()
check(info(rep, "LastRenderInteractive") == 1, "InteractiveRender is seen as interactive")
check(info(rep, "LastRenderPreviewBoxCount") == boxes4 and boxes4 > 0,
      "the interactive render draws the depth-4 preview (%d boxes)" % info(rep, "LastRenderPreviewBoxCount"))
check(info(rep, "LastRenderPreviewDepth") == 4, "the mapper got PreviewDepth 4 while interacting")
check(info(rep, "LastRenderImageSampleDistance") == 1.0,
      "the interactive preview stays at ImageSampleDistance 1 (not InteractiveImageSampleDistance 4)")
shown = u.grab_window(view, "kd_interactive.png")
d = shown.max_difference(preview4)
check(d <= SAME, "the interactive frame equals the still depth-4 preview (max difference %d)" % d)
view.StillRender()
check(info(rep, "LastRenderInteractive") == 0, "StillRender is seen as still")
check(info(rep, "LastRenderPreviewBoxCount") == 0, "the still render is exact again (no boxes)")
check(info(rep, "LastRenderPreviewDepth") == -1, "the still render is back at PreviewDepth -1")
d = u.Image(u.screenshot(view, "kd_still_again.png")).max_difference(exact)
check(d <= SAME, "the still image after interaction equals the first one (max difference %d)" % d)

view.LODThreshold = 0.0  # ParaView's LOD for any data size: USE_LOD in REQUEST_RENDER
Render(view)
view.SMProxy.InteractiveRender()
check(info(rep, "LastRenderPreviewDepth") == 4 and info(rep, "LastRenderPreviewBoxCount") > 0,
      "LOD render (LODThreshold 0): the preview too")
view.StillRender()
check(info(rep, "LastRenderPreviewBoxCount") == 0, "still render after LOD: exact")
view.LODThreshold = 20.0

rep.ImageSampleDistance = 2
view.SMProxy.InteractiveRender()
check(info(rep, "LastRenderImageSampleDistance") == 2.0 and info(rep, "LastRenderPreviewBoxCount") > 0,
      "with ImageSampleDistance 2 the interactive preview is drawn at 2")
rep.ImageSampleDistance = 1
rep.PreviewDepth = 2
view.SMProxy.InteractiveRender()
check(info(rep, "LastRenderPreviewDepth") == 4, "interactive: InteractivePreviewDepth 4 over PreviewDepth 2")
view.StillRender()
check(info(rep, "LastRenderPreviewDepth") == 2, "still: back to PreviewDepth 2")
rep.PreviewDepth = -1

# Without a tree the coarser sample distance stays the interactive LOD.
Hide(kd, view)
Show(src, view)
srep.UseRestrictBox = 0
srep.InteractivePreviewDepth = 4
view.SMProxy.InteractiveRender()
check(info(srep, "LastRenderImageSampleDistance") == 4.0 and
      info(srep, "LastRenderPreviewBoxCount") == 0 and info(srep, "LastRenderPreviewDepth") == -1,
      "no tree: InteractivePreviewDepth falls back to InteractiveImageSampleDistance 4")
view.StillRender()
Hide(src, view)
Show(kd, view)
Render(view)

# --- bad values ----------------------------------------------------------
rep.PreviewDepth = 99
Render(view)
check(info(rep, "LastRenderPreviewDepth") == 64, "PreviewDepth 99 clamped to 64")
check(info(rep, "LastRenderPreviewBoxCount") > 0, "PreviewDepth 64 draws the leaves")
rep.PreviewDepth = -5
Render(view)
check(info(rep, "LastRenderPreviewDepth") == -1, "PreviewDepth -5 clamped to -1")
rep.InteractivePreviewDepth = 99
view.SMProxy.InteractiveRender()
check(info(rep, "LastRenderPreviewDepth") == 64, "InteractivePreviewDepth 99 clamped to 64")
rep.InteractivePreviewDepth = -7
view.SMProxy.InteractiveRender()
check(info(rep, "LastRenderPreviewDepth") == -1 and info(rep, "LastRenderImageSampleDistance") == 4.0,
      "InteractivePreviewDepth -7 clamped to -1: the coarser sample distance again")
view.StillRender()

rep.PreviewTolerance = 0.25
with u.CapturedMessages() as m:
    rep.PreviewTolerance = float("nan")
    Render(view)
check("PreviewTolerance cannot be NaN" in m.text, "NaN PreviewTolerance gives an error")
check(info(rep, "PreviewToleranceInfo") == 0.25, "NaN PreviewTolerance kept the previous value 0.25")
rep.PreviewTolerance = -1.0
check(info(rep, "PreviewToleranceInfo") == 0.0, "negative PreviewTolerance clamped to 0")

with u.CapturedMessages() as m:
    rep.RestrictBoxPosition = [float("nan"), 0.0, 0.0]
    Render(view)
check("RestrictBoxPosition cannot be NaN" in m.text, "NaN RestrictBoxPosition gives an error")
check(u.info3(rep, "RestrictBoxPositionInfo") == [0.0, 0.0, 0.0], "NaN RestrictBoxPosition kept 0 0 0")
with u.CapturedMessages() as m:
    rep.RestrictBoxScale = [1.0, float("nan"), 1.0]
    Render(view)
check("RestrictBoxScale cannot be NaN" in m.text, "NaN RestrictBoxScale gives an error")
check(u.info3(rep, "RestrictBoxScaleInfo") == [1.0, 1.0, 1.0], "NaN RestrictBoxScale kept 1 1 1")
rep.RestrictBoxPosition = [-float("inf"), -1.0, -1.0]
rep.RestrictBoxScale = [float("inf"), 2.0, 2.0]
check(u.info3(rep, "RestrictBoxPositionInfo") == [-1e30, -1.0, -1.0] and
      u.info3(rep, "RestrictBoxScaleInfo") == [1e30, 2.0, 2.0], "infinite box components clamped to 1e30")
rep.UseRestrictBox = 1
with u.CapturedMessages() as m:
    Render(view)
check(not m.text.strip(), "the clamped box [-1e30, 0] x [-1, 1]^2 renders without a message")
check(u.Image(u.screenshot(view, "kd_half_clamped.png")).max_difference(half) <= SAME,
      "it is the same half as before")
rep.UseRestrictBox = 0
rep.RestrictBoxPosition = [0.0, 0.0, 0.0]
rep.RestrictBoxScale = [1.0, 1.0, 1.0]

rep.UseKdTree = 0
Render(view)
check(info(rep, "LastRenderKdTreeInUse") == 0, "UseKdTree 0: the tree is ignored")
check(u.Image(u.screenshot(view, "kd_no_use.png")).max_difference(exact) <= SAME,
      "UseKdTree 0: the same image")
with u.CapturedMessages() as m:
    rep.PreviewDepth = 3
    Render(view)
check("needs a k-d tree" in m.text, "PreviewDepth without a tree in use gives a warning")
check(info(rep, "LastRenderPreviewBoxCount") == 0, "PreviewDepth without a tree: exact render")
rep.PreviewDepth = -1
rep.UseKdTree = 1
Render(view)
check(info(rep, "LastRenderKdTreeInUse") == 1, "UseKdTree 1: the tree in use again")

u.exit_with("TestScanlineVolumeKdTree")
