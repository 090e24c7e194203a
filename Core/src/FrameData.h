// Per-frame, read-only data shared by all scan-line workers.
#pragma once

#include "slv/Grid.h"
#include "slv/ScreenTransform.h"

#include <memory>
#include <vector>

namespace slv
{

/// A triangle of the frame: a grid's face, or one NearClip made. Vertex
/// indices are global (into FrameData::screen).
struct FrameTriangle
{
  std::uint32_t v[3];
  std::uint32_t grid;
  std::int32_t cellPos, cellNeg; ///< as in Face
  std::uint64_t key;             ///< unique per triangle: ties in depth (Span)
};

/// The scene after the vertex transform (thesis 3.1: "the conversion of the
/// vertices from world space to screen space"): one array for all grids.
struct FrameData
{
  std::vector<const Grid*> grids;
  std::vector<std::size_t> vertexOffset;   ///< first screen vertex of each grid
  std::vector<std::size_t> triangleOffset; ///< first global triangle ID of each grid (+ total)
  // Per vertex, all grids one after the other. Plain arrays: every entry is
  // written by the parallel transform, so nothing is zeroed serially first.
  std::size_t vertices = 0; ///< entries of each per-vertex array: the grids', then NearClip's
  std::unique_ptr<ScreenVertex[]> screen;
  std::unique_ptr<double[]> q;                ///< s * omega(z) (point scalars; else 0)
  std::unique_ptr<unsigned char[]> projected; ///< 0: vertex at or behind the near limit
  /// The gradient times omega(z) per vertex, affine on screen like q; only
  /// when the frame shades (Kernels.h), else null.
  std::unique_ptr<Vec3[]> gq;
  /// Embedded surfaces' lit colours per vertex (SurfaceLighting.h), or a
  /// volume's point colour field (Grid::colourField) as (x, y, z, 1), and
  /// the same times omega(z), affine on screen like q; only when the frame
  /// carries colours (Effects::colours), else null. Zero for other vertices.
  std::unique_ptr<Rgba[]> lit, cq;
  std::vector<unsigned char> selected; ///< per grid triangle, 0 = culled; empty = all
  /// Triangles made by NearClip, with IDs from triangleOffset.back() on and
  /// vertices from vertexOffset.back() on; empty unless a face crosses the
  /// near plane.
  std::vector<FrameTriangle> clipped;

  /// All triangle IDs: the grids' faces, then the clip triangles.
  std::size_t triangleCount() const { return triangleOffset.back() + clipped.size(); }

  /// Grid of a grid triangle's ID.
  std::uint32_t gridOf(std::size_t id) const
  {
    std::uint32_t g = 0;
    while (triangleOffset[g + 1] <= id)
      ++g;
    return g;
  }
  /// Triangle `id` (below triangleCount()); false when it names none.
  bool triangle(std::size_t id, FrameTriangle& t) const
  {
    if (id >= triangleOffset.back())
    {
      t = clipped[id - triangleOffset.back()];
      return true;
    }
    return gridTriangle(gridOf(id), id, t);
  }
  /// Triangle `id` known to belong to grid g.
  bool gridTriangle(std::uint32_t g, std::size_t id, FrameTriangle& t) const
  {
    const std::size_t local = id - triangleOffset[g];
    Face f;
    if (!grids[g]->faces->face(local, f))
      return false;
    const std::uint32_t base = static_cast<std::uint32_t>(vertexOffset[g]);
    t = { { base + f.v[0], base + f.v[1], base + f.v[2] }, g, f.cellPos, f.cellNeg,
      (static_cast<std::uint64_t>(g) << 40) | local };
    return true;
  }
};

} // namespace slv
