#include "OracleTransfer.h"

#include <vtkColorTransferFunction.h>
#include <vtkPiecewiseFunction.h>
#include <vtkVolumeProperty.h>

#include <algorithm>

namespace slvoracle
{
Transfer::Transfer(vtkVolumeProperty* prop)
{
  this->Gray = prop->GetColorChannels() == 1 ? prop->GetGrayTransferFunction(0) : nullptr;
  this->Color = this->Gray ? nullptr : prop->GetRGBTransferFunction(0);
  this->Opacity = prop->GetScalarOpacity(0);
  const double u = prop->GetScalarOpacityUnitDistance(0);
  this->UnitDistance = u > 0 ? u : 1.0;
}

void Transfer::Evaluate(double s, double& sigma, Vec3& color) const
{
  std::lock_guard<std::mutex> lock(this->Mutex);
  if (this->Gray)
  {
    const double g = this->Gray->GetValue(s);
    color = { g, g, g };
  }
  else
  {
    this->Color->GetColor(s, color.data());
  }
  const double alpha = std::clamp(this->Opacity->GetValue(s), 0.0, 1.0 - 1e-7);
  sigma = -std::log(1.0 - alpha) / this->UnitDistance;
}
}
