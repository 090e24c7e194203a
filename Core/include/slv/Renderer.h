// The scan-line volume renderer (thesis 3.1): the per-frame driver.
#pragma once

#include "slv/Grid.h"
#include "slv/ScreenTransform.h"
#include "slv/TransferTable.h"

#include <cstdint>
#include <vector>

namespace slv
{

struct RenderSettings
{
  OverlapPolicy overlap = OverlapPolicy::Average;
  PriorityRule priorityRule = PriorityRule::FinestCell;
  double earlyTerminationOpacity = 0.99; ///< stop compositing a ray at this opacity
  int threads = 0; ///< scan-line threads; 0 = all OpenMP offers (1 without OpenMP)
};

struct RenderStats
{
  std::uint64_t triangles = 0;            ///< triangle IDs of all grids
  std::uint64_t activeTriangles = 0;      ///< triangles that entered a Y-bucket
  std::uint64_t fragments = 0;            ///< pixel-face crossings
  std::uint64_t nearClippedTriangles = 0; ///< skipped: a vertex at or behind the near limit
  std::uint64_t stateErrors =
    0; ///< inside/outside contradictions: missed crossings, or a grid overlapping itself
  bool tooManyTriangles = false; ///< over 2^32 - 1 triangle IDs: nothing rendered
  double transformSeconds = 0, bucketSeconds = 0, scanSeconds = 0;
};

/// Premultiplied RGBA, float, row 0 at the bottom (as VTK's framebuffer).
struct Image
{
  int width = 0, height = 0;
  std::vector<float> rgba;
};

/// Renders a set of possibly intersecting grids.
/// The scene (grids) is built once per dataset; render() is per frame.
class Renderer
{
public:
  /// depthLimit: optional, width*height view depths z_e (opaque geometry):
  /// rays end there exactly, partial segments truncated. nullptr = none.
  void render(const std::vector<const Grid*>& grids, const ScreenTransform& xf,
    const TransferTable& tf, const RenderSettings& settings, const double* depthLimit, Image& out,
    RenderStats& stats) const;
};

} // namespace slv
