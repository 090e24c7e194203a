"""Frame times of Scan-line Volume and of ParaView's stock 'Volume' on the
same distributed blocks, for pvbatch run serially or under mpirun.

    [mpirun -np P] pvbatch Testing/Benchmarks/parallel/parallel_paraview.py DIR SCENE \\
        --plugin ScanlineVolume.so --size N --runs R [--renderers scanline,pv-volume] \\
        [--screenshots PREFIX]

DIR holds SCENE.vtm and SCENE.json, written by `anchors --describe`: the
blocks, array, transfer function and camera of the anchors' benchmark. The
reader spreads the blocks over the ranks. Rows, each in its own view, taking
turns frame after frame:

- scanline: the blocks as 'Scan-line Volume' (sort-first over the ranks);
With --pieces the shuttle source itself spreads the blocks as chosen.

- pv-volume: the blocks merged (MergeBlocks, per rank) and shown as 'Volume'
  with ParaView's default mapper: ParaView redistributes the cells over the
  ranks for its ordered compositing.

Every frame turns the camera by 0.01 degree, and back the next, so each is a
whole frame (an unchanged view would reuse the triangles). FXAA is off.
Prints one CSV line per row (header first): rank 0's view of the last
frame's exchange for the scanline row. Not a test: nothing passes or fails.
"""
import argparse
import json
import os
import statistics
import sys
import time

from paraview import servermanager
from paraview.simple import (ColorBy, CreateView, LoadPlugin, MergeBlocks, Render,
                             SaveScreenshot, Show, XMLMultiBlockDataReader)

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "anchors"))
from anchors_paraview import apply_functions, place_camera  # noqa: E402

INFO = ["LastRenderFragmentCount", "LastRenderBytesTotal", "LastRenderBytesSent",
        "LastRenderBytesReceived", "LastRenderMaxDistributeTime", "LastRenderMaxExchangeTime",
        "LastRenderMaxScanTime", "LastRenderGatherTime", "LastRenderTrianglesReused"]


def info(rep, name):
    rep.SMProxy.UpdatePropertyInformation()
    return rep.SMProxy.GetProperty(name).GetElement(0)


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("dir")
    p.add_argument("scene")
    p.add_argument("--plugin", required=True)
    p.add_argument("--size", type=int, default=500)
    p.add_argument("--runs", type=int, default=5)
    p.add_argument("--renderers", default="scanline,pv-volume")
    p.add_argument("--screenshots")
    p.add_argument("--pieces", help="scene shuttle only: the shuttle source itself, block b "
                   "on rank pieces[b] (BlockPieces), instead of the reader's spread")
    a = p.parse_args(argv)
    LoadPlugin(a.plugin, remote=False, ns=globals())
    ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
    with open(os.path.join(a.dir, a.scene + ".json")) as f:
        d = json.load(f)
    assoc = "CELLS" if d["cellData"] else "POINTS"
    if a.pieces:
        # The same blocks as the .vtm (anchors' scene "shuttle" is this
        # source at scale 1), spread over the ranks as chosen.
        reader = ScanlineSyntheticShuttle(Scale=1.0)
        reader.BlockPieces = [int(x) for x in a.pieces.split(",")]
    else:
        reader = XMLMultiBlockDataReader(FileName=[os.path.join(a.dir, a.scene + ".vtm")])
    reader.UpdatePipeline()
    rows = []
    for name in a.renderers.split(","):
        t0 = time.perf_counter()
        src = MergeBlocks(Input=reader) if name == "pv-volume" else reader
        src.UpdatePipeline()
        filter_s = time.perf_counter() - t0 if name == "pv-volume" else 0.0
        view = CreateView("RenderView")
        view.ViewSize = [a.size, a.size]
        view.OrientationAxesVisibility = 0
        view.UseColorPaletteForBackground = 0
        view.Background = [0.0, 0.0, 0.0]
        view.UseFXAA = 0
        display = Show(src, view)
        display.SetRepresentationType("Scan-line Volume" if name == "scanline" else "Volume")
        ColorBy(display, (assoc, d["array"]))
        display.ScalarOpacityUnitDistance = d["unitDistance"]
        rows.append({"name": name, "view": view, "rep": display, "filter": filter_s,
                     "seconds": []})
    apply_functions(d)  # after ColorBy, which rescales them to the data

    def place(view, turn):
        place_camera(view, d)
        if turn:
            view.GetActiveCamera().Azimuth(0.01)

    for r in rows:
        Render(r["view"])  # paraview.simple resets the camera on the first render
        place(r["view"], False)
        t0 = time.perf_counter()
        Render(r["view"])
        r["first"] = time.perf_counter() - t0
    for k in range(a.runs):
        for r in (rows if k % 2 == 0 else rows[::-1]):
            place(r["view"], k % 2 == 0)
            t0 = time.perf_counter()
            Render(r["view"])
            r["seconds"].append(time.perf_counter() - t0)
            if r["name"] == "scanline":
                r["info"] = {n: info(r["rep"], n) for n in INFO}
    if a.screenshots:
        for r in rows:
            place(r["view"], False)
            SaveScreenshot("%s-%s.png" % (a.screenshots, r["name"]), r["view"],
                           ImageResolution=[a.size, a.size])
    print("scene,ranks,size,renderer,prep_s,median_s,frames," + ",".join(INFO), flush=True)
    for r in rows:
        m = statistics.median(r["seconds"])
        prep = r["filter"] + max(0.0, r["first"] - m)
        extra = r.get("info", {})
        print("%s,%d,%d,%s,%.6f,%.6f,%d,%s" % (
            a.scene, ranks, a.size, r["name"], prep, m, len(r["seconds"]),
            ",".join(str(extra.get(n, "")) for n in INFO)), flush=True)
    return 0


if __name__ == "__main__":
    # No sys.exit: under mpirun rank 0 must leave through pvbatch's own
    # finalisation, which the other ranks wait for.
    main(sys.argv[1:])
