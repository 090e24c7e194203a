"""Blunt fin (PLOT3D) as a 'Scan-line Volume' in pvpython, saved as a screenshot.

    xvfb-run -a pvpython Examples/pvpython_bluntfin.py \\
        --plugin build/release/lib/paraview-*/plugins/ScanlineVolume/ScanlineVolume.so \\
        --data ../shared/data -o bluntfin.png

The colour map is ParaView's 'Cool to Warm' preset over the density range
0.2..5 and the opacity a linear ramp. With --settings the script writes the
view, the preset (as ParaView's preset JSON) and the ramp, so that
`scanline-render` can be run with the same transfer function: the test that
runs this script does exactly that and compares the two images.
"""
import argparse
import json
import os
import sys

from paraview import servermanager
from paraview.simple import (ColorBy, Disconnect, GetActiveViewOrCreate,
                             GetColorTransferFunction, GetOpacityTransferFunction, LoadPlugin,
                             PLOT3DReader, Render, SaveScreenshot, Show)

PRESET = "Cool to Warm"
RANGE = [0.2, 5.0]
OPACITY = [0.2, 0.0, 5.0, 0.6]  # s, opacity
UNIT_DISTANCE = 0.8
CAMERA = {"position": [-14.0, 22.0, 20.0], "focal": [3.3, 4.2, 2.9], "up": [0.0, 0.0, 1.0],
          "angle": 30.0}


def preset_json(name):
    """ParaView's definition of a colour-map preset, as its preset JSON."""
    presets = servermanager.vtkSMTransferFunctionPresets.GetInstance()
    for i in range(presets.GetNumberOfPresets()):
        if presets.GetPresetName(i) == name:
            return json.loads(presets.GetPresetAsString(i))
    raise KeyError(name)


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--plugin", required=True, help="path of ScanlineVolume.so")
    p.add_argument("--data", required=True, help="the shared data folder")
    p.add_argument("--size", default="400x300")
    p.add_argument("-o", "--output", default="bluntfin.png")
    p.add_argument("--settings", help="write the view and transfer function as JSON here")
    args = p.parse_args(argv)
    width, height = (int(v) for v in args.size.split("x"))

    LoadPlugin(args.plugin, remote=False, ns=globals())
    reader = PLOT3DReader(FileName=os.path.join(args.data, "bluntfin", "bluntfinxyz.bin"),
                          QFileName=[os.path.join(args.data, "bluntfin", "bluntfinq.bin")])
    reader.BinaryFile = 1
    reader.MultiGrid = 0
    reader.HasByteCount = 0
    reader.IBlanking = 0
    reader.ByteOrder = "BigEndian"
    reader.UpdatePipeline()

    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = [width, height]
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [0.0, 0.0, 0.0]
    display = Show(reader, view)
    display.SetRepresentationType("Scan-line Volume")
    ColorBy(display, ("POINTS", "Density"))
    lut = GetColorTransferFunction("Density")
    lut.AutomaticRescaleRangeMode = "Never"
    lut.ApplyPreset(PRESET, True)
    lut.RescaleTransferFunction(RANGE[0], RANGE[1])
    pwf = GetOpacityTransferFunction("Density")
    pwf.Points = [OPACITY[0], OPACITY[1], 0.5, 0.0, OPACITY[2], OPACITY[3], 0.5, 0.0]
    display.ScalarOpacityUnitDistance = UNIT_DISTANCE
    Render(view)  # paraview.simple resets the camera on a view's first render
    view.CameraPosition = CAMERA["position"]
    view.CameraFocalPoint = CAMERA["focal"]
    view.CameraViewUp = CAMERA["up"]
    view.CameraViewAngle = CAMERA["angle"]
    Render(view)
    SaveScreenshot(args.output, view, ImageResolution=[width, height])
    if args.settings:
        with open(args.settings, "w") as f:
            json.dump({"preset": preset_json(PRESET), "range": RANGE, "opacity": OPACITY,
                       "unitDistance": UNIT_DISTANCE, "camera": CAMERA,
                       "size": [width, height]}, f)
    print(f"wrote {args.output}")
    return 0


if __name__ == "__main__":
    status = main(sys.argv[1:])
    # End the session first: Debian's ParaView 5.11 crashes in the render
    # view's destructor if the interpreter exits with the view alive.
    Disconnect()
    sys.exit(status)
