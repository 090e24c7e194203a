// The blanking conventions both oracles apply before their own tests of
// which cells are present (see each oracle's header).
#ifndef OracleCellPresence_h
#define OracleCellPresence_h

#include <vtkType.h>

#include <string>

class vtkDataArray;
class vtkDataSet;
class vtkDataSetAttributes;

namespace slvoracle
{
/// The named array, or the active scalars for an empty name.
vtkDataArray* FindScalars(vtkDataSetAttributes* attributes, const std::string& name);

/// Cell c is blanked: vtkGhostType HIDDENCELL, or not visible in a
/// vtkStructuredGrid or vtkUniformGrid.
bool IsCellHidden(vtkDataSet* ds, vtkIdType c);
}

#endif
