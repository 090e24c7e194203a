// Per-frame, read-only data shared by all scan-line workers.
#pragma once

#include "slv/Grid.h"
#include "slv/ScreenTransform.h"

#include <memory>
#include <vector>

namespace slv
{

/// The scene after the vertex transform (thesis 3.1: "the conversion of the
/// vertices from world space to screen space"): one array for all grids.
struct FrameData
{
  std::vector<const Grid*> grids;
  std::vector<std::size_t> vertexOffset;   ///< first screen vertex of each grid
  std::vector<std::size_t> triangleOffset; ///< first global triangle ID of each grid (+ total)
  // Per vertex, all grids one after the other. Plain arrays: every entry is
  // written by the parallel transform, so nothing is zeroed serially first.
  std::unique_ptr<ScreenVertex[]> screen;
  std::unique_ptr<double[]> q;                ///< s * omega(z) (point scalars; else 0)
  std::unique_ptr<unsigned char[]> projected; ///< 0: vertex at or behind the near limit
  std::vector<unsigned char> selected;        ///< per triangle, 0 = culled; empty = all

  /// Grid of a global triangle ID.
  std::uint32_t gridOf(std::size_t globalTri) const
  {
    std::uint32_t g = 0;
    while (triangleOffset[g + 1] <= globalTri)
      ++g;
    return g;
  }
};

} // namespace slv
