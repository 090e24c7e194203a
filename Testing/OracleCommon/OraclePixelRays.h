// The oracles' camera model: pixel (i, j) is the ray through viewport point
// (i + 0.5, j + 0.5) in pixel units, row 0 at the bottom. Perspective rays
// start at the eye; parallel rays on the plane through the camera position
// normal to the view direction.
#ifndef OraclePixelRays_h
#define OraclePixelRays_h

#include "OracleVec3.h"

class vtkCamera;

namespace slvoracle
{
struct Ray
{
  Vec3 origin, dir; // dir has unit length: t is world distance
  double depthPerT; // view depth gained per unit t
  Vec3 At(double t) const { return Add(this->origin, Scale(this->dir, t)); }
};

class PixelRays
{
public:
  PixelRays(vtkCamera* cam, int width, int height);

  Ray Through(int i, int j) const;

private:
  int Width, Height;
  Vec3 Eye{}, View{}, Up{}, Right{};
  bool Parallel = false;
  double Focal = 1, PixelSize = 1;
};
}

#endif
