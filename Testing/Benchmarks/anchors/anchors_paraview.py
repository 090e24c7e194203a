"""ParaView's stock volume rendering on the anchors' scenes (anchors/run_anchors.sh).

    pvpython Testing/Benchmarks/anchors/anchors_paraview.py DIR SCENE --zoom Z --size N --runs R

DIR holds SCENE.vtm and SCENE.json, written by `anchors --describe`: the
same blocks, array, smooth transfer function and camera that `anchors
--time` uses. Two rows, each in its own view, taking turns round after
round like the C++ tool's renderers:

- pv-volume: the blocks merged (MergeBlocks, what the stock 'Volume'
  representation needs for curvilinear and unstructured blocks) and shown as
  'Volume' with ParaView's default mapper;
- pv-resample: 'Resample To Image' with its default sampling dimensions,
  shown as 'Volume' (ParaView's smart volume mapper).

Prints CSV lines in the format of `anchors --time` (no fragment counts or
errors): preprocessing is the filter's execution plus the first frame's
extra over the median, timed with time.perf_counter around
UpdatePipeline() and Render(). Not a test: nothing here passes or fails.
"""
import argparse
import json
import os
import statistics
import sys
import time

from paraview.simple import (ColorBy, CreateView, Disconnect, GetColorTransferFunction,
                             GetOpacityTransferFunction, MergeBlocks, Render, ResampleToImage,
                             SaveScreenshot, Show, XMLMultiBlockDataReader)


def make_view(size, d, zoom):
    view = CreateView("RenderView")
    view.ViewSize = [size, size]
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [0.0, 0.0, 0.0]
    return view


def place_camera(view, d):
    view.CameraPosition = d["position"]
    view.CameraFocalPoint = d["focalPoint"]
    view.CameraViewUp = d["viewUp"]
    view.CameraViewAngle = d["viewAngle"]


def apply_functions(d):
    """The tool's colour and opacity functions, after ColorBy rescaled them."""
    lut = GetColorTransferFunction(d["array"])
    lut.AutomaticRescaleRangeMode = "Never"
    lut.ColorSpace = "RGB"
    lut.RGBPoints = d["rgbPoints"]
    pwf = GetOpacityTransferFunction(d["array"])
    pwf.Points = d["opacityPoints"]


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("dir")
    p.add_argument("scene")
    p.add_argument("--zoom", type=float, default=1.0)
    p.add_argument("--size", type=int, default=500)
    p.add_argument("--runs", type=int, default=5)
    p.add_argument("--screenshots", help="write PREFIX-ROW.png of each row's view")
    a = p.parse_args(argv)
    with open(os.path.join(a.dir, a.scene + ".json")) as f:
        d = json.load(f)
    assoc = "CELLS" if d["cellData"] else "POINTS"
    reader = XMLMultiBlockDataReader(FileName=[os.path.join(a.dir, a.scene + ".vtm")])
    reader.UpdatePipeline()

    rows = []
    for name, make in (("pv-volume", lambda: MergeBlocks(Input=reader)),
                       ("pv-resample", lambda: ResampleToImage(Input=reader))):
        t0 = time.perf_counter()
        src = make()
        src.UpdatePipeline()
        filter_s = time.perf_counter() - t0
        view = make_view(a.size, d, a.zoom)
        display = Show(src, view)
        display.SetRepresentationType("Volume")
        ColorBy(display, (assoc, d["array"]))
        display.ScalarOpacityUnitDistance = d["unitDistance"]
        rows.append({"name": name, "view": view, "filter": filter_s, "seconds": []})
    apply_functions(d)  # after ColorBy, which rescales them to the data
    for r in rows:
        Render(r["view"])  # paraview.simple resets the camera on the first render
        place_camera(r["view"], d)
        t0 = time.perf_counter()
        Render(r["view"])
        r["first"] = time.perf_counter() - t0
    for k in range(a.runs):
        for r in (rows if k % 2 == 0 else rows[::-1]):
            t0 = time.perf_counter()
            Render(r["view"])
            r["seconds"].append(time.perf_counter() - t0)
    if a.screenshots:
        for r in rows:
            SaveScreenshot("%s-%s.png" % (a.screenshots, r["name"]), r["view"],
                           ImageResolution=[a.size, a.size])
    for r in rows:
        m = statistics.median(r["seconds"])
        prep = r["filter"] + max(0.0, r["first"] - m)
        print("%s,%g,%d,%s,%.6f,%.6f,%d,0,0,nan,nan,nan," % (
            a.scene, a.zoom, a.size, r["name"], prep, m, len(r["seconds"])), flush=True)
    return 0


if __name__ == "__main__":
    status = main(sys.argv[1:])
    Disconnect()  # Debian's ParaView 5.11 crashes at exit with a live view
    sys.exit(status)
