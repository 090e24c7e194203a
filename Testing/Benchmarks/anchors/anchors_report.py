#!/usr/bin/env python3
"""Writes Testing/Benchmarks/anchors/Anchors.md from the CSV files of `anchors`.

  anchors_report.py TIMES.csv [MEMORY.csv] --command CMD --minutes M > Anchors.md

TIMES.csv: the lines of `anchors --time` (one header line, possibly
repeated by several runs appended). MEMORY.csv: the lines of `anchors
--memory` (header lines skipped). --growth GROWTH.csv: `anchors --time`
lines of this mapper on scenes of growing size and on growing images,
fitted by least squares (and plotted with --plot PNG where matplotlib is
installed). Otherwise only the standard library is used, so that the smoke
run in .ci/run needs nothing else.
"""
import argparse
import csv
import datetime
import math
import os
import sys

LABELS = {
    "scanline1": "this mapper, 1 thread",
    "scanline2": "this mapper, 2 threads",
    "zsweep": "VTK ZSweep",
    "bunyk": "VTK Bunyk ray caster",
    "pt": "VTK projected tetrahedra (Mesa llvmpipe)",
    "pv-volume": "ParaView 'Volume' of the merged blocks",
    "pv-resample": "ParaView 'Volume' of 'Resample To Image'",
}
VTK_MAPPERS = ("zsweep", "bunyk", "pt")
PARAVIEW = ("pv-volume", "pv-resample")
VTK = VTK_MAPPERS + PARAVIEW

# Tarantino 1996, Table 4.2 (elapsed seconds, shuttle, 500x500, SGI Onyx,
# 150 MHz processors) and Table 4.5 (CPU seconds, one processor).
THESIS_SHUTTLE = {1.00: (54.39, 30.66, 16.85), 1.73: (98.88, 56.10, 30.10),
                  2.99: (138.02, 77.67, 41.62), 5.16: (173.80, 97.57, 53.03)}
THESIS_BLUNTFIN = {1: 19.4, 5: 51.4}


def read_rows(path, first_field):
    rows = []
    with open(path, newline="") as f:
        for r in csv.reader(f):
            if not r or r[0] == first_field:
                continue
            rows.append(r)
    return rows


def num(v):
    try:
        x = float(v)
    except ValueError:
        return math.nan
    return x


def fmt_s(x):
    if math.isnan(x):
        return "—"
    return "%.3f" % x if x < 10 else "%.1f" % x


def field(r, k):
    """Column k of a CSV row, "" where a shorter row (ParaView's) has none."""
    return r[k] if k < len(r) else ""


def fit(xs, ys):
    """Least squares y = a + b x: (a, b, R^2)."""
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    if n < 2 or sxx == 0:
        return math.nan, math.nan, math.nan
    b = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx
    a = my - b * mx
    ss = sum((y - my) ** 2 for y in ys)
    res = sum((y - a - b * x) ** 2 for x, y in zip(xs, ys))
    return a, b, (1 - res / ss) if ss > 0 else math.nan


def fit2(xs, ys, ts):
    """Least squares t = a + b x + c y: (a, b, c, R^2), or None."""
    n = len(ts)
    cols = [[1.0] * n, xs, ys]
    m = [[sum(p * q for p, q in zip(ci, cj)) for cj in cols] for ci in cols]
    v = [sum(p * t for p, t in zip(ci, ts)) for ci in cols]
    # Gaussian elimination with partial pivoting on the 3x3 normal equations.
    for i in range(3):
        k = max(range(i, 3), key=lambda r: abs(m[r][i]))
        if abs(m[k][i]) == 0:
            return None
        m[i], m[k], v[i], v[k] = m[k], m[i], v[k], v[i]
        for r in range(i + 1, 3):
            f = m[r][i] / m[i][i]
            m[r] = [a - f * b for a, b in zip(m[r], m[i])]
            v[r] -= f * v[i]
    c = [0.0] * 3
    for i in (2, 1, 0):
        c[i] = (v[i] - sum(m[i][j] * c[j] for j in range(i + 1, 3))) / m[i][i]
    mt = sum(ts) / n
    ss = sum((t - mt) ** 2 for t in ts)
    res = sum((t - c[0] - c[1] * x - c[2] * y) ** 2 for x, y, t in zip(xs, ys, ts))
    return c[0], c[1], c[2], (1 - res / ss) if ss > 0 else math.nan


def growth_section(w, rows, plot):
    """Frame time against triangles (one image size, scenes of growing size)
    and against image size (one scene), as the thesis's Figures 4.8 and 4.9."""
    rows = [r for r in rows if not math.isnan(num(r[5]))]
    sizes = {}
    for r in rows:
        sizes.setdefault(r[2], []).append(r)
    scenes = {}
    for r in rows:
        scenes.setdefault(r[0], []).append(r)
    by_tris = max(sizes.values(), key=lambda v: len({r[0] for r in v}), default=[])
    by_size = max(scenes.values(), key=lambda v: len({r[2] for r in v}), default=[])
    by_tris = list({r[0]: r for r in by_tris}.values())
    by_size = list({r[2]: r for r in by_size}.values())
    w("## Growth")
    w("")
    w("This mapper with 2 threads (medians of 3 frames): the frame time against the")
    w("triangle count, on scenes of growing size at one image size, and against the")
    w("image size on one scene, as in the thesis's Figures 4.8 and 4.9. Each is")
    w("fitted by least squares, t = a + b x; R^2 near 1 means the cost grows")
    w("linearly in x. The fragments column shows what the frames did.")
    w("")
    panels = []
    for title, pts, xname, xof in (
            ("against triangles", by_tris, "triangles", lambda r: num(r[8])),
            ("against image size", by_size, "pixels", lambda r: float(r[2]) ** 2)):
        if len(pts) < 2:
            continue
        pts = sorted(pts, key=xof)
        where = ("%sx%s" % (pts[0][2], pts[0][2]) if xname == "triangles" else pts[0][0])
        w("### %s (%s)" % (title.capitalize(), where))
        w("")
        w("| scene | size | triangles | fragments | points | median frame s | ns/fragment/core |")
        w("|---|---|---|---|---|---|---|")
        for r in pts:
            w("| %s | %s | %s | %s | %s | %s | %s |" % (
                r[0], r[2], r[8], r[7], field(r, 13) or "—", fmt_s(num(r[5])), r[9]))
        w("")
        xs = [xof(r) for r in pts]
        ts = [num(r[5]) for r in pts]
        fr = [num(r[7]) for r in pts]
        a, b, r2 = fit(xs, ts)
        fa, fb, fr2 = fit(fr, ts)
        w("Fits: t = %.3g s + %.3g s x %s (R^2 = %.4f); t = %.3g s + %.3g ns x fragments"
          " (R^2 = %.4f)." % (a, b, xname, r2, fa, fb * 1e9, fr2))
        w("")
        panels.append((title, xname, xs, ts, a, b))
    # Both sets together: the cost per triangle and per fragment at once.
    both = list({(r[0], r[2]): r for r in by_tris + by_size}.values())
    if len(both) >= 4:
        c = fit2([num(r[8]) for r in both], [num(r[7]) for r in both], [num(r[5]) for r in both])
        if c:
            a0, bt, bf, r2 = c
            w("Both sets together (%d frames): t = %.3g s + %.3g ns x triangles + %.3g ns x"
              " fragments (R^2 = %.4f), on 2 threads." % (len(both), a0, bt * 1e9, bf * 1e9, r2))
            w("")
    if plot and panels:
        try:
            import matplotlib
            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
        except ImportError:
            w("(No plot: matplotlib is not installed.)")
            w("")
            return
        fig, axes = plt.subplots(1, len(panels), figsize=(5 * len(panels), 4))
        if len(panels) == 1:
            axes = [axes]
        for ax, (title, xname, xs, ts, a, b) in zip(axes, panels):
            ax.plot(xs, ts, "o", label="measured")
            ax.plot([0, max(xs)], [a, a + b * max(xs)], "-", label="least-squares line")
            ax.set_xlabel(xname)
            ax.set_ylabel("frame s (2 threads)")
            ax.set_title("frame time " + title)
            ax.legend()
        fig.tight_layout()
        fig.savefig(plot, dpi=90)
        w("Plotted in `%s`." % os.path.basename(plot))
        w("")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("times")
    ap.add_argument("memory", nargs="?")
    ap.add_argument("--preset", default="benchmark",
                    help="the CMake preset (build folder) of the tool")
    ap.add_argument("--command", default="Testing/Benchmarks/anchors/run_anchors.sh")
    ap.add_argument("--minutes", type=float, default=math.nan)
    ap.add_argument("--started", help="when the run started, e.g. '2026-12-13 15:40 UTC' "
                    "(default: now, the report's own time)")
    ap.add_argument("--commit", help="the commit the run measured")
    ap.add_argument("--smoke", action="store_true", help="leave out the hand-written notes")
    ap.add_argument("--growth", help="anchors --time lines of the growth runs")
    ap.add_argument("--plot", help="write the growth plot here (needs matplotlib)")
    ap.add_argument("--paraview-errors",
                    help="scene,zoom,size,renderer,rmse,max_error of ParaView's screenshots")
    a = ap.parse_args()

    times = read_rows(a.times, "scene")
    if a.paraview_errors:
        # ParaView's rows get the errors of their screenshots (RGB only) in the
        # first run of each scene, the one whose other rows have errors (the
        # 500x500 runs; the smoke run's only one).
        pv = {}
        for r in read_rows(a.paraview_errors, "scene"):
            pv[(r[0], num(r[1]), r[3])] = (r[4], r[5])
        for r in times:
            key = (r[0], num(r[1]), r[3])
            if key in pv:
                r[:] = (r + [""] * 13)[:13]
                r[10], r[11] = pv[key]
                r[12] = "RMSE over RGB only (a screenshot)"
                del pv[key]
    mem = {}
    if a.memory:
        for r in read_rows(a.memory, "scene"):
            scene, renderer, before, peak, tets = r[:5]
            mem[(scene, renderer)] = (num(before), num(peak), num(tets))

    out = []
    w = out.append
    w("# Against the anchors: VTK's CPU volume mappers")
    w("")
    when = a.started or datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M UTC")
    took = "" if math.isnan(a.minutes) else " (%.0f minutes)" % a.minutes
    at = " at commit %s" % a.commit if a.commit else ""
    w("Made by `%s`%s, started %s%s, on this project's shared" % (a.command, at, when, took))
    w("2-core machine (Debian 12, ParaView 5.11's VTK, the `%s` preset;" % a.preset)
    w("offscreen windows on Mesa llvmpipe). Each renderer has its own window; the")
    w("renderers take turns round after round, in reverse order every other round,")
    w("and the median of the rounds is kept (the first frame, which builds the")
    w("renderer's data, is not in the median). Times are whole window frames, drawing")
    w("included, on each scene's smooth transfer function and camera of the accuracy")
    w("report, zoomed by the thesis's scale factor. VTK's mappers render the merged,")
    w("tetrahedralised cells; that preprocessing is timed once per scene and given in")
    w("their *preprocessing* column, with their own first-frame extra. ParaView's rows")
    w("(`anchors_paraview.py` in pvpython, on the same blocks, array, functions and")
    w("camera) are the stock 'Volume' representation of the blocks merged by")
    w("MergeBlocks, with its default mapper, and of 'Resample To Image' with its default")
    w("sampling dimensions; their preprocessing is the filter's execution.")
    w("")
    w("Columns: *preprocessing*, seconds once per dataset (this mapper: its scene")
    w("build and pre-integration table as it times them, `GetLastSceneBuildTime` +")
    w("`GetLastPreIntegrationBuildTime`; the psi table is built once per process and")
    w("size, so only the first scene's row shows it); *median frame*,")
    w("seconds; *ratio*, the renderer's frame time over this mapper's with 2 threads,")
    w("measured side by side; *fragments* and *ns/fragment/core*, this mapper's")
    w("pixel-face crossings and frame time x cores / fragments; *peak MiB*, the")
    w("process's peak resident set above what it held with the scene loaded, from")
    w("a separate `anchors --memory` process per renderer (VTK rows include their")
    w("tetrahedralised copy); *RMSE* and *max error*, of the renderer's image")
    w("against the ground truth (`Testing/GroundTruth`, dense sampling of the data's")
    w("own interpolant, step 1/800 of the diagonal) at 128x128 in the 500x500 runs (16x16")
    w("in the smoke run), over premultiplied RGBA in [0, 1] (ParaView's rows: over RGB")
    w("only, from their screenshots on black), each renderer's defaults")
    w("(this mapper stops a ray at opacity 0.99):")
    w("this mapper's float image, VTK's 8-bit framebuffer (quantisation alone about")
    w("1.1e-3 RMSE). On overlapping grids VTK's mappers see the merged cells, whose")
    w("overlap they cannot resolve: their error there is what merging costs.")
    w("")

    groups = {}
    order = []
    for r in times:
        key = (r[0], num(r[1]), int(r[2]))
        if key not in groups:
            groups[key] = []
            order.append(key)
        groups[key].append(r)

    summary = []
    for key in order:
        scene, zoom, size = key
        rows = groups[key]
        ours = next((num(r[5]) for r in rows if r[3] == "scanline2"), math.nan)
        w("## %s, scale %g, %dx%d" % (scene, zoom, size, size))
        w("")
        w("| renderer | preprocessing s | median frame s | frames | ratio | fragments | "
          "ns/fragment/core | peak MiB | RMSE | max error | note |")
        w("|---|---|---|---|---|---|---|---|---|---|---|")
        for r in rows:
            (_, _, _, ren, prep, med, frames, frags, tris, nsf, rmse, maxe,
             note) = (r + [""] * 13)[:13]
            m = num(med)
            ratio = m / ours if ours > 0 and not math.isnan(m) else math.nan
            peak = "—"
            if (scene, ren) in mem:
                before, pk, _ = mem[(scene, ren)]
                peak = "%.0f" % max(0.0, pk - before)
            err = lambda v: v if v not in ("", "nan") else "—"
            w("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                LABELS.get(ren, ren), fmt_s(num(prep)), fmt_s(m), frames,
                "—" if math.isnan(ratio) else "%.2f" % ratio,
                frags if frags not in ("", "0") else "—",
                err(nsf), peak, err(rmse), err(maxe), note))
        w("")
        vtk = [num(r[5]) for r in rows if r[3] in VTK_MAPPERS and not math.isnan(num(r[5]))]
        pvr = [num(r[5]) for r in rows if r[3] in PARAVIEW and not math.isnan(num(r[5]))]
        ours_err = next((num((r + [""] * 13)[10]) for r in rows if r[3] == "scanline2"), math.nan)
        vtk_err = [num((r + [""] * 13)[10]) for r in rows if r[3] in VTK_MAPPERS]
        vtk_err = [e for e in vtk_err if not math.isnan(e)]
        lower = "—" if math.isnan(ours_err) or not vtk_err else (
            "yes (%.2g against %.2g and up)" % (ours_err, min(vtk_err))
            if ours_err <= min(vtk_err) else "no (%.2g against %.2g)" % (ours_err, min(vtk_err)))
        if vtk and ours > 0:
            summary.append((scene, zoom, size, min(vtk) / ours,
                            min(pvr) / ours if pvr else math.nan, lower))

    if summary:
        w("## Speed against the fastest anchor")
        w("")
        w("The target is 5x faster than the fastest VTK mapper run here")
        w("(ZSweep, Bunyk, projected tetrahedra) on every scene; below 2x is a miss to")
        w("explain. *speed-up* = that mapper's median frame / this mapper's (2")
        w("threads). *against ParaView* is the same against the faster of ParaView's two")
        w("rows, where they ran ('Resample To Image' trades the cells for a")
        w("resampled image: see its RMSE in the scene tables).")
        w("")
        w("Also asked: faster than every VTK mapper (speed-up > 1) with an RMSE no")
        w("larger than theirs (where errors were measured).")
        w("")
        w("| scene | scale | size | speed-up | 5x target | against ParaView | "
          "lower RMSE than every VTK mapper |")
        w("|---|---|---|---|---|---|---|")
        for scene, zoom, size, s, spv, lower in summary:
            verdict = "met (>= 5)" if s >= 5 else ("short of 5, >= 2" if s >= 2 else "missed (< 2)")
            w("| %s | %g | %d | %.2f | %s | %s | %s |" % (
                scene, zoom, size, s, verdict, "—" if math.isnan(spv) else "%.2f" % spv, lower))
        w("")

    shuttle = [(num(r[5])) for r in times
               if r[0] == "shuttle" and num(r[1]) == 1 and r[2] == "500" and r[3] == "scanline2"]
    if shuttle:
        w("## The shuttle target")
        w("")
        w("The target is under 0.5 s per frame on the synthetic shuttle at scale 1,")
        w("500x500, 2 threads (the thesis: 54.39 s on one 150 MHz processor, 16.85 s on")
        w("four). Measured here: %.3f s, %s." % (
            shuttle[0], "met" if shuttle[0] < 0.5 else "missed by %.1fx" % (shuttle[0] / 0.5)))
        w("")

    floor_rows = [r for r in times if r[3] in ("scanline1", "scanline2")
                  and not math.isnan(num(field(r, 16)))]
    if floor_rows:
        w("## Against the floor")
        w("")
        w("The target is frame times within 2x of a floor: the fragment count x")
        w("the cost per fragment of the bare compositing loop on pre-sorted data,")
        w("over the cores. The loop (`CompositingFloor.h`) is measured in the same")
        w("run, once per scene and size, on that scene's transfer function, at its")
        w("mean fragments per covered pixel (pixels with any opacity): one table")
        w("lookup, one `expm1` and the accumulation per fragment, and nothing this")
        w("mapper also does (triangles, spans, the per-pixel depth order, scalar")
        w("interpolation, pre-integration). *ratio* = median frame x cores /")
        w("(fragments x floor).")
        w("")
        w("| scene | scale | size | threads | fragments | per pixel | floor ns/fragment | "
          "ns/fragment/core | ratio | within 2x |")
        w("|---|---|---|---|---|---|---|---|---|---|")
        for r in floor_rows:
            ratio = num(field(r, 16))
            w("| %s | %g | %s | %s | %s | %.1f | %.1f | %s | %.2f | %s |" % (
                r[0], num(r[1]), r[2], "1" if r[3] == "scanline1" else "2", r[7],
                num(field(r, 14)), num(field(r, 15)), r[9], ratio,
                "yes" if ratio <= 2 else "no"))
        w("")

    if a.growth:
        growth_section(w, read_rows(a.growth, "scene"), a.plot)

    if mem:
        w("## Peak memory")
        w("")
        w("The process's peak resident set above the scene loaded (window open), one")
        w("`anchors --memory RENDERER --scene S --size 500` process per row, one frame;")
        w("*per triangle* divides this mapper's by its triangle count, *per tetrahedron*")
        w("VTK's by the tetrahedra they were given.")
        w("")
        w("| scene | this mapper MiB | bytes per triangle | bytes per point | lowest VTK MiB | which | bytes per tetrahedron | ratio |")
        w("|---|---|---|---|---|---|---|---|")
        scenes = []
        for (scene, _) in mem:
            if scene not in scenes:
                scenes.append(scene)
        tris, points = {}, {}
        for r in sorted(times, key=lambda r: r[2] != "500"):  # 500x500 rows first
            if r[3] == "scanline2" and num(r[8]) > 0:
                tris.setdefault(r[0], num(r[8]))
                points.setdefault(r[0], num(field(r, 13)))
        for scene in scenes:
            if (scene, "scanline2") not in mem:
                continue
            b, p, _ = mem[(scene, "scanline2")]
            ours = max(0.0, p - b)
            vtk = [(max(0.0, mem[(scene, r)][1] - mem[(scene, r)][0]), r, mem[(scene, r)][2])
                   for r in VTK if (scene, r) in mem and not math.isnan(mem[(scene, r)][1])]
            per_tri = ours * 2**20 / tris[scene] if tris.get(scene) else math.nan
            per_pt = ours * 2**20 / points[scene] if points.get(scene, 0) > 0 else math.nan
            pt = "—" if math.isnan(per_pt) else "%.0f" % per_pt
            if vtk:
                low, which, tets = min(vtk)
                per_tet = low * 2**20 / tets if tets > 0 else math.nan
                w("| %s | %.0f | %s | %s | %.0f | %s | %s | %s |" % (
                    scene, ours, "—" if math.isnan(per_tri) else "%.0f" % per_tri, pt, low,
                    LABELS[which], "—" if math.isnan(per_tet) else "%.0f" % per_tet,
                    "%.2f" % (ours / low) if low > 0 else "—"))
            else:
                w("| %s | %.0f | %s | %s | — | — | — | — |" % (
                    scene, ours, "—" if math.isnan(per_tri) else "%.0f" % per_tri, pt))
        w("")

    w("## The thesis's figures (1996, SGI Onyx, 150 MHz processors)")
    w("")
    w("Not measured here: Tarantino's Table 4.2 (elapsed seconds, the NASA shuttle,")
    w("500x500) and Table 4.5 (CPU seconds, one processor), for comparison with the")
    w("shuttle and blunt fin rows above.")
    w("")
    w("| scene | scale | 1 processor s | 2 processors s | 4 processors s |")
    w("|---|---|---|---|---|")
    for zoom, (p1, p2, p4) in sorted(THESIS_SHUTTLE.items()):
        w("| shuttle (Table 4.2) | %g | %g | %g | %g |" % (zoom, p1, p2, p4))
    for zoom, p1 in sorted(THESIS_BLUNTFIN.items()):
        w("| blunt fin (Table 4.5) | %g | %g | — | — |" % (zoom, p1))
    w("")
    notes = os.path.join(os.path.dirname(os.path.abspath(__file__)), "anchors_notes.md")
    if os.path.exists(notes) and not a.smoke:
        with open(notes) as f:
            w(f.read().rstrip("\n"))
        w("")
    sys.stdout.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
