// One face crossing on a pixel ray: what the kernels (Kernels.h) work on.
#pragma once

#include "slv/DepthProfile.h"
#include "slv/Types.h"

#include <cstdint>
#include <vector>

namespace slv
{

/// One face crossing on a pixel ray, in depth order (unordered for the
/// extremum kernel).
struct Fragment
{
  double z; ///< screen depth
  double s; ///< the grid's scalar at the crossing (point scalars)
  std::uint32_t grid;
  std::int32_t cellAfter;  ///< cell the ray is in behind the face, -1 = outside
  std::int32_t cellBefore; ///< cell in front of the face, -1 = outside
  std::uint32_t span;      ///< its span in the scan-line's spans (the active X list's)
};

/// What the generic kernel may get per fragment besides the Fragment, each
/// array parallel to the fragments, or null when the frame has no use for
/// it (Kernels.h).
struct FragmentAttributes
{
  const Vec3* gradients = nullptr; ///< the field's gradient (shading, gradient opacity)
  const Rgba* colours = nullptr;   ///< embedded surfaces' lit colour; zero for volume grids
  /// Where the ray's depth profile goes (RenderSettings::depthProfile):
  /// its knots are appended; null when the frame records none.
  std::vector<ProfileKnot>* profile = nullptr;
};

} // namespace slv
