#include "vtkScanlineTransferTables.h"

#include "vtkColorTransferFunction.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkTimerLog.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <vector>

namespace
{
/// Samples the property's colour (RGB or gray) and scalar opacity over the
/// union of their ranges.
slv::TransferTable sample(vtkVolumeProperty* prop, int n)
{
  vtkPiecewiseFunction* opacity = prop->GetScalarOpacity(0);
  const bool rgbColor = prop->GetColorChannels(0) == 3;
  vtkColorTransferFunction* color = rgbColor ? prop->GetRGBTransferFunction(0) : nullptr;
  vtkPiecewiseFunction* gray = rgbColor ? nullptr : prop->GetGrayTransferFunction(0);
  double range[2];
  opacity->GetRange(range);
  const double* cr = rgbColor ? color->GetRange() : gray->GetRange();
  range[0] = std::min(range[0], cr[0]);
  range[1] = std::max(range[1], cr[1]);
  if (!(range[1] > range[0]))
    range[1] = range[0] + 1;
  std::vector<float> rgb(3 * n), alpha(n);
  if (rgbColor)
    color->GetTable(range[0], range[1], n, rgb.data());
  else
  {
    gray->GetTable(range[0], range[1], n, alpha.data()); // alpha as scratch
    for (int k = 0; k < n; ++k)
      rgb[3 * k] = rgb[3 * k + 1] = rgb[3 * k + 2] = alpha[k];
  }
  opacity->GetTable(range[0], range[1], n, alpha.data());
  slv::TransferTable t = slv::TransferTable::fromSamples(
    range[0], range[1], rgb.data(), alpha.data(), n, prop->GetScalarOpacityUnitDistance(0));
  // NaN cells take the colour map's NaN colour, its NaN opacity per unit
  // distance; a gray function has no NaN colour, so they stay transparent.
  if (color)
  {
    const double* nan = color->GetNanColor();
    t.setNan(nan[0], nan[1], nan[2], color->GetNanOpacity());
  }
  return t;
}
} // namespace

void vtkScanlineTransferTables::Update(
  vtkVolumeProperty* prop, int samples, bool preIntegrated, int preIntegrationSize)
{
  if (this->TableProperty != prop || this->TableTime != prop->GetMTime() ||
      this->TableSamples != samples)
  {
    slv::TransferTable fresh = sample(prop, samples);
    // A property's MTime also moves when nothing sampled changed (vtkVolume
    // and other mappers touch it while rendering): the pre-integration table
    // is stale only when the samples themselves differ.
    const auto same = [](const slv::TransferTable::Entry& a, const slv::TransferTable::Entry& b)
    { return a.r == b.r && a.g == b.g && a.b == b.b && a.sigma == b.sigma; };
    this->PreStale =
      this->PreStale || fresh.lo != this->Table.lo || fresh.hi != this->Table.hi ||
      fresh.entries.size() != this->Table.entries.size() ||
      !std::equal(fresh.entries.begin(), fresh.entries.end(), this->Table.entries.begin(), same);
    this->Table = std::move(fresh);
    this->TableProperty = prop;
    this->TableTime = prop->GetMTime();
    this->TableSamples = samples;
  }
  if (preIntegrated && (this->PreStale || !this->Pre || this->Pre->size() != preIntegrationSize))
  {
    vtkNew<vtkTimerLog> timer;
    timer->StartTimer();
    this->Pre = std::make_unique<slv::PreIntegrationTable>(this->Table, preIntegrationSize);
    timer->StopTimer();
    this->LastPreBuildTime = timer->GetElapsedTime();
    ++this->PreBuildCount;
    this->PreStale = false;
  }
}
