// The core's transfer table from a vtkVolumeProperty, for the benchmark
// tools that drive the core themselves (effect-costs, the anchors' floor).
#ifndef ScanlineCoreTable_h
#define ScanlineCoreTable_h

#include "slv/TransferTable.h"

#include <vtkColorTransferFunction.h>
#include <vtkPiecewiseFunction.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <vector>

namespace slvbench
{

/// The core's table from the property, sampled as the mapper samples it
/// (vtkScanlineVolumeMapper, n entries over the union of the colour and
/// opacity ranges).
inline slv::TransferTable coreTable(vtkVolumeProperty* prop, int n)
{
  vtkPiecewiseFunction* opacity = prop->GetScalarOpacity(0);
  vtkColorTransferFunction* color = prop->GetRGBTransferFunction(0);
  double range[2];
  opacity->GetRange(range);
  range[0] = std::min(range[0], color->GetRange()[0]);
  range[1] = std::max(range[1], color->GetRange()[1]);
  std::vector<float> rgb(3 * n), alpha(n);
  color->GetTable(range[0], range[1], n, rgb.data());
  opacity->GetTable(range[0], range[1], n, alpha.data());
  return slv::TransferTable::fromSamples(
    range[0], range[1], rgb.data(), alpha.data(), n, prop->GetScalarOpacityUnitDistance(0));
}

} // namespace slvbench

#endif
