#include "OracleTestMeshes.h"

#include <vtkCellType.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>

namespace slvoracle
{
vtkSmartPointer<vtkUnstructuredGrid> Lattice(int n, LatticeKind kind)
{
  const int m = n + 1;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i)
        points->InsertNextPoint(double(i) / n, double(j) / n, double(k) / n);
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->Allocate();
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        auto c = [&](int a, int b, int d) -> vtkIdType
        { return (i + a) + m * ((j + b) + m * (k + d)); };
        if (kind == LatticeKind::Hexahedron)
        {
          const vtkIdType hex[8] = { c(0, 0, 0), c(1, 0, 0), c(1, 1, 0), c(0, 1, 0), c(0, 0, 1),
            c(1, 0, 1), c(1, 1, 1), c(0, 1, 1) };
          grid->InsertNextCell(VTK_HEXAHEDRON, 8, hex);
        }
        else if (kind == LatticeKind::Tetrahedron)
        {
          // Freudenthal: one tetrahedron per axis order, along the 000-111 diagonal.
          int order[3] = { 0, 1, 2 };
          do
          {
            int v[3] = { 0, 0, 0 };
            vtkIdType tet[4] = { c(0, 0, 0), 0, 0, 0 };
            for (int s = 0; s < 3; ++s)
            {
              v[order[s]] = 1;
              tet[s + 1] = c(v[0], v[1], v[2]);
            }
            grid->InsertNextCell(VTK_TETRA, 4, tet);
          } while (std::next_permutation(order, order + 3));
        }
        else if (kind == LatticeKind::Wedge)
        {
          const vtkIdType w0[6] = { c(0, 0, 0), c(1, 0, 0), c(1, 1, 0), c(0, 0, 1), c(1, 0, 1),
            c(1, 1, 1) };
          const vtkIdType w1[6] = { c(0, 0, 0), c(1, 1, 0), c(0, 1, 0), c(0, 0, 1), c(1, 1, 1),
            c(0, 1, 1) };
          grid->InsertNextCell(VTK_WEDGE, 6, w0);
          grid->InsertNextCell(VTK_WEDGE, 6, w1);
        }
        else
        {
          const vtkIdType apex =
            points->InsertNextPoint((i + 0.5) / n, (j + 0.5) / n, (k + 0.5) / n);
          const vtkIdType bases[6][4] = { { c(0, 0, 0), c(0, 1, 0), c(0, 1, 1), c(0, 0, 1) },
            { c(1, 0, 0), c(1, 0, 1), c(1, 1, 1), c(1, 1, 0) },
            { c(0, 0, 0), c(0, 0, 1), c(1, 0, 1), c(1, 0, 0) },
            { c(0, 1, 0), c(1, 1, 0), c(1, 1, 1), c(0, 1, 1) },
            { c(0, 0, 0), c(1, 0, 0), c(1, 1, 0), c(0, 1, 0) },
            { c(0, 0, 1), c(0, 1, 1), c(1, 1, 1), c(1, 0, 1) } };
          for (const auto& b : bases)
          {
            const vtkIdType pyramid[5] = { b[0], b[1], b[2], b[3], apex };
            grid->InsertNextCell(VTK_PYRAMID, 5, pyramid);
          }
        }
      }
  grid->SetPoints(points);
  return grid;
}
}
