// What the k-d tree indexes: the scene's triangles by global ID.
#pragma once

#include "slv/Box.h"
#include "slv/Grid.h"

#include <cstdint>
#include <vector>

namespace slv
{

/// Boxes for KdTree::build over grids in render order. A triangle's global
/// ID is its ID in its grid plus the triangle counts of the grids before it
/// (the renderer's numbering).
struct SceneBoxes
{
  /// Per global triangle ID: its bounds (where the tree places it). Empty
  /// for IDs that name no triangle.
  std::vector<Box> triangles;
  /// Per cell of every grid (grid after grid): its bounds; empty if unused.
  std::vector<Box> cells;
};
SceneBoxes sceneBoxes(const std::vector<const Grid*>& grids);

/// A triangle's reach for KdTree::build: the union of the bounds of the
/// cells on its two sides. A restrict-box query on reach keeps every face
/// of every cell the box cuts, so a ray entering the box inside a cell still
/// finds the crossing in front of the box (3.1.5's partial segment).
class SceneReach
{
public:
  SceneReach(const std::vector<const Grid*>& grids, const SceneBoxes& boxes);
  Box operator()(std::uint32_t globalTriangle) const;

private:
  const std::vector<const Grid*>& Grids;
  const SceneBoxes& Boxes;
  std::vector<std::size_t> TriangleOffset, CellOffset;
};

/// A 64-bit digest of a grid's geometry and triangles (points, and every
/// triangle's vertices and cells): a tree built for one grid is used with
/// another only when their signatures agree.
std::uint64_t gridSignature(const Grid& grid);

} // namespace slv
