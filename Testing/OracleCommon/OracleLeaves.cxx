#include "OracleLeaves.h"

#include <vtkDataObjectTree.h>
#include <vtkDataObjectTreeRange.h>

namespace slvoracle
{
std::vector<vtkDataObject*> Leaves(vtkDataObject* input)
{
  std::vector<vtkDataObject*> leaves;
  if (auto* tree = vtkDataObjectTree::SafeDownCast(input))
  {
    // Spelled out: VTK 9.2's range visits only the top-level children,
    // empty ones included, by default.
    using Opts = vtk::DataObjectTreeOptions;
    for (vtkDataObject* leaf :
      vtk::Range(tree, Opts::SkipEmptyNodes | Opts::VisitOnlyLeaves | Opts::TraverseSubTree))
      leaves.push_back(leaf);
  }
  else if (input)
  {
    leaves.push_back(input);
  }
  return leaves;
}
}
