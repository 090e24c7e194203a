// Meshes the oracles' tests render: closed-form scenes need cells of every
// kind tiling a known region.
#ifndef OracleTestMeshes_h
#define OracleTestMeshes_h

#include <vtkSmartPointer.h>

class vtkUnstructuredGrid;

namespace slvoracle
{
enum class LatticeKind
{
  Hexahedron,
  Tetrahedron,
  Wedge,
  Pyramid
};

/// The unit cube as n^3 sub-cubes, each split conformingly (shared faces
/// match) into cells of the given kind: Freudenthal's 6
/// tetrahedra, 2 wedges, or 6 pyramids meeting at an extra point in the
/// sub-cube's centre. Double-precision points, no scalars.
vtkSmartPointer<vtkUnstructuredGrid> Lattice(int n, LatticeKind kind);
}

#endif
