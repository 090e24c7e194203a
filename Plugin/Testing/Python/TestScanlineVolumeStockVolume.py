"""ParaView's own 'Volume' on image data behaves exactly as without the plugin.

The plugin extends image data's representation (UniformGridRepresentation,
and RectilinearGridRepresentation on ParaView 6) with 'Scan-line Volume'.
Stock Volume there has its own BlendMode (with Isosurface and Slice) and
Shade; the plugin's must not replace them. The test runs this script twice
as child processes, without and with the plugin, and compares:
  - stock Volume's images for composite, shaded, isosurface and slice blend
    modes: identical pixels;
  - the BlendMode values stock Volume offers, and that it takes them;
  - a state file saved without the plugin, loaded with it: same blend mode,
    same image;
  - stock Volume on a rectilinear grid, shaded: identical pixels;
  - no warning or error printed by loading the plugin and showing a source.
With the plugin, Scan-line Volume keeps its own controls under the names
ScanlineBlendMode and ScanlineShade, independent of stock Volume's.
"""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scanline_test_utils as u

CONFIGS = [  # (name, BlendMode, Shade)
    ("composite", "Composite", 0),
    ("shaded", "Composite", 1),
    ("isosurface", "Isosurface", 1),
    ("slice", "Slice", 0),
]


def problems(text):
    """The warning and error lines of captured output (pvpython also routes
    print() through VTK's output window), but for the image-data hint."""
    return [line for line in u.without_hint(text).splitlines()
            if any(w in line.lower() for w in ("warn", "error", "err|"))]


def child(mode, outdir):
    """Renders stock Volume; writes images and a JSON record to outdir."""
    from paraview.simple import (ColorBy, GetActiveView, GetOpacityTransferFunction, Hide,
                                 LoadState, ProgrammableSource, Render, ResetSession,
                                 SaveScreenshot, SaveState, Show, Wavelet)
    record = {"mode": mode}
    with u.CapturedMessages() as messages:
        if mode == "plugin":
            u.load_plugin(globals())
        view = u.make_view((240, 240))
        src = Wavelet()
        src.WholeExtent = [-12, 12, -12, 12, -12, 12]
        rep = Show(src, view)
        rep.Representation = "Volume"
        ColorBy(rep, ("POINTS", "RTData"))
        rep.RescaleTransferFunctionToDataRange(True, False)
        GetOpacityTransferFunction("RTData").Points = [40.0, 0.0, 0.5, 0.0, 280.0, 0.6, 0.5, 0.0]
        rep.IsosurfaceValues = [160.0]
        view.CameraPosition = [40.0, 30.0, 55.0]
        view.CameraFocalPoint = [0.0, 0.0, 0.0]
        view.CameraViewUp = [0.0, 1.0, 0.0]
        record["properties"] = sorted(rep.ListProperties())
        record["blend_modes"] = [str(v) for v in rep.GetProperty("BlendMode").Available]
        record["taken"] = {}
        for name, blend, shade in CONFIGS:
            rep.BlendMode = blend
            rep.Shade = shade
            Render(view)
            record["taken"][name] = [rep.GetProperty("BlendMode").GetData(), int(rep.Shade)]
            SaveScreenshot(os.path.join(outdir, name + ".png"), view, ImageResolution=[240, 240],
                           TransparentBackground=0)
        if mode == "stock":
            SaveState(os.path.join(outdir, "state.pvsm"))
        # A rectilinear grid: its own representation from ParaView 6.0.
        Hide(src, view)
        rect = ProgrammableSource(OutputDataSetType="vtkRectilinearGrid")
        rect.ScriptRequestInformation = (
            "from paraview import util\n"
            "util.SetOutputWholeExtent(self, [0, 15, 0, 15, 0, 15])\n")
        rect.Script = (
            "from vtkmodules.vtkCommonCore import vtkDoubleArray\n"
            "out = self.GetRectilinearGridOutput()\n"
            "out.SetExtent(0, 15, 0, 15, 0, 15)\n"
            "c = [-1.0 + 2.0 * (i / 15.0) ** 1.5 for i in range(16)]\n"
            "for setter in (out.SetXCoordinates, out.SetYCoordinates, out.SetZCoordinates):\n"
            "    a = vtkDoubleArray()\n"
            "    for v in c:\n"
            "        a.InsertNextValue(v)\n"
            "    setter(a)\n"
            "f = vtkDoubleArray()\n"
            "f.SetName('Field')\n"
            "for k in range(16):\n"
            "    for j in range(16):\n"
            "        for i in range(16):\n"
            "            f.InsertNextValue(c[i] ** 2 + c[j] ** 2 + c[k] ** 2)\n"
            "out.GetPointData().AddArray(f)\n")
        rrep = Show(rect, view)
        rrep.Representation = "Volume"
        ColorBy(rrep, ("POINTS", "Field"))
        rrep.RescaleTransferFunctionToDataRange(True, False)
        rrep.Shade = 1
        view.ResetCamera()
        Render(view)
        record["rect_blend_modes"] = [str(v) for v in rrep.GetProperty("BlendMode").Available]
        SaveScreenshot(os.path.join(outdir, "rectilinear.png"), view, ImageResolution=[240, 240],
                       TransparentBackground=0)
        Hide(rect, view)
        Show(src, view)
    record["messages"] = messages.text

    if mode == "plugin":
        # The state file stock ParaView saved, loaded with the plugin.
        stock_state = os.path.join(os.path.dirname(outdir), "stock", "state.pvsm")
        with u.CapturedMessages() as messages:
            ResetSession()  # the plugin stays loaded
            LoadState(stock_state)
            view = GetActiveView()
            from paraview.simple import GetRepresentation, GetSources
            src = list(GetSources().values())[0]
            rep = GetRepresentation(src, view)
            record["state_blend"] = [rep.GetProperty("BlendMode").GetData(), int(rep.Shade)]
            Render(view)
            SaveScreenshot(os.path.join(outdir, "from_state.png"), view,
                           ImageResolution=[240, 240], TransparentBackground=0)
            # Scan-line Volume on the same data keeps its own controls.
            rep.Representation = "Scan-line Volume"
            rep.ScanlineBlendMode = "Maximum Intensity"
            rep.ScanlineShade = 0
            Render(view)
            record["scanline_blend_info"] = u.info(rep, "BlendModeInfo")
            record["stock_blend_after"] = rep.GetProperty("BlendMode").GetData()
            rep.BlendMode = "Composite"  # stock Volume's, not shared with ours
            Render(view)
            record["scanline_blend_info_after_stock_change"] = u.info(rep, "BlendModeInfo")
            SaveScreenshot(os.path.join(outdir, "scanline_mip.png"), view,
                           ImageResolution=[240, 240], TransparentBackground=0)
        record["state_messages"] = messages.text
    with open(os.path.join(outdir, "record.json"), "w") as f:
        json.dump(record, f, indent=1)


def run_child(mode):
    return u.run_child(__file__, mode, "TestScanlineVolumeStockVolume")


def parent():
    check = u.check
    stock_dir, stock, _ = run_child("stock")
    plugin_dir, plugin, plugin_out = run_child("plugin")

    check(problems(stock["messages"]) == [], "stock ParaView warns of nothing (baseline)")
    check(problems(plugin["messages"]) == [],
          "loading the plugin and showing image data prints no warning or error")
    check("already exists" not in plugin_out, "no exposed property is replaced")
    check("WARN|" not in u.without_hint(plugin_out) and "ERR|" not in plugin_out,
          "nothing logged as a warning or error with the plugin but the image-data hint")
    check(plugin["state_messages"].count(u.IMAGE_DATA_HINT) == 1,
          "Scan-line Volume on image data gives its hint once")
    check("Scan-line Volume" not in str(stock["properties"]), "baseline has no plugin")
    check(plugin["blend_modes"] == stock["blend_modes"],
          "stock Volume offers the same blend modes with the plugin: %s" % plugin["blend_modes"])
    check(plugin["taken"] == stock["taken"],
          "stock Volume takes every blend mode and Shade as without the plugin: %s"
          % plugin["taken"])
    for name, _, _ in CONFIGS:
        a = u.Image(os.path.join(stock_dir, name + ".png"))
        b = u.Image(os.path.join(plugin_dir, name + ".png"))
        fg = a.stats()["foreground_fraction"]
        check(fg > 0.05, "%s: stock Volume draws something (%.0f%% of pixels)" % (name, 100 * fg))
        check(a.max_difference(b) == 0,
              "%s: stock Volume's image is identical with the plugin (max difference %d)"
              % (name, a.max_difference(b)))
    check(plugin["rect_blend_modes"] == stock["rect_blend_modes"],
          "rectilinear grids: stock Volume offers the same blend modes with the plugin")
    a = u.Image(os.path.join(stock_dir, "rectilinear.png"))
    b = u.Image(os.path.join(plugin_dir, "rectilinear.png"))
    check(a.stats()["foreground_fraction"] > 0.05 and a.max_difference(b) == 0,
          "rectilinear grids: stock Volume's shaded image is identical with the plugin "
          "(max difference %d)" % a.max_difference(b))
    shaded = u.Image(os.path.join(stock_dir, "shaded.png"))
    flat = u.Image(os.path.join(stock_dir, "composite.png"))
    check(shaded.max_difference(flat) > 8, "Shade changes stock Volume's image (sanity)")

    check(plugin["state_blend"] == ["Slice", 0],
          "a state saved without the plugin loads with its blend mode: %s" % plugin["state_blend"])
    a = u.Image(os.path.join(stock_dir, "slice.png"))
    b = u.Image(os.path.join(plugin_dir, "from_state.png"))
    check(a.max_difference(b) == 0, "the state renders as saved (max difference %d)"
          % a.max_difference(b))
    check(problems(plugin["state_messages"]) == [], "loading the state warns of nothing")
    check(plugin["scanline_blend_info"] == 1, "ScanlineBlendMode drives Scan-line Volume (MIP)")
    check(plugin["stock_blend_after"] == "Slice", "ScanlineBlendMode leaves stock BlendMode alone")
    check(plugin["scanline_blend_info_after_stock_change"] == 1,
          "stock BlendMode leaves Scan-line Volume's alone")
    u.check_volume_image(os.path.join(plugin_dir, "scanline_mip.png"),
                         "Scan-line Volume MIP on image data", min_fraction=0.05, min_colours=10)
    sys.exit(u.finish("TestScanlineVolumeStockVolume"))


if __name__ == "__main__":
    if len(sys.argv) == 3:
        child(sys.argv[1], sys.argv[2])
        u.exit_with("child " + sys.argv[1])
    else:
        parent()
