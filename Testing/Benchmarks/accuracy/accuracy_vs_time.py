#!/usr/bin/python3
"""Turns accuracy-vs-time's CSV into AccuracyVsTime.md and AccuracyVsTime.png.

    accuracy_vs_time.py CSV OUT_DIR "COMMAND THAT MADE THE CSV" [FIGURE_DIR]

FIGURE_DIR holds `accuracy-vs-time --figure-4-10`'s Figure410.csv and PNGs;
they become Figure410.png and a section of the report.

Reads only the CSV; every number in the report comes from it. Debian's
python3-matplotlib and python3-numpy make the plot.
"""
import csv
import datetime
import math
import os
import platform
import subprocess
import sys
from collections import OrderedDict, defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

QUANT_FLOOR = 1 / 255 / math.sqrt(12)  # RMSE of rounding to 8 bits
# RMSE ratios are taken only where the reference row's RMSE is above this:
# with cell data (the can) every method is exact and the ratios would only
# compare rounding.
RESOLVED = 1e-4


def load(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        for k in ("median_s", "rmse", "max_err", "psnr", "gt_seconds", "gt_halving_rmse",
                  "prep_seconds"):
            r[k] = float(r[k]) if r[k] not in ("", "nan") else float("nan")
        for k in ("size", "quad_split", "isd", "runs", "cells"):
            r[k] = int(r[k])
        r["ok"] = r["status"] == "ok" and math.isfinite(r["median_s"])
    return rows


def pareto(points):
    """Indices of the points (time, error) not beaten in both by another."""
    front = []
    for i, (t, e) in enumerate(points):
        if not any((t2 <= t and e2 <= e) and (t2 < t or e2 < e) for t2, e2 in points):
            front.append(i)
    return sorted(front, key=lambda i: points[i][0])


def cases(rows):
    out = OrderedDict()
    for r in rows:
        out.setdefault((r["scene"], r["size"], r["tf"]), []).append(r)
    return out


def fmt_t(s):
    return "—" if not math.isfinite(s) else (f"{s * 1000:.1f} ms" if s < 1 else f"{s:.2f} s")


def fmt_e(e):
    return "—" if not math.isfinite(e) else f"{e:.2e}"


def machine():
    cpu = platform.processor() or ""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return f"{os.cpu_count()} cores, {cpu}"


def plot(rows, out_png):
    cs = cases(rows)
    sizes = sorted({k[1] for k in cs})
    tfs = [t for t in ("smooth", "sharp") if any(k[2] == t for k in cs)]
    scenes = list(OrderedDict.fromkeys(k[0] for k in cs))
    colours = dict(zip(scenes, plt.cm.tab10.colors))
    markers = {"scanline": "o", "zsweep": "s", "bunyk": "^"}
    fig, axes = plt.subplots(len(tfs), len(sizes), figsize=(6.5 * len(sizes), 5 * len(tfs)),
                             squeeze=False)
    for a, tf in enumerate(tfs):
        for b, size in enumerate(sizes):
            ax = axes[a][b]
            for scene in scenes:
                rs = [r for r in cs.get((scene, size, tf), []) if r["ok"]]
                if not rs:
                    continue
                pts = [(r["median_s"], max(r["rmse"], 1e-7)) for r in rs]
                for r, (t, e) in zip(rs, pts):
                    ax.scatter(t, e, marker=markers[r["renderer"]], color=colours[scene],
                               s=22, alpha=0.8)
                front = pareto(pts)
                ax.plot([pts[i][0] for i in front], [pts[i][1] for i in front], "-",
                        color=colours[scene], label=scene, lw=1.5)
            ax.axhline(QUANT_FLOOR, color="gray", ls=":", lw=1)
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlabel("median time per frame [s]")
            ax.set_ylabel("RMSE of RGBA vs ground truth")
            ax.set_title(f"{size}x{size}, {tf} transfer function")
            ax.grid(True, which="both", alpha=0.3)
    handles = [plt.Line2D([], [], color=colours[s], label=f"{s} (Pareto front)") for s in scenes]
    handles += [plt.Line2D([], [], ls="", marker=m, color="k", label=n)
                for n, m in (("scan-line mapper", "o"), ("VTK ZSweep", "s"), ("VTK Bunyk", "^"))]
    handles.append(plt.Line2D([], [], color="gray", ls=":", label="8-bit quantisation RMSE"))
    fig.legend(handles=handles, loc="lower center", ncol=5, fontsize=9)
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    fig.savefig(out_png, dpi=90)


def figure410(fig_dir, out_dir):
    """Assembles Figure410.png; returns the report's lines for it."""
    import matplotlib.image as mpimg
    with open(os.path.join(fig_dir, "Figure410.csv"), newline="") as f:
        rs = list(csv.DictReader(f))
    size = rs[0]["size"]
    methods = list(OrderedDict.fromkeys(r["method"] for r in rs))
    fig, axes = plt.subplots(2 * len(methods), 3, figsize=(10, 3.4 * 2 * len(methods)))
    for a, m in enumerate(methods):
        for b, split in enumerate(("2", "4")):
            row = axes[2 * a + b]
            for c, (name, title) in enumerate((("stored", "as stored"),
                                                ("reversed", "i index reversed"),
                                                ("diff", "|difference| x 10"))):
                img = mpimg.imread(os.path.join(fig_dir, f"fig410_{m}_{split}split_{name}.png"))
                # Premultiplied RGB is the image over black.
                row[c].imshow(img[::-1, :, :3], interpolation="nearest")
                row[c].set_title(f"{m}, {split}-split: {title}", fontsize=9)
                row[c].axis("off")
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "Figure410.png"), dpi=80)
    L = ["## Thesis Figure 4.10: the direction of the quads' diagonal", "",
         f"The blunt fin, sharp transfer function, {size}x{size}. Reversing the grid's i index "
         "keeps every cell, point and value in another index order. A diagonal through the "
         "lowest-ID corner (the thesis' rule) would move to the other side of every face spanned "
         "by i, and the 2-split image would change with it: the trilinear face is approximated "
         "by one of two different piecewise-linear surfaces. The renderer chooses the diagonal "
         "from the corners' coordinates (the shorter one), so both index orders should give the "
         "same image, as the 4-split's centre point (the face's bilinear centre value) does; the "
         "last column shows whether they do.", "",
         "![Figure 4.10 reproduced](Figure410.png)", "",
         "| integration | split | index order | median time | RMSE vs ground truth | max | "
         "change with index order (RMSE / max) |",
         "|---|---|---|---|---|---|---|"]
    for r in rs:
        L.append(f"| {r['method']} | {r['quad_split']} | {r['index_order']} | "
                 f"{fmt_t(float(r['median_s']))} (runs: {r['runs']}) | {fmt_e(float(r['rmse']))} | "
                 f"{fmt_e(float(r['max_err']))} | {fmt_e(float(r['order_rmse']))} / "
                 f"{fmt_e(float(r['order_max']))} |")
    L.append("")
    return L


def report(rows, command, out_md, extra=()):
    cs = cases(rows)
    L = []
    w = L.append
    w("# Accuracy against time")
    w("")
    w("What each integration method, face triangulation and image sample distance of "
      "`vtkScanlineVolumeMapper` costs and buys, beside VTK's own unstructured-grid mappers, "
      "against the ground truth of `Testing/GroundTruth` (the volume-rendering integral of "
      "each dataset's own interpolant, sampled densely in double precision).")
    w("")
    commit = os.environ.get("ACCURACY_COMMIT", "(not recorded)")
    started = os.environ.get("ACCURACY_STARTED",
                             datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M UTC"))
    w(f"Measured at product commit {commit}, started {started}.")
    w("")
    took = os.environ.get("ACCURACY_SECONDS")
    w("Regenerate" + (f" (this run took {int(took) // 60} minutes):" if took else ":"))
    w("")
    w("```sh")
    w(command)
    w("```")
    w("")
    note = os.environ.get("ACCURACY_NOTE")
    if note:
        w(note)
        w("")
    w(f"Measured on {machine()}; every time is the median of the stated number of still "
      "renders through an offscreen `vtkRenderWindow` of the image size (Mesa, under Xvfb), "
      "the rows taking turns round after round so that machine noise hits them alike. "
      "Early termination is off (opacity 1) in this mapper, as in the ground truth; this mapper "
      "and Bunyk run on all cores (OpenMP; vtkMultiThreader's default), ZSweep is single-threaded.")
    w("")
    w("![error against time](AccuracyVsTime.png)")
    w("")
    w("Each panel: one colour per scene, one point per row; the line joins the scene's Pareto "
      "front (no other row of that scene is both faster and more accurate).")
    w("")
    w("How the error is measured:")
    w("")
    w("- RMSE and maximum error over all pixels and the four premultiplied RGBA channels, "
      "PSNR = 20 log10(1 / RMSE).")
    w("- This mapper's image is its float image (`RenderToImage` at the reduced resolution, "
      "upsampled bilinearly as its texture is drawn). VTK's mappers have no float image: theirs "
      f"are read back from the 8-bit framebuffer, so their RMSE cannot go below about "
      f"{QUANT_FLOOR:.1e} (rounding to 1/255).")
    w("- The ground truth's step is 1/800 of the diagonal of the scene's bounds. "
      "'GT halving' is the RMSE by which halving that step once more changes the ground truth "
      "at the smaller size: differences below it are not resolved.")
    w("- VTK's mappers cannot take several blocks, blanking or overlaps: they get the present "
      "cells of all blocks appended into one grid and tetrahedralised "
      "(`vtkDataSetTriangleFilter`); that preprocessing is timed once per scene, below. On the "
      "overlapping demo grids the appended grid double-counts where blocks overlap, which is "
      "what their error there shows.")
    w("")

    # Pareto membership per scan-line configuration, over all cases.
    labels = list(OrderedDict.fromkeys(r["label"] for r in rows))
    on_front = defaultdict(int)
    ratio_t = defaultdict(list)
    ratio_e = defaultdict(list)
    n_cases = 0
    for key, rs in cs.items():
        ok = [r for r in rs if r["ok"]]
        if not ok:
            continue
        n_cases += 1
        pts = [(r["median_s"], r["rmse"]) for r in ok]
        for i in pareto(pts):
            on_front[ok[i]["label"]] += 1
        base = next((r for r in ok if r["renderer"] == "scanline" and r["method"] == "homogeneous"
                     and r["quad_split"] == 2 and r["isd"] == 1), None)
        if base:
            for r in ok:
                ratio_t[r["label"]].append(r["median_s"] / base["median_s"])
                if base["rmse"] > RESOLVED:
                    ratio_e[r["label"]].append(r["rmse"] / base["rmse"])

    def gmean(v):
        v = [x for x in v if x > 0 and math.isfinite(x)]
        return math.exp(sum(map(math.log, v)) / len(v)) if v else float("nan")

    w("## Summary over all scenes, sizes and transfer functions")
    w("")
    w(f"{n_cases} cases (scene × size × transfer function). Time and RMSE are given as ratios "
      "to the scan-line homogeneous 2-split row of the same case (geometric mean over cases; "
      f"RMSE ratios only over the cases where that row's RMSE exceeds {RESOLVED:g}, which leaves "
      "out the can: with cell data every method is exact there). "
      "'Pareto' counts the cases in which the row is on that case's Pareto front.")
    w("")
    w("| row | time ratio | RMSE ratio | Pareto |")
    w("|---|---|---|---|")
    for lab in labels:
        w(f"| {lab} | {gmean(ratio_t[lab]):.2f} | {gmean(ratio_e[lab]):.3f} | "
          f"{on_front[lab]} of {n_cases} |")
    w("")
    for tf in ("smooth", "sharp"):
        w(f"RMSE ratio with the {tf} transfer function only: " + ", ".join(
            f"{m} {gmean([r['rmse'] / b['rmse'] for key, rs in cs.items() if key[2] == tf for r in rs for b in rs if r['ok'] and b['ok'] and r['renderer'] == 'scanline' and r['quad_split'] == 2 and r['isd'] == 1 and r['method'] == m and b['renderer'] == 'scanline' and b['method'] == 'homogeneous' and b['quad_split'] == 2 and b['isd'] == 1 and b['rmse'] > RESOLVED]):.3f}"
            for m in ("preintegrated", "subdivided:4", "subdivided:16")) + ".")
        w("")

    w("## Preprocessing for VTK's mappers (once per scene)")
    w("")
    w("| scene | tetrahedra | append + tetrahedralise |")
    w("|---|---|---|")
    seen = set()
    for r in rows:
        if r["renderer"] != "scanline" and r["cells"] > 0 and r["scene"] not in seen:
            seen.add(r["scene"])
            w(f"| {r['scene']} | {r['cells']:,} | {fmt_t(r['prep_seconds'])} |")
    w("")

    for line in extra:
        w(line)
    w("## Every case")
    w("")
    skipped = any(r["status"] == "skipped" for r in rows)
    w("★ marks the case's Pareto front. 'refused': the mapper reported an error for this input."
      + (" 'not run': ZSweep is skipped on scenes of more tetrahedra than `--zsweep-max-tets`."
         if skipped else "")
      + " Rows whose first, untimed frame took longer than `--slow` seconds (2 s: ZSweep's) "
      "are timed on one more frame (runs = 1).")
    w("")
    for key, rs in cs.items():
        scene, size, tf = key
        gt = rs[0]
        w(f"### {scene}, {size}×{size}, {tf} transfer function")
        w("")
        halving = min((r["gt_halving_rmse"] for k2, rs2 in cs.items() if k2[0] == scene
                       and k2[2] == tf for r in rs2[:1] if math.isfinite(r["gt_halving_rmse"])),
                      default=float("nan"))
        w(f"Ground truth: {fmt_t(gt['gt_seconds'])}; GT halving {fmt_e(halving)}.")
        w("")
        ok = [r for r in rs if r["ok"]]
        front = {ok[i]["label"] for i in pareto([(r["median_s"], r["rmse"]) for r in ok])}
        w("| row | median time | runs | RMSE | max error | PSNR [dB] |")
        w("|---|---|---|---|---|---|")
        for r in rs:
            star = " ★" if r["label"] in front else ""
            if r["status"] == "skipped":
                w(f"| {r['label']} | not run: {r['cells']:,} tetrahedra (see above) | — | — | — | — |")
                continue
            if not r["ok"]:
                w(f"| {r['label']} | refused | — | — | — | — |")
                continue
            w(f"| {r['label']}{star} | {fmt_t(r['median_s'])} | {r['runs']} | {fmt_e(r['rmse'])} "
              f"| {fmt_e(r['max_err'])} | {r['psnr']:.1f} |")
        w("")
    with open(out_md, "w") as f:
        f.write("\n".join(L))
    return L


def main():
    if len(sys.argv) not in (4, 5):
        sys.exit(__doc__)
    rows = load(sys.argv[1])
    out = sys.argv[2]
    plot(rows, os.path.join(out, "AccuracyVsTime.png"))
    extra = figure410(sys.argv[4], out) if len(sys.argv) == 5 else []
    report(rows, sys.argv[3], os.path.join(out, "AccuracyVsTime.md"), extra)


if __name__ == "__main__":
    main()
