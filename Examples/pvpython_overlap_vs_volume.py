"""Overlapping grids: 'Scan-line Volume' beside ParaView's stock 'Volume'.

    xvfb-run -a pvpython Examples/pvpython_overlap_vs_volume.py \\
        --plugin build/release/lib/paraview-*/plugins/ScanlineVolume/ScanlineVolume.so \\
        -o overlap_vs_volume.png

Left: the three intersecting demo grids rendered by the scan-line mapper,
which integrates each overlap once (Average policy). Right: the same grids
merged into one unstructured grid (MergeBlocks, what the stock 'Volume'
representation needs) and volume rendered by ParaView's default mapper: the
overlapping cells are all integrated, so the overlap regions come out too
opaque. The two images share one view and one transfer function.
"""
import argparse
import os
import sys
import tempfile

from paraview.simple import (ColorBy, CreateView, Disconnect, GetColorTransferFunction,
                             GetOpacityTransferFunction, LoadPlugin, MergeBlocks, Render,
                             SaveScreenshot, Show)
from vtkmodules.vtkFiltersCore import vtkImageAppend
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter


def make_view(size):
    view = CreateView("RenderView")
    view.ViewSize = size
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [0.0, 0.0, 0.0]
    return view


def show(source, view, representation):
    display = Show(source, view)
    display.SetRepresentationType(representation)
    ColorBy(display, ("POINTS", "Field"))
    display.ScalarOpacityUnitDistance = 0.1
    Render(view)  # paraview.simple resets the camera on a view's first render
    view.CameraPosition = [2.6, 1.9, 3.3]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraViewAngle = 30.0
    Render(view)


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--plugin", required=True, help="path of ScanlineVolume.so")
    p.add_argument("--size", default="320x320", help="size of each half")
    p.add_argument("-o", "--output", default="overlap_vs_volume.png")
    args = p.parse_args(argv)
    size = [int(v) for v in args.size.split("x")]

    LoadPlugin(args.plugin, remote=False, ns=globals())
    demo = ScanlineOverlapDemo()  # noqa: F821 (defined by LoadPlugin)
    left, right = make_view(size), make_view(size)
    show(demo, left, "Scan-line Volume")
    show(MergeBlocks(Input=demo), right, "Volume")
    # After ColorBy, which rescales the colour and opacity functions to the
    # data range; both views share them.
    lut = GetColorTransferFunction("Field")
    lut.AutomaticRescaleRangeMode = "Never"
    lut.ColorSpace = "RGB"
    lut.RGBPoints = [0.0, 0.23, 0.30, 0.75, 0.5, 0.87, 0.87, 0.87, 1.0, 0.71, 0.02, 0.15]
    pwf = GetOpacityTransferFunction("Field")
    pwf.Points = [0.0, 0.0, 0.5, 0.0, 1.0, 0.7, 0.5, 0.0]
    halves = []
    with tempfile.TemporaryDirectory() as tmp:
        for name, view in (("scanline", left), ("volume", right)):
            path = os.path.join(tmp, name + ".png")
            SaveScreenshot(path, view, ImageResolution=size)
            reader = vtkPNGReader()
            reader.SetFileName(path)
            reader.Update()
            halves.append(reader.GetOutput())
    both = vtkImageAppend()
    both.SetAppendAxis(0)
    for half in halves:
        both.AddInputData(half)
    writer = vtkPNGWriter()
    writer.SetFileName(args.output)
    writer.SetInputConnection(both.GetOutputPort())
    writer.Write()
    print(f"wrote {args.output}: left 'Scan-line Volume', right stock 'Volume' of the merged grids")
    return 0


if __name__ == "__main__":
    status = main(sys.argv[1:])
    Disconnect()  # Debian's ParaView 5.11 crashes at exit with a live view
    sys.exit(status)
