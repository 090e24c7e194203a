// Polygonal surface -> renderer Grid: an embedded surface (thesis 3.1.7).
#pragma once

#include "slv/Grid.h"

#include <array>
#include <cstdint>

namespace slv
{

struct SurfaceInput
{
  std::vector<Vec3> points;
  std::vector<std::array<std::int64_t, 3>> triangles; ///< point indices
  std::vector<Rgba> colours; ///< optional, per point, straight RGBA in [0, 1]
  std::vector<Vec3> normals; ///< optional, per point
};

/// Builds an embedded surface. Triangles touching a point with NaN/Inf
/// coordinates are left out (report.invalidPoints counts the points), and so
/// are triangles of zero area (report.degenerateCells). Colours are clamped
/// to [0, 1] (NaN becomes 0). Normals that are missing, zero or not finite
/// are replaced by the area-weighted mean of the point's triangles' normals.
/// An index out of range, or colours or normals of the wrong count, is an
/// error: report.error is set and the grid is empty.
Grid buildSurface(SurfaceInput in, BuildReport& report);

} // namespace slv
