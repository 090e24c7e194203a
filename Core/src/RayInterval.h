// The part of each pixel ray that is composited: inside the restrict box
// (3.1.5) and on the kept side of every clipping plane.
#pragma once

#include "slv/Renderer.h"
#include "slv/ScreenTransform.h"

#include <vector>

namespace slv
{

/// Cuts each ray to the restrict box and the clipping planes, exactly: the
/// compositor then takes the partial intervals at both ends (3.1.5). The
/// thesis inserts the box as clip polygons into the active lists; computing
/// the interval on the ray itself gives the same depths without adding
/// triangles, and extends to any number of planes.
class RayInterval
{
public:
  RayInterval(const ScreenTransform& xf, const RenderSettings& settings);
  /// Screen depths [z0, z1] of the kept part of the ray through pixel point
  /// (px, py): z0 = -inf when it starts at the eye (or the near plane),
  /// z1 = +inf when it never leaves. False when nothing of it is kept.
  bool range(double px, double py, double& z0, double& z1) const;

private:
  const ScreenTransform& Xf;
  bool Crop;
  Box CropBox;
  std::vector<Plane> Planes;
};

} // namespace slv
