// A ray's part inside an axis-aligned box.
#ifndef OracleBoxClip_h
#define OracleBoxClip_h

#include "OraclePixelRays.h"

namespace slvoracle
{
/// Narrows [tMin, tMax] to the ray's part inside the box (xmin, xmax, ymin,
/// ymax, zmin, zmax); false if none.
bool ClipToBox(const Ray& ray, const double* box, double& tMin, double& tMax);
}

#endif
