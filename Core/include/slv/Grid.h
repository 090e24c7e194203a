// One grid (block) of the scene, in world space, ready for the renderer.
#pragma once

#include "slv/Box.h"
#include "slv/FaceSet.h"
#include "slv/Types.h"

#include <memory>
#include <string>
#include <vector>

namespace slv
{

/// A grid as the renderer sees it: points, one scalar field, triangles.
/// Built once per dataset and array by StructuredGridBuilder or
/// UnstructuredGridBuilder; a camera change never touches it.
struct Grid
{
  std::string name;           ///< used in messages, e.g. "block 2 (Zone1)"
  std::vector<Vec3> points;   ///< world coordinates
  std::vector<float> scalars; ///< per point, or per cell when cellScalars
  bool cellScalars = false;
  std::vector<float> cellSize; ///< per cell: bounding-box diagonal, for Priority
  std::unique_ptr<FaceSet> faces;
  /// Bounds of the points (the builders set them; empty = not known). They
  /// decide whether grids can overlap at all (Kernels.h).
  Box bounds;
  /// Per point: the scalar's gradient (pointGradients), for volume shading;
  /// empty unless shading asked for it.
  std::vector<Vec3> gradients;

  std::size_t numberOfCells() const { return cellSize.size(); }
};

/// Messages from the builders: the VTK layer turns them into
/// vtkWarningMacro/vtkErrorMacro naming the block.
struct BuildReport
{
  std::size_t invalidPoints = 0;    ///< NaN/Inf coordinates or point scalars
  std::size_t blankedCells = 0;     ///< blanked by IBLANK/ghost, or touching invalid points
  std::size_t degenerateCells = 0;  ///< zero volume: skipped
  std::size_t unsupportedCells = 0; ///< cell types without a face table: skipped
  std::size_t nonManifoldFaces = 0; ///< faces shared by more than two cells
  std::size_t invalidCellScalars = 0;
  std::string error; ///< non-empty: the input was inconsistent and the grid is empty
};

} // namespace slv
