/**
 * @class   vtkScanlineTransferTables
 * @brief   The sampled transfer function and its pre-integration table,
 *          kept across frames (private to vtkScanlineVolumeMapper).
 *
 * The colour and scalar opacity of component 0 are sampled over the union
 * of their ranges into slv::TransferTable; the core clamps outside it, as
 * VTK does; NaN maps to the colour function's NanColor and NanOpacity
 * (per unit distance). Both tables follow the vtkVolumeProperty, not the camera: the
 * samples are taken again when the property or the sample count changes,
 * and the pre-integration table (thesis 3.1.6's interval integral made
 * exact for linear scalars) only when the samples themselves differ.
 */
#ifndef vtkScanlineTransferTables_h
#define vtkScanlineTransferTables_h

#include "vtkType.h" // For vtkMTimeType

#include "slv/PreIntegration.h"
#include "slv/TransferTable.h"

#include <memory> // For std::unique_ptr

class vtkVolumeProperty;

class vtkScanlineTransferTables
{
public:
  /// Brings the tables up to date for `prop`. The pre-integration table is
  /// built only when `preIntegrated` (with `preIntegrationSize` entries per
  /// axis).
  void Update(vtkVolumeProperty* prop, int samples, bool preIntegrated, int preIntegrationSize);

  const slv::TransferTable& GetTable() const { return this->Table; }
  /// Null until a pre-integrated frame needed it.
  const slv::PreIntegrationTable* GetPreIntegration() const { return this->Pre.get(); }
  /// How many times the pre-integration table was built, and the seconds
  /// of the last build.
  int GetPreIntegrationBuildCount() const { return this->PreBuildCount; }
  double GetLastPreIntegrationBuildTime() const { return this->LastPreBuildTime; }

private:
  slv::TransferTable Table;
  vtkVolumeProperty* TableProperty = nullptr;
  vtkMTimeType TableTime = 0;
  int TableSamples = 0;
  std::unique_ptr<slv::PreIntegrationTable> Pre;
  bool PreStale = true;
  int PreBuildCount = 0;
  double LastPreBuildTime = 0;
};

#endif
