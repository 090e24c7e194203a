"""The scene of the parallel tests and of the parallel benchmark (its report
is in Testing/Benchmarks), for pvbatch run serially or under mpirun, and
for a pvpython client of an MPI pvserver.

As a script (pvbatch):
  scanline_parallel_scene.py OUT_PREFIX [--pieces 0,1,0] [--source overlap|shuttle|ghosts]
      [--size W H] [--frames N] [--kdtree] [--partitions N]
renders the overlap demo (or the synthetic shuttle) with block b generated
on process pieces[b] (BlockPieces), saves OUT_PREFIX-<k>.png for each of two
views and writes OUT_PREFIX.json: what rank 0's representation reported
(processes, its grids, fragments, bytes, times) per view. The source
"ghosts" is a tetrahedralised wavelet spread over the processes by
RedistributeDataSet, with one layer of ghost cells (duplicates of the
neighbours' cells) from the ghost cells generator, rendered under Sum:
each cell must count once, as in a serial render. --partitions N makes it
N pieces (RedistributeDataSet's NumberOfPartitions; 0, the default: one per
process), so that with fewer pieces than processes some hold nothing.

FXAA is off: it filters the composited image of a parallel render, not the
serial one, so with it the two differ at edges (measured: up to 5 of 255).
"""
import json
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scanline_test_utils as u
from paraview.simple import *

INFO = ["LastRenderProcesses", "LastRenderNumberOfGrids", "LastRenderFragmentCount",
        "LastRenderBytesSent", "LastRenderBytesReceived", "LastRenderDistributeTime",
        "LastRenderExchangeTime", "LastRenderGatherTime", "LastRenderScanTime",
        "LastRenderTrianglesReused", "LastRenderCulledTriangleCount", "LastRenderKdTreeInUse",
        "LastRenderBytesTotal", "LastRenderMaxDistributeTime",
        "LastRenderMaxExchangeTime", "LastRenderMaxScanTime",
        "LastRenderSuspendedDepthPeelingForVolumes"]

VIEWS = [(30, 20), (-50, 35)]  # azimuth, elevation after a reset


def build(pieces=None, source="overlap", size=(240, 200), kdtree=False, partitions=0):
    """The view and representation of the scene, ready to render. With
    `kdtree`, through the Scan-line K-d Tree filter (each rank builds the
    tree of its own blocks) and with a restrict box the tree culls to."""
    view = u.make_view(size)
    view.Background = [0.1, 0.2, 0.3]
    view.UseFXAA = 0
    if source == "shuttle":
        src = ScanlineSyntheticShuttle()
        array = ("POINTS", "Density")
    elif source == "ghosts":
        wavelet = Wavelet()
        wavelet.WholeExtent = [-6, 6, -6, 6, -6, 6]
        spread = RedistributeDataSet(Input=Tetrahedralize(Input=wavelet))
        spread.NumberOfPartitions = partitions
        src = u.ghost_cells(spread)
        array = ("POINTS", "RTData")
    else:
        src = ScanlineOverlapDemo()
        src.Resolution = 17
        array = ("POINTS", "Field")
    if pieces and source != "ghosts":
        src.BlockPieces = list(pieces)
    shown = ScanlineKdTree(Input=src) if kdtree else src
    rep = Show(shown, view)
    rep.SetRepresentationType("Scan-line Volume")
    u.colour_volume(rep, array)
    if source == "ghosts":
        # Subdivided: what Sum integrates wherever grids may overlap (the
        # processes' pieces), and so also where one grid cannot (serial).
        rep.OverlapPolicy = "Sum"
        rep.IntegrationMethod = "Subdivided"
        # ParaView's default is about one cell length from the cell count,
        # which counts the ghost cells.
        rep.ScalarOpacityUnitDistance = 2.0
    if kdtree:
        rep.UseRestrictBox = 1
        rep.RestrictBoxPosition = [-0.8, -0.9, -0.7]
        rep.RestrictBoxScale = [1.3, 1.5, 1.6]
    return view, rep


def look(view, k):
    """View k, the same however often it is set (from a fixed start)."""
    cam = view.GetActiveCamera()
    cam.SetFocalPoint(0, 0, 0)
    cam.SetPosition(0, 0, 1)
    cam.SetViewUp(0, 1, 0)
    view.ResetCamera()
    cam.Azimuth(VIEWS[k][0])
    cam.Elevation(VIEWS[k][1])
    cam.OrthogonalizeViewUp()
    view.ResetCamera()


def report(rep):
    return {name: u.info(rep, name) for name in INFO}


def main():
    args = sys.argv[1:]
    prefix = args[0]
    pieces, source, size, frames, kdtree, partitions = None, "overlap", (240, 200), 1, False, 0
    k = 1
    while k < len(args):
        if args[k] == "--pieces":
            pieces = [int(p) for p in args[k + 1].split(",")]
            k += 2
        elif args[k] == "--source":
            source = args[k + 1]
            k += 2
        elif args[k] == "--size":
            size = (int(args[k + 1]), int(args[k + 2]))
            k += 3
        elif args[k] == "--frames":
            frames = int(args[k + 1])
            k += 2
        elif args[k] == "--partitions":
            partitions = int(args[k + 1])
            k += 2
        elif args[k] == "--kdtree":
            kdtree = True
            k += 1
        else:
            raise SystemExit("unknown argument %s" % args[k])
    u.load_plugin(globals())
    view, rep = build(pieces, source, size, kdtree, partitions)
    out = {"pieces": pieces, "source": source, "size": list(size), "views": []}
    for v in range(len(VIEWS)):
        # Timed frames: the camera turns by 0.01 degree and back, so every
        # frame is a whole one (an unchanged view exchanges nothing).
        cam = view.GetActiveCamera()
        times = []
        for f in range(max(1, frames)):
            look(view, v)
            if f % 2 == 0:
                cam.Azimuth(0.01)
            t0 = time.perf_counter()
            view.StillRender()
            times.append(time.perf_counter() - t0)
        look(view, v)
        view.StillRender()
        entry = report(rep)
        entry["frame_seconds"] = sorted(times)[len(times) // 2]
        entry["frames"] = len(times)
        t0 = time.perf_counter()
        view.StillRender()  # nothing changed: the triangles are reused
        entry["repeat_seconds"] = time.perf_counter() - t0
        entry["repeat_reused"] = u.info(rep, "LastRenderTrianglesReused")
        SaveScreenshot("%s-%d.png" % (prefix, v), view, ImageResolution=list(size),
                       TransparentBackground=0)
        out["views"].append(entry)
    # A transfer function edit at the last view: the triangles stay valid.
    pwf = GetOpacityTransferFunction(rep.ColorArrayName[1])
    points = list(pwf.Points)
    points[5] = 0.4  # the top of the opacity ramp
    pwf.Points = points
    view.StillRender()
    out["edited"] = report(rep)
    SaveScreenshot("%s-tf.png" % prefix, view, ImageResolution=list(size), TransparentBackground=0)
    with open(prefix + ".json", "w") as f:
        json.dump(out, f, indent=1)
    print("wrote %s-*.png and %s.json" % (prefix, prefix), flush=True)


if __name__ == "__main__":
    main()
