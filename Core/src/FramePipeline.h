// A frame's steps (thesis 3.1), apart so that sort-first rendering over
// several processes (SortFirst.cpp) runs the same code as one process:
// prepare (vertex transform, culling, near clip), then scan (Y-buckets and
// the scan-line bands of some rows).
#pragma once

#include "FrameData.h"
#include "Kernels.h"

#include "slv/GridSummary.h"
#include "slv/Renderer.h"

#include <memory>
#include <vector>

namespace slv
{

/// What a frame decides before its first triangle: the settings as the
/// kernels use them, the effects and the thread count.
struct FramePlan
{
  RenderSettings settings; ///< lights made usable; preIntegration set when asked for
  std::unique_ptr<PreIntegrationTable> ownTable; ///< when the caller gave none
  Effects effects;
  int threads = 1;
};

/// The plan of a frame over grids with these summaries (of all grids of the
/// image, held here or not).
void planFrame(const std::vector<GridSummary>& summaries, const ScreenTransform& xf,
  const TransferTable& tf, const RenderSettings& requested, const double* depthLimit,
  FramePlan& plan);

/// Vertex transform, k-d tree culling, hidden surfaces and the near clip of
/// these grids: `frame` then holds every triangle this process draws.
/// False when there is nothing to draw (stats say why, e.g. too many IDs).
bool prepareFrame(const std::vector<const Grid*>& grids, const ScreenTransform& xf,
  const FramePlan& plan, FrameData& frame, RenderStats& stats);

/// Y-buckets, then the scan-line bands that hold rows [firstLine, lastLine)
/// (multiples of YBuckets::kBandLines, or the image height), into `out`
/// (sized already; other rows are left as they are). Bands are independent,
/// so rows come out the same whichever process scans them.
void scanFrame(const FrameData& frame, const ScreenTransform& xf, const TransferTable& tf,
  const FramePlan& plan, const double* depthLimit, int firstLine, int lastLine, Image& out,
  RenderStats& stats);

} // namespace slv
