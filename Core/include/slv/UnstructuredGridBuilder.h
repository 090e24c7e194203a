// Unstructured grid -> renderer Grid: every cell face once, oriented outward.
#pragma once

#include "slv/Grid.h"

namespace slv
{

/// Linear cell types the renderer understands, with VTK's point orderings.
enum class CellShape : unsigned char
{
  Unsupported = 0,
  Tetra,
  Hexahedron,
  Wedge,
  Pyramid,
  Voxel
};

struct UnstructuredInput
{
  std::vector<Vec3> points;
  std::vector<CellShape> shapes;     ///< one per cell
  std::vector<std::int64_t> offsets; ///< cells+1 offsets into connectivity
  std::vector<std::int64_t> connectivity;
  std::vector<float> scalars; ///< per point, or per cell if cellScalars
  bool cellScalars = false;
  std::vector<unsigned char> pointVisible; ///< optional, 0 = hidden
  std::vector<unsigned char> cellVisible;  ///< optional, 0 = hidden
  /// Triangles per quadrilateral face: 2 (split on the diagonal its corners'
  /// coordinates choose, QuadDiagonal.h) or 4 (around a new vertex at the
  /// quad's centre, with the mean of its corners' values: no diagonal to
  /// choose, thesis Figure 4.10).
  int quadSplit = 2;
  /// Optional: Grid::colourSource and colourField, per point or per cell as
  /// the scalars (empty with ColourSource::Scalars). Quad centres take the
  /// mean of the corners, as the scalars do.
  ColourSource colourSource = ColourSource::Scalars;
  std::vector<Vec3> colourField;
};

/// Faces are matched by their sorted vertex IDs (a sort, not a hash, so the
/// result is deterministic). Quads split on the diagonal their corners'
/// coordinates choose (QuadDiagonal.h), as in StructuredGridBuilder. Each face is oriented
/// geometrically away from its first cell, which makes inverted cells harmless.
Grid buildUnstructuredGrid(UnstructuredInput in, BuildReport& report);

} // namespace slv
