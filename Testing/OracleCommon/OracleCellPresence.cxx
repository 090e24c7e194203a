#include "OracleCellPresence.h"

#include <vtkDataArray.h>
#include <vtkDataSet.h>
#include <vtkDataSetAttributes.h>
#include <vtkStructuredGrid.h>
#include <vtkUniformGrid.h>
#include <vtkUnsignedCharArray.h>

namespace slvoracle
{
vtkDataArray* FindScalars(vtkDataSetAttributes* attributes, const std::string& name)
{
  return name.empty() ? attributes->GetScalars() : attributes->GetArray(name.c_str());
}

bool IsCellHidden(vtkDataSet* ds, vtkIdType c)
{
  vtkUnsignedCharArray* ghost = ds->GetCellGhostArray();
  if (ghost && (ghost->GetValue(c) & vtkDataSetAttributes::HIDDENCELL))
    return true;
  if (auto* sg = vtkStructuredGrid::SafeDownCast(ds))
    return !sg->IsCellVisible(c);
  if (auto* ug = vtkUniformGrid::SafeDownCast(ds))
    return !ug->IsCellVisible(c);
  return false;
}
}
