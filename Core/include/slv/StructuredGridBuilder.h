// Curvilinear (structured) grid -> renderer Grid, without a triangle list.
#pragma once

#include "slv/Grid.h"

#include <array>

namespace slv
{

struct StructuredInput
{
  std::array<int, 3> dims{ 0, 0, 0 }; ///< points along i, j, k (i fastest)
  std::vector<Vec3> points;           ///< dims[0]*dims[1]*dims[2]
  std::vector<float> scalars;         ///< per point, or per cell if cellScalars
  bool cellScalars = false;
  /// Optional, empty = all visible. 0 = blanked (IBLANK 0, vtkGhostType HIDDEN).
  std::vector<unsigned char> pointVisible;
  std::vector<unsigned char> cellVisible;
  /// Triangles per quad: 2 (on the diagonal QuadDiagonal.h chooses from the
  /// corners' coordinates) or 4
  /// (around a centre point with the mean of the corners' values), see
  /// UnstructuredInput::quadSplit.
  int quadSplit = 2;
  /// Optional colour field, as UnstructuredInput::colourField.
  ColourSource colourSource = ColourSource::Scalars;
  std::vector<Vec3> colourField;
};

/// Cells touching a blanked or invalid (NaN/Inf) point, blanked cells and
/// cells with a NaN cell scalar are outside the grid; the faces next to them
/// become boundary faces, so inside/outside tracking stays watertight.
Grid buildStructuredGrid(StructuredInput in, BuildReport& report);

/// The FaceSet of a structured grid. IDs enumerate i-faces, then j-faces, then
/// k-faces, two triangles per quad; the quad is split on the diagonal its
/// corners' coordinates choose (QuadDiagonal.h), the rule
/// UnstructuredGridBuilder uses too, so shared, abutting and self-coincident
/// faces always match. With four per quad, quad q's centre is point
/// centreBase + q.
class StructuredFaceSet final : public FaceSet
{
public:
  StructuredFaceSet(std::array<int, 3> dims, std::vector<unsigned char> cellValid,
    std::vector<signed char> cellHandedness, int quadSplit = 2, std::size_t centreBase = 0);
  /// Number of quads (each gives 2 or 4 triangles).
  std::size_t quads() const { return Count / PerQuad; }
  /// Quad q's corners in cyclic order from its lowest-ID corner.
  void quadCorners(std::size_t quad, std::uint32_t c[4]) const;
  /// Chooses each quad's diagonal from the grid's points (two per quad only;
  /// before it, every quad splits through its lowest-ID corner).
  void chooseDiagonals(const std::vector<Vec3>& points);
  std::size_t size() const override { return Count; }
  bool face(std::size_t id, Face& f) const override;

private:
  /// The direction d of quad q and its lowest corner's (i, j, k).
  void locate(std::size_t quad, int& d, int base[3]) const;
  /// The corners of the quad of direction d at base (quadCorners).
  void corners(int d, const int base[3], std::uint32_t c[4]) const;
  std::array<int, 3> Dims;
  std::array<std::size_t, 3> FirstOfDir; ///< first quad index of each direction
  std::size_t Count = 0;
  int PerQuad = 2;
  std::size_t CentreBase = 0;
  std::vector<unsigned char> CellValid;
  std::vector<signed char> Handed;                 ///< +1 if (di x dj).dk > 0 in that cell
  std::vector<std::uint64_t> SecondDiagonal;       ///< per quad, a bit: split on c1-c3
  std::array<std::size_t, 3> PointStride{};        ///< point index steps along i, j, k
  std::array<std::size_t, 3> CellStride{};         ///< cell index steps along i, j, k
  std::array<std::size_t, 3> StrideU{}, StrideV{}; ///< point steps along the in-plane axes of d
  std::array<std::array<std::uint32_t, 2>, 3> QuadDims{}; ///< quads along i and j, per direction
};

} // namespace slv
