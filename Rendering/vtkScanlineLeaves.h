/**
 * @file    vtkScanlineLeaves.h
 * @brief   The blocks a scan-line scene is made of: every non-empty leaf of a
 *          data-object tree, in the tree's order.
 *
 * VTK's own range (vtk::Range) with the options every block loop of the
 * project needs, spelled once: skip empty nodes, visit only leaves, and
 * descend into sub-trees (vtk::Range's default does none of these).
 * `for (vtkDataObject* leaf : vtkScanlineLeaves(tree))`.
 */
#ifndef vtkScanlineLeaves_h
#define vtkScanlineLeaves_h

#include "vtkDataObjectTree.h"
#include "vtkDataObjectTreeRange.h"

inline auto vtkScanlineLeaves(vtkDataObjectTree* tree)
{
  using Options = vtk::DataObjectTreeOptions;
  return vtk::Range(
    tree, Options::SkipEmptyNodes | Options::VisitOnlyLeaves | Options::TraverseSubTree);
}

#endif
