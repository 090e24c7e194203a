// Sort-first rendering of one image by several processes (design and
// measurements: the parallel report in Testing/Benchmarks): the scan-line
// algorithm partitions the image by rows, so a process that has every
// triangle covering its rows renders them exactly as one process would,
// whatever the grids' overlap.
#pragma once

#include "slv/BandPartition.h"
#include "slv/GridSummary.h"
#include "slv/Renderer.h"
#include "slv/TrianglePacket.h"

#include <vector>

namespace slv
{

/// The two steps of a frame on each process; the caller moves the packets
/// between them (vtkMultiProcessController in the VTK layer).
///
/// The grid list is the image's, in the same order on every process: the
/// grids a process holds, and placeholderGrid() in the places of the
/// others; `summaries` are every grid's, from its holder (summarize()).
/// Grid indices, and so the depth-tie keys and the kernel's per-grid state,
/// are then those of a one-process frame of all grids, and each row comes
/// out bitwise identical to Renderer::render's over all of them.
/// Not supported here: a depth buffer of opaque geometry (depthLimit).
class SortFirst
{
public:
  /// Step 1 (thesis 3.1, 3.4.2): transforms, culls and near-clips this
  /// process's triangles and gives each process the ones that cover a
  /// pixel centre of its rows: out[p] for process p, out[self] included
  /// (empty where a process owns no rows or no triangle reaches them).
  /// A triangle over the rows of several processes goes to each of them.
  static void distribute(const std::vector<const Grid*>& grids,
    const std::vector<GridSummary>& summaries, const ScreenTransform& xf, const TransferTable& tf,
    const RenderSettings& settings, const BandPartition& bands, std::vector<TrianglePacket>& out,
    RenderStats& stats);

  /// Step 3: rows [firstLine, lastLine) (one process's part of the
  /// partition) from the packets every process sent this one. `out` gets
  /// the whole image's size; the other rows are zero.
  static void renderRows(const std::vector<GridSummary>& summaries,
    const std::vector<const TrianglePacket*>& in, const ScreenTransform& xf,
    const TransferTable& tf, const RenderSettings& settings, int firstLine, int lastLine,
    Image& out, RenderStats& stats);
};

} // namespace slv
