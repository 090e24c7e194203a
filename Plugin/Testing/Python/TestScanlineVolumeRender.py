"""(a) Load the plugin, show the demo source as 'Scan-line Volume' coloured by
Field with a preset and an opacity ramp, render, save screenshots and check
them; also the data types the representation is offered for, cell data,
the scalar bar, 'Rescale to data range', Reset Camera and the overlap policy.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scanline_test_utils as u
from paraview.simple import *

u.load_plugin(globals())
check = u.check

view = u.make_view()
src = ScanlineOverlapDemo()
src.Resolution = 17
rep = Show(src, view)
u.log("demo source shown with %s" % rep.GetXMLName())
available = list(rep.Representation.Available)
check("Scan-line Volume" in available, "'Scan-line Volume' is offered for the demo multiblock")
rep.SetRepresentationType("Scan-line Volume")
check(rep.Representation == "Scan-line Volume", "representation switched to Scan-line Volume")
lut, pwf = u.colour_volume(rep)

# Rescale to data range: the colour map covers the data range of Field.
lo, hi = src.PointData["Field"].GetRange()
check(abs(lut.RGBPoints[0] - lo) < 1e-6 and abs(lut.RGBPoints[-4] - hi) < 1e-6,
      "colour map rescaled to the data range [%g, %g] (got [%g, %g])"
      % (lo, hi, lut.RGBPoints[0], lut.RGBPoints[-4]))
check(rep.LookupTable == lut, "LookupTable is the Field colour map")
check(rep.ScalarOpacityFunction == pwf, "ScalarOpacityFunction is the Field opacity map")

# Reset Camera works from the bounds the representation reports (the only
# thing shown here: the demo box moved off the origin).
moved = Transform(Input=src)
moved.Transform.Translate = [3.0, -2.0, 1.0]
Hide(src, view)
mrep = Show(moved, view)
mrep.SetRepresentationType("Scan-line Volume")
u.colour_volume(mrep)
Render(view)  # the view learns the new bounds when it renders, as for Surface
view.ResetCamera()
fp = view.CameraFocalPoint
bounds = moved.GetDataInformation().GetBounds()
centre = [(bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2, (bounds[4] + bounds[5]) / 2]
check(max(abs(fp[i] - centre[i]) for i in range(3)) < 1e-3,
      "Reset Camera centres on the data bounds (focal point %s, centre %s)" % (list(fp), centre))
Render(view)
u.check_volume_image(u.screenshot(view, "render_moved.png"), "moved box after Reset Camera")
Hide(moved, view)

# The Display panel's Translation and Scale place the volume through the
# vtkVolume's matrix, as they place a Surface: the source shown with them
# renders as the Transform filter's copy, and Reset Camera follows them.
stretched = Transform(Input=src)
stretched.Transform.Translate = [3.0, -2.0, 1.0]
stretched.Transform.Scale = [1.0, 1.0, 2.0]
srep = Show(stretched, view)
srep.SetRepresentationType("Scan-line Volume")
u.colour_volume(srep)
# ParaView picks each display's unit distance from its own data's size.
srep.ScalarOpacityUnitDistance = 0.3
Render(view)
view.ResetCamera()
Render(view)
by_filter = u.Image(u.screenshot(view, "render_stretched_filter.png"))
fp_filter = list(view.CameraFocalPoint)
Hide(stretched, view)
prep = Show(src, view)
prep.SetRepresentationType("Scan-line Volume")
u.colour_volume(prep)
unit = prep.ScalarOpacityUnitDistance
prep.ScalarOpacityUnitDistance = 0.3
setattr(prep, u.TRANSLATION, [3.0, -2.0, 1.0])
prep.Scale = [1.0, 1.0, 2.0]
Render(view)
view.ResetCamera()
fp = list(view.CameraFocalPoint)
check(max(abs(fp[i] - fp_filter[i]) for i in range(3)) < 1e-3,
      "Reset Camera follows Translation and Scale (focal point %s, with the filter %s)"
      % (fp, fp_filter))
Render(view)
by_matrix = u.check_volume_image(u.screenshot(view, "render_stretched_display.png"),
                                 "Translation and Scale on the display")
diff = by_matrix.max_difference(by_filter)
mean = by_matrix.mean_difference(by_filter)
check(diff <= 8 and mean < 0.5,
      "Translation and Scale render as the Transform filter's copy (max difference %d, mean %.3f)"
      % (diff, mean))
setattr(prep, u.TRANSLATION, [0.0, 0.0, 0.0])
prep.Scale = [1.0, 1.0, 1.0]
prep.ScalarOpacityUnitDistance = unit
Delete(stretched)
view.ResetCamera()
cam = view.GetActiveCamera()
cam.Azimuth(30)
cam.Elevation(20)
view.ResetCamera()
Render(view)
still = u.check_volume_image(u.screenshot(view, "render_field.png"), "Field, Viridis, ramp")
check(u.info(rep, "LastRenderImageSampleDistance") == 1.0, "still render at ImageSampleDistance 1")

# The scalar bar shows as for any colour map.
rep.SetScalarBarVisibility(view, True)
Render(view)
bar = u.Image(u.screenshot(view, "render_scalar_bar.png"))
check(bar.mean_difference(still) > 0.05, "the scalar bar is drawn (image changed)")
rep.SetScalarBarVisibility(view, False)

# A different preset changes the colours.
lut.ApplyPreset("Cool to Warm", True)
Render(view)
cool = u.check_volume_image(u.screenshot(view, "render_cool_to_warm.png"), "Field, Cool to Warm")
check(cool.mean_difference(still) > 1.0, "another preset changes the image")
lut.ApplyPreset(u.VIRIDIS, True)

# Overlap policy: Sum counts the overlaps twice, so it differs from Average.
rep.OverlapPolicy = "Sum"
Render(view)
summed = u.check_volume_image(u.screenshot(view, "render_sum.png"), "OverlapPolicy Sum")
check(summed.mean_difference(still) > 0.5, "OverlapPolicy Sum differs from Average")
rep.OverlapPolicy = "Priority"
rep.PriorityRule = "Block Order"
Render(view)
u.check_volume_image(u.screenshot(view, "render_priority.png"), "OverlapPolicy Priority")
rep.OverlapPolicy = "Average"

# A coarser still image.
rep.ImageSampleDistance = 8
Render(view)
coarse = u.check_volume_image(u.screenshot(view, "render_isd8.png"), "ImageSampleDistance 8",
                              min_colours=20)
check(u.info(rep, "LastRenderImageSampleDistance") == 8.0, "still render at ImageSampleDistance 8")
check(coarse.mean_difference(still) > 0.1, "ImageSampleDistance 8 changes the image")
rep.ImageSampleDistance = 1

# Cell data.
u.colour_volume(rep, ("CELLS", "CellField"), u.INFERNO)
Render(view)
u.check_volume_image(u.screenshot(view, "render_cellfield.png"), "CellField (cell data)")
Hide(src, view)


def show_as_scanline(proxy, array, name, expect_xml=None):
    r = Show(proxy, view)
    u.log("%s shown with %s" % (name, r.GetXMLName()))
    if expect_xml:
        check(r.GetXMLName() == expect_xml, "%s uses %s" % (name, expect_xml))
    check("Scan-line Volume" in list(r.Representation.Available),
          "'Scan-line Volume' is offered for %s" % name)
    Render(view)  # with the default type: the view learns the new bounds
    view.ResetCamera()
    r.SetRepresentationType("Scan-line Volume")
    u.colour_volume(r, array)
    Render(view)
    u.check_volume_image(u.screenshot(view, "render_%s.png" % name.replace(" ", "_")), name)
    Hide(proxy, view)
    return r


# Every kind of input the representation is offered for.
wavelet = Wavelet()
wavelet.WholeExtent = [-10, 10, -10, 10, -10, 10]
show_as_scanline(wavelet, ("POINTS", "RTData"), "image data", "UniformGridRepresentation")
# A rectilinear grid with uneven spacing: ParaView 6.0 gave vtkRectilinearGrid
# a representation of its own, which the plugin must extend as well.
rect = ProgrammableSource()
rect.OutputDataSetType = "vtkRectilinearGrid"
rect.ScriptRequestInformation = (
    "from paraview import util\n"
    "util.SetOutputWholeExtent(self, [0, 11, 0, 11, 0, 11])\n")
rect.Script = (
    "from vtkmodules.vtkCommonCore import vtkDoubleArray\n"
    "out = self.GetRectilinearGridOutput()\n"
    "out.SetExtent(0, 11, 0, 11, 0, 11)\n"
    "c = [-1.0 + 2.0 * (i / 11.0) ** 1.5 for i in range(12)]\n"
    "for axis, setter in enumerate((out.SetXCoordinates, out.SetYCoordinates, out.SetZCoordinates)):\n"
    "    a = vtkDoubleArray()\n"
    "    for v in c:\n"
    "        a.InsertNextValue(v + 0.1 * axis)\n"
    "    setter(a)\n"
    "f = vtkDoubleArray()\n"
    "f.SetName('Field')\n"
    "for k in range(12):\n"
    "    for j in range(12):\n"
    "        for i in range(12):\n"
    "            f.InsertNextValue(c[i] ** 2 + c[j] ** 2 + c[k] ** 2)\n"
    "out.GetPointData().AddArray(f)\n")
show_as_scanline(rect, ("POINTS", "Field"), "rectilinear grid",
                 "RectilinearGridRepresentation" if u.paraview_version() >= (6, 0)
                 else "UniformGridRepresentation")
tets = Tetrahedralize(Input=src)
show_as_scanline(tets, ("POINTS", "Field"), "unstructured multiblock", "UnstructuredGridRepresentation")
single = ScanlineOverlapDemo()
single.Mode = "Single"
single.Resolution = 9
mixed = GroupDatasets(Input=[src, Tetrahedralize(Input=single)])
show_as_scanline(mixed, ("POINTS", "Field"), "mixed multiblock", "GeometryRepresentation")
pdc = ConvertToPartitionedDataSetCollection(Input=src)
show_as_scanline(pdc, ("POINTS", "Field"), "partitioned collection")
merged = MergeBlocks(Input=src)
show_as_scanline(merged, ("POINTS", "Field"), "single unstructured grid", "UnstructuredGridRepresentation")

# A state file keeps the representation type and its properties.
Hide(merged, view)
Show(src, view)
rep.OverlapPolicy = "Sum"
rep.ImageSampleDistance = 2
rep.InteractiveImageSampleDistance = 6
u.colour_volume(rep)
Render(view)
state = u.output_path("render_state.pvsm")
SaveState(state)
ResetSession()
u.load_plugin(globals())
LoadState(state)
view = GetActiveView() or GetRenderViews()[0]
loaded = GetDisplayProperties(FindSource("ScanlineOverlapDemo1"), view)
check(loaded.Representation == "Scan-line Volume", "state: representation type restored")
check(loaded.OverlapPolicy == "Sum", "state: OverlapPolicy restored")
check(loaded.ImageSampleDistance == 2 and loaded.InteractiveImageSampleDistance == 6,
      "state: sample distances restored")
check(list(loaded.ColorArrayName) == ["POINTS", "Field"], "state: colour array restored")
view.ViewSize = [400, 400]
Render(view)
u.check_volume_image(u.screenshot(view, "render_from_state.png"), "render after LoadState")

u.exit_with("TestScanlineVolumeRender")
