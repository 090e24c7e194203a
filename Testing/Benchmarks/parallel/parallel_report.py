"""Writes Parallel.md from the CSV files of Testing/Benchmarks/parallel/parallel.sh.

  parallel_report.py Parallel.csv Parallel-errors.csv --growth Parallel-growth.csv
      --command CMD --started T --commit C --minutes M > Parallel.md

Parallel.csv: one line per (renderer, ranks, threads): scene, ranks, size,
renderer, prep_s, median_s, frames, rank 0's information properties of the
last frame (Scan-line rows), threads. Parallel-errors.csv: renderer, rmse,
max_error of each renderer's 128x128 screenshot on 2 ranks. Parallel-growth.csv:
`anchors --time` on the shuttle and the 10x shuttle, one process with 2 threads,
in the same run: the model's frame ratio and both scenes' triangle IDs.
"""
import argparse
import csv
import math

BAND_LINES = 8  # YBuckets::kBandLines: the smallest unit of rows a rank owns


def spread_name(r):
    if r.get("ranks") == "1":
        return "—"
    return {"reader": "the reader (count)", "balanced": "size (BlockPieces)"}.get(
        r.get("spread", ""), r.get("spread", ""))


def num(s):
    try:
        return float(s)
    except (TypeError, ValueError):
        return math.nan


def growth_rows(path, size):
    """scene -> (median frame s, triangle IDs) of the shuttle and the 10x
    shuttle at SIZE, this mapper on 2 threads (anchors --time's CSV)."""
    out = {}
    for r in csv.DictReader(open(path)):
        if r.get("scene") in ("shuttle", "shuttle10") and r.get("renderer") == "scanline2" \
                and r.get("size") == size:
            out[r["scene"]] = (num(r["median_s"]), num(r["triangles"]))
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("times")
    ap.add_argument("errors")
    ap.add_argument("--growth", required=True, help="Parallel-growth.csv of the same run")
    ap.add_argument("--command", default="Testing/Benchmarks/parallel/parallel.sh")
    ap.add_argument("--started", default="")
    ap.add_argument("--commit", default="")
    ap.add_argument("--minutes", type=float, default=math.nan)
    ap.add_argument("--load", default="", help="load averages at the start and the end")
    a = ap.parse_args()
    header = ["scene", "ranks", "size", "renderer", "prep_s", "median_s", "frames", "fragments",
              "bytes_total", "bytes_sent", "bytes_received", "max_distribute_s",
              "max_exchange_s", "max_scan_s", "gather_s", "reused", "threads", "spread"]
    rows = [dict(zip(header, r)) for r in csv.reader(open(a.times)) if r]
    errors = {r[0]: (num(r[1]), num(r[2])) for r in csv.reader(open(a.errors)) if len(r) >= 3}
    out = []
    w = out.append
    size = rows[0]["size"] if rows else "?"
    scene = rows[0]["scene"] if rows else "?"
    growth = growth_rows(a.growth, size)
    triangles = growth.get(scene, (math.nan, math.nan))[1]
    w("# Parallel rendering on MPI")
    w("")
    w("Made by `%s` at commit %s, started %s (%.0f minutes), on this project's shared"
      % (a.command, a.commit, a.started, a.minutes))
    w("2-core machine: Debian 12, ParaView 5.11 (pvbatch, Open MPI 4.1 over shared memory),")
    w("Mesa llvmpipe. Scene `%s` (the synthetic shuttle, 9 intersecting grids, %.0f"
      % (scene, triangles))
    w("triangle IDs) at %sx%s, with the anchors' camera and transfer function (`anchors" % (size, size))
    w("--describe`). The blocks come from one `.vtm` through ParaView's reader, which spreads")
    w("them over the ranks by their count, or (rows *size (BlockPieces)*) from the shuttle")
    w("source itself, which puts blocks of about equal total size on each rank.")
    w("Frame times are medians of whole frames: each frame turns the camera by 0.01 degree")
    w("and back (an unchanged view would exchange nothing), renderers taking turns, FXAA off.")
    w("The statistics are rank 0's information properties of the last frame: bytes all")
    w("ranks sent, and the slowest rank's phases.")
    if a.load:
        w("The machine is shared: %s. Ranks and threads compete with whatever else"
          % a.load)
        w("runs, so the 2-rank rows suffer most when it is busy.")
    w("")
    w("## Frame time")
    w("")
    base = next((num(r["median_s"]) for r in rows
                 if r["renderer"] == "scanline" and r["ranks"] == "1" and r["threads"] == "2"),
                math.nan)
    w("| renderer | ranks | threads per rank | blocks spread by | preprocessing s | median frame s | frames | ratio to Scan-line, 1 rank, 2 threads |")
    w("|---|---|---|---|---|---|---|---|")
    names = {"scanline": "Scan-line Volume", "pv-volume": "ParaView 'Volume' of the merged blocks"}
    for r in rows:
        m = num(r["median_s"])
        w("| %s | %s | %s | %s | %.3f | %.3f | %s | %.2f |" % (
            names.get(r["renderer"], r["renderer"]), r["ranks"], r["threads"], spread_name(r),
            num(r["prep_s"]), m, r["frames"], m / base if base > 0 else math.nan))
    w("")
    w("## What a frame exchanges, and where its time goes (Scan-line Volume)")
    w("")
    w("| ranks | threads | blocks spread by | fragments | bytes all ranks sent | rank 0 sent | rank 0 received | bytes per triangle ID | slowest prepare s | slowest exchange s | slowest scan s | gather s | exchange / scan |")
    w("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    two = None
    for r in rows:
        if r["renderer"] != "scanline":
            continue
        b = num(r["bytes_total"])
        x, s = num(r["max_exchange_s"]), num(r["max_scan_s"])
        w("| %s | %s | %s | %s | %d | %d | %d | %.1f | %.3f | %.3f | %.3f | %.4f | %.2f |" % (
            r["ranks"], r["threads"], spread_name(r), r["fragments"], b, num(r["bytes_sent"]),
            num(r["bytes_received"]), b / triangles, num(r["max_distribute_s"]), x, s,
            num(r["gather_s"]), x / s if s > 0 and r["ranks"] != "1" else math.nan))
        if r["ranks"] == "2" and (two is None or r.get("spread") == "balanced"):
            two = r
    w("")
    w("On one rank *prepare* is the frame's vertex transform and culling and *scan* its")
    w("Y-buckets and scan-lines (the Y-buckets decode every triangle there; in parallel that")
    w("decoding is in *prepare*, and *scan* buckets only the triangles received).")
    w("")
    w("In serial (1 rank) nothing is exchanged and none of the sort-first steps runs")
    w("(*Serial* in the design below).")
    w("")
    w("## Errors against the ground truth (2 ranks, 128x128 screenshots, RGB)")
    w("")
    w("| renderer | RMSE | max error |")
    w("|---|---|---|")
    for k, (rmse, mx) in errors.items():
        w("| %s | %.3g | %.3g |" % (names.get(k, k), rmse, mx))
    w("")
    w("Scan-line Volume's image on 2 ranks is bitwise its 1-rank image (the")
    w("`ScanlineVolumePlugin.Parallel` test); ParaView's Volume renders the")
    w("merged cells, whose overlaps it cannot resolve, after redistributing them.")
    w("")
    summary(w, rows, errors)
    if two and "shuttle" in growth and "shuttle10" in growth:
        model(w, two, size, growth)
    design(w)
    print("\n".join(out))


def design(w):
    """The design as built, and why."""
    for line in """## The design as built, and why

A sort-first design, on ParaView's own `vtkMultiProcessController`
(Core: `slv/SortFirst.h`, `slv/TrianglePacket.h`, `slv/BandPartition.h`,
`slv/GridSummary.h`; VTK: `vtkScanlineSortFirst`, private to the mapper).

1. **Grid list.** Every rank tells the others its grids' summaries (bounds,
   cell or point scalars, gradients, surface and whether it can show) and
   keys (input port and flat block index) with one AllGatherV of a few dozen
   bytes per grid. All ranks then have the same grid list, in the order of
   one process: a rank puts a placeholder (no points, no triangles) where
   another holds the grid, so grid indices, depth-tie keys and each grid's
   inside/outside state are those of one process, and every rank picks the
   same kernel (`Effects::of` reads the summaries, not the grids).
2. **Prepare.** Each rank transforms, culls and near-clips its own
   triangles as one process would (the same code: `Core/src/FramePipeline.h`)
   and sends each triangle to the ranks whose rows it covers, by the
   Y-bucket test itself. A triangle carries three vertex indices into its
   packet's vertex table (a vertex shared by a packet's triangles goes once:
   screen x, y, depth and scalar times omega; the gradient and the lit
   surface colour times omega only when the frame shades or draws
   surfaces), its grid index, its two cells renumbered within the packet
   (with their size only under the finest-cell priority and their scalar
   only for cell-scalar grids), and its depth-tie key: 32 bytes, plus
   32 bytes per vertex. The wire format is versioned and checked: a
   truncated or corrupt packet is refused, never read out of bounds (tests,
   and the fuzz target feeds it changed bytes).
3. **Exchange.** One GatherV per band owner: P collectives, each
   deadlock-free with blocking MPI and variable sizes, through
   `vtkMultiProcessController` only (it has no all-to-all). A rank's own
   triangles skip the wire. Messages above 2^31 - 1 bytes (MPI's int counts)
   make every rank refuse the frame with an error.
4. **Scan.** Each rank renders its rows from the triangles every rank sent
   it, with the one-process kernels; the bands are those of one process
   (8 rows, `YBuckets::kBandLines`), so each row comes out bitwise as one
   process renders it.
5. **Display.** The rows are gathered on rank 0 (a GatherV of floats straight
   into the image), which draws the image as in serial and also writes
   depth 0 where it shows; the others draw nothing. ParaView's IceT then
   composites by depth. Two things the representation must do for IceT:
   ask for "render empty images" (every rank renders every frame, data or
   not: the steps above are collective), and give the volume the bounds of
   all ranks' blocks (IceT keeps from each rank only the pixels its props'
   bounds cover, and rank 0 draws every block). It asks for neither
   redistribution nor ordered compositing.

Also:
- **Balance.** The next frame's bands split the summed per-band times of
  the last frame evenly (`BandPartition::balanced`); the image does not
  depend on the split (tested).
- **What a camera change did not invalidate.** When nothing the triangles
  depend on changed on any rank (camera, viewport, data, array, culling,
  shading, surface lighting), one AllReduce says so and each rank renders
  its rows again from the triangles it kept, exchanging nothing: a transfer
  function edit or a repeated render (tested: bitwise the serial image,
  0 bytes).
- **Serial.** With one process (or no controller) none of this runs.
- **Failures.** A rank that cannot render says so at the next collective
  step, and every rank stops there, so none waits for another.

Not done in parallel: opaque geometry ending the rays (each rank sees only
its own; the volume is drawn over it) and the k-d tree previews (the exact
image is drawn, with a warning). A rank owns whole 8-row bands, which caps
the ranks that scan at the image height / 8.
""".splitlines():
        w(line)


def summary(w, rows, errors):
    """What the measured rows say, in numbers taken from them."""
    def find(renderer, ranks, threads, spread=None):
        for r in rows:
            if (r["renderer"], r["ranks"], r["threads"]) == (renderer, ranks, threads) and \
                    (spread is None or r.get("spread") == spread):
                return r
        return None
    one2, one1 = find("scanline", "1", "2"), find("scanline", "1", "1")
    two = find("scanline", "2", "1", "balanced") or find("scanline", "2", "1")
    pv2 = find("pv-volume", "2", "1", two.get("spread") if two else None)
    if not (one2 and one1 and two):
        return
    t2, t11, t12 = num(two["median_s"]), num(one1["median_s"]), num(one2["median_s"])
    over = num(two["max_distribute_s"]) + num(two["max_exchange_s"])
    w("## What this shows")
    w("")
    w("- Two ranks of one thread take %.3f s a frame: %.2fx the speed of one rank of one thread"
      % (t2, t11 / t2))
    w("  (%.3f s), and %.2fx the time of one rank with both threads (%.3f s). On one machine"
      % (t11, t2 / t12, t12))
    w("  threads share the triangles; ranks must prepare and send them: the slowest rank's")
    w("  preparation and exchange, %.3f s, come on top of its half of the scan (%.3f s), and"
      % (over, num(two["max_scan_s"])))
    w("  the receivers bucket the triangles again. Ranks pay off where one machine's memory")
    w("  or cores run out, which is what sort-first is for.")
    if pv2:
        pe, se = errors.get("pv-volume"), errors.get("scanline")
        w("- ParaView's stock Volume on the same two ranks takes %.3f s a frame (%.2fx Scan-line"
          % (num(pv2["median_s"]), num(pv2["median_s"]) / t2))
        w("  Volume's), after %.1f s of merging and redistribution," % num(pv2["prep_s"]))
        if pe and se:
            w("  with %.0fx the RMSE against the ground truth (%.3g against %.3g)."
              % (pe[0] / se[0], pe[0], se[0]))
    w("- The exchange is %.0f%% of the slowest rank's scan time (shared memory here)."
      % (100 * num(two["max_exchange_s"]) / num(two["max_scan_s"])))
    w("")


def model(w, two, size, growth):
    """Time at P ranks for the 10x shuttle, from the 2-rank measurement and
    the same run's 1x and 10x shuttle frames on one process."""
    (frame1, tri1), (frame10, tri10) = growth["shuttle"], growth["shuttle10"]
    P2 = 2
    height = int(size)
    bands = (height + BAND_LINES - 1) // BAND_LINES
    dist2, exch2, scan2 = (num(two["max_distribute_s"]), num(two["max_exchange_s"]),
                           num(two["max_scan_s"]))
    bytes2 = num(two["bytes_total"])
    gather2 = num(two["gather_s"])
    # Per-triangle-ID preparation, one thread: the slowest rank's time times
    # the ranks over the IDs.
    d = dist2 * P2 / tri1
    # Exchange: bytes per triangle ID, and the bandwidth the slowest rank saw
    # (its received share of the bytes over its exchange time).
    beta = bytes2 / tri1
    bw = (bytes2 / P2) / exch2 if exch2 > 0 else math.nan
    # Scan: the 1-rank scan work, grown to the 10x shuttle by the measured
    # frame-time ratio, split over the ranks that own bands.
    ratio = frame10 / frame1
    scan_work = scan2 * P2
    w("## A model for the 10x shuttle at 16 and 256 ranks")
    w("")
    w("From the 2-rank row above with the blocks spread by size (%sx%s, one thread per rank),"
      % (size, size))
    w("for the 10x shuttle's %d triangle IDs:" % tri10)
    w("")
    w("- prepare: %.1f ns per triangle ID on one thread (slowest rank x 2 / IDs), split over" % (d * 1e9))
    w("  the ranks: `t_prep = %.3g s x N / P`;" % d)
    w("- exchange: %.1f bytes per triangle ID (an upper bound for the 10x shuttle, whose smaller"
      % beta)
    w("  triangles cover fewer pixel centres), a rank receiving its 1/P share at the %.2f GB/s"
      % (bw / 1e9))
    w("  this machine's ranks saw (shared memory: a network's differs; the model scales it as")
    w("  measured), plus one collective per rank per frame (not measured apart; counted as 0):")
    w("  `t_exch = beta N / (P bw)`;")
    w("- scan: the 2-rank scan work (%.3f s on each of 2 ranks) times %.2f, the ratio of the"
      % (scan2, ratio))
    w("  10x to the 1x shuttle's frame measured in this run (%.3f s / %.3f s: Parallel-growth.csv,"
      % (frame10, frame1))
    w("  one process, 2 threads, %sx%s), over the ranks that" % (size, size))
    w("  own rows: a rank owns whole 8-row bands, so at most %d of them at %d rows:" % (bands, height))
    w("  `t_scan = %.3f s x %.2f / min(P, %d)`;" % (scan_work, ratio, bands))
    w("- gather: the rows to rank 0, the whole image's floats at the same bandwidth: %.4f s"
      % gather2)
    w("  measured, constant in P.")
    w("")
    w("| ranks | prepare s | exchange s | scan s | gather s | frame s (sum) | ranks owning rows |")
    w("|---|---|---|---|---|---|---|")
    for P in (2, 16, 256):
        tp = d * tri10 / P
        tx = beta * tri10 / (P * bw)
        owners = min(P, bands)
        ts = scan_work * ratio / owners
        tg = gather2
        w("| %d | %.3f | %.3f | %.3f | %.4f | %.3f | %d |" % (P, tp, tx, ts, tg, tp + tx + ts + tg,
                                                           owners))
    w("")
    w("Limits the model shows: beyond %d ranks at %d rows the scan stops shrinking (8-row"
      % (bands, height))
    w("bands); the ranks beyond it only prepare and send. Band imbalance within a frame is in the")
    w("measured scan time at 2 ranks only; the next frame's bands follow the last one's times.")
    w("The model assumes blocks spread over the ranks by size and every rank's triangles")
    w("spread over the image; the measured rows by the reader's spread show what an uneven")
    w("spread costs (the slowest rank's preparation).")
    w("")


if __name__ == "__main__":
    main()
