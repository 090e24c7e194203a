// The transfer function as both oracles read it: straight from the
// vtkVolumeProperty, in double precision, per scalar value. Colour comes
// from its colour (or gray) function; opacity alpha from its scalar opacity,
// clamped to [0, 1 - 1e-7], becomes the extinction
// sigma = -ln(1 - alpha) / u, u the ScalarOpacityUnitDistance (1 if not
// positive).
#ifndef OracleTransfer_h
#define OracleTransfer_h

#include "OracleVec3.h"

#include <mutex>

class vtkColorTransferFunction;
class vtkPiecewiseFunction;
class vtkVolumeProperty;

namespace slvoracle
{
class Transfer
{
public:
  explicit Transfer(vtkVolumeProperty* prop);

  void Evaluate(double s, double& sigma, Vec3& color) const;

private:
  vtkPiecewiseFunction* Gray;
  vtkColorTransferFunction* Color;
  vtkPiecewiseFunction* Opacity;
  double UnitDistance;
  // VTK's evaluators are not documented as thread safe: calls are serialised.
  mutable std::mutex Mutex;
};
}

#endif
