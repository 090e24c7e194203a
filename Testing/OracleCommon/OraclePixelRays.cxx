#include "OraclePixelRays.h"

#include <vtkCamera.h>

namespace slvoracle
{
PixelRays::PixelRays(vtkCamera* cam, int width, int height)
  : Width(width)
  , Height(height)
{
  this->Eye = ToVec(cam->GetPosition());
  this->View = Normalized(Sub(ToVec(cam->GetFocalPoint()), this->Eye));
  const Vec3 up = ToVec(cam->GetViewUp());
  this->Up = Normalized(Sub(up, Scale(this->View, Dot(up, this->View))));
  this->Right = Cross(this->View, this->Up);
  this->Parallel = cam->GetParallelProjection() != 0;
  const double pi = std::acos(-1.0);
  this->Focal = (height / 2.0) / std::tan(cam->GetViewAngle() * pi / 360.0);
  this->PixelSize = 2.0 * cam->GetParallelScale() / height;
}

Ray PixelRays::Through(int i, int j) const
{
  const double x = i + 0.5 - this->Width / 2.0, y = j + 0.5 - this->Height / 2.0;
  const Vec3 offset = Add(Scale(this->Right, x), Scale(this->Up, y));
  if (this->Parallel)
    return { Add(this->Eye, Scale(offset, this->PixelSize)), this->View, 1.0 };
  const Vec3 dir = Normalized(Add(Scale(this->View, this->Focal), offset));
  return { this->Eye, dir, Dot(dir, this->View) };
}
}
