// vtkScanlineVolumeMapper's statistics: each getter reads the one place the
// statistic is kept (the last frame's slv::RenderStats, the scene, the
// transfer tables or the sort-first exchange).
#include "vtkScanlineVolumeMapperInternals.h"

#include "vtkDoubleArray.h"

#include <algorithm>

vtkTypeUInt64 vtkScanlineVolumeMapper::GetLastTriangleCount() const
{
  return this->Impl->Stats.triangles;
}

vtkTypeUInt64 vtkScanlineVolumeMapper::GetLastActiveTriangleCount() const
{
  return this->Impl->Stats.activeTriangles;
}

vtkTypeUInt64 vtkScanlineVolumeMapper::GetLastFragmentCount() const
{
  return this->Impl->Stats.fragments;
}

vtkTypeUInt64 vtkScanlineVolumeMapper::GetLastNearClippedCount() const
{
  return this->Impl->Stats.nearClippedTriangles;
}

vtkTypeUInt64 vtkScanlineVolumeMapper::GetLastStateErrors() const
{
  return this->Impl->Stats.stateErrors;
}

const char* vtkScanlineVolumeMapper::GetLastKernel() const
{
  return this->Impl->Stats.kernel;
}

double vtkScanlineVolumeMapper::GetLastTransformTime() const
{
  return this->Impl->Stats.transformSeconds;
}

double vtkScanlineVolumeMapper::GetLastBucketTime() const
{
  return this->Impl->Stats.bucketSeconds;
}

double vtkScanlineVolumeMapper::GetLastScanTime() const
{
  return this->Impl->Stats.scanSeconds;
}

double vtkScanlineVolumeMapper::GetLastBucketSerialTime() const
{
  return this->Impl->Stats.bucketSerialSeconds;
}

void vtkScanlineVolumeMapper::GetLastBandTimes(vtkDoubleArray* out) const
{
  if (!out)
    return;
  const std::vector<double>& t = this->Impl->Stats.bandSeconds;
  out->SetNumberOfComponents(1);
  out->SetNumberOfTuples(static_cast<vtkIdType>(t.size()));
  std::copy(t.begin(), t.end(), out->GetPointer(0));
}

vtkTypeUInt64 vtkScanlineVolumeMapper::GetLastCulledTriangleCount() const
{
  return this->Impl->Stats.culledTriangles;
}

double vtkScanlineVolumeMapper::GetLastCullTime() const
{
  return this->Impl->Stats.cullSeconds;
}

vtkTypeUInt64 vtkScanlineVolumeMapper::GetLastPreviewBoxCount() const
{
  return this->Impl->Stats.previewBoxes;
}

double vtkScanlineVolumeMapper::GetLastPreviewError() const
{
  return this->Impl->Stats.previewError;
}

const double* vtkScanlineVolumeMapper::GetLastMaxPhaseTimes() const
{
  return this->Impl->Stats.slowestPhaseSeconds;
}

bool vtkScanlineVolumeMapper::GetLastFrameAborted() const
{
  return this->Impl->Stats.aborted;
}

bool vtkScanlineVolumeMapper::GetKdTreeInUse() const
{
  return this->Impl->Scene->GetTreeUsable();
}

int vtkScanlineVolumeMapper::GetSceneBuildCount() const
{
  return this->Impl->Scene->GetBuildCount();
}

double vtkScanlineVolumeMapper::GetLastSceneBuildTime() const
{
  return this->Impl->Scene->GetLastBuildTime();
}

int vtkScanlineVolumeMapper::GetGradientBuildCount() const
{
  return this->Impl->Scene->GetGradientBuildCount();
}

double vtkScanlineVolumeMapper::GetLastGradientTime() const
{
  return this->Impl->Scene->GetLastGradientTime();
}

int vtkScanlineVolumeMapper::GetPreIntegrationBuildCount() const
{
  return this->Impl->Transfer.GetPreIntegrationBuildCount();
}

double vtkScanlineVolumeMapper::GetLastPreIntegrationBuildTime() const
{
  return this->Impl->Transfer.GetLastPreIntegrationBuildTime();
}

double vtkScanlineVolumeMapper::GetPreIntegrationTableError() const
{
  const slv::PreIntegrationTable* pre = this->Impl->Transfer.GetPreIntegration();
  return pre ? pre->statedError() : 0.0;
}

int vtkScanlineVolumeMapper::GetNumberOfGrids() const
{
  return static_cast<int>(this->Impl->Scene->GetGrids().size());
}

int vtkScanlineVolumeMapper::GetNumberOfSurfaces() const
{
  int n = 0;
  for (const slv::Grid* g : this->Impl->Scene->GetGrids())
    n += g->surface ? 1 : 0;
  return n;
}

// The last parallel frame's exchange, as vtkScanlineSortFirst keeps it (0
// before any, and after SetController, which starts it afresh).
vtkTypeInt64 vtkScanlineVolumeMapper::GetLastBytesSent() const
{
  return this->Impl->SortFirst->GetLastBytesSent();
}

vtkTypeInt64 vtkScanlineVolumeMapper::GetLastBytesReceived() const
{
  return this->Impl->SortFirst->GetLastBytesReceived();
}

vtkTypeInt64 vtkScanlineVolumeMapper::GetLastBytesTotal() const
{
  return this->Impl->SortFirst->GetLastBytesTotal();
}

double vtkScanlineVolumeMapper::GetLastDistributeTime() const
{
  return this->Impl->SortFirst->GetLastDistributeTime();
}

double vtkScanlineVolumeMapper::GetLastExchangeTime() const
{
  return this->Impl->SortFirst->GetLastExchangeTime();
}

double vtkScanlineVolumeMapper::GetLastGatherTime() const
{
  return this->Impl->SortFirst->GetLastGatherTime();
}

void vtkScanlineVolumeMapper::GetLastRows(int rows[2]) const
{
  rows[0] = this->Impl->SortFirst->GetLastFirstRow();
  rows[1] = this->Impl->SortFirst->GetLastEndRow();
}

vtkTypeBool vtkScanlineVolumeMapper::GetLastTrianglesReused() const
{
  return this->Impl->SortFirst->GetLastReused() ? 1 : 0;
}

vtkTypeUInt64 vtkScanlineVolumeMapper::GetLastEmptySpaceTriangleCount() const
{
  return this->Impl->Stats.emptySpaceTriangles;
}

vtkTypeUInt64 vtkScanlineVolumeMapper::GetEmptyCellCount() const
{
  return this->Impl->EmptySpace.emptyCells();
}

vtkTypeUInt64 vtkScanlineVolumeMapper::GetClassifiedCellCount() const
{
  return this->Impl->EmptySpace.cells();
}

int vtkScanlineVolumeMapper::GetEmptySpaceBuildCount() const
{
  return this->Impl->EmptySpace.builds();
}

double vtkScanlineVolumeMapper::GetLastEmptySpaceBuildTime() const
{
  return this->Impl->LastEmptySpaceBuildTime;
}

vtkTypeUInt64 vtkScanlineVolumeMapper::GetTransparentCellCount() const
{
  return this->Impl->EmptySpace.transparentCells();
}
