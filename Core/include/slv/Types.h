// ScanlineVolume core: basic value types shared by every stage.
// This directory is VTK-free by design (std and OpenMP only); a configure-time
// check in Core/CMakeLists.txt rejects any VTK include here.
#pragma once

#include <cstddef>
#include <cstdint>

namespace slv
{

struct Vec3
{
  double x = 0, y = 0, z = 0;
};

inline Vec3 operator-(const Vec3& a, const Vec3& b)
{
  return { a.x - b.x, a.y - b.y, a.z - b.z };
}
inline Vec3 operator+(const Vec3& a, const Vec3& b)
{
  return { a.x + b.x, a.y + b.y, a.z + b.z };
}
inline Vec3 operator*(double s, const Vec3& a)
{
  return { s * a.x, s * a.y, s * a.z };
}
inline double dot(const Vec3& a, const Vec3& b)
{
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline Vec3 cross(const Vec3& a, const Vec3& b)
{
  return { a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x };
}

/// A colour with opacity, straight (not premultiplied), components in [0, 1].
struct Rgba
{
  double r = 0, g = 0, b = 0, a = 0;
};

inline Rgba operator-(const Rgba& x, const Rgba& y)
{
  return { x.r - y.r, x.g - y.g, x.b - y.b, x.a - y.a };
}
inline Rgba operator+(const Rgba& x, const Rgba& y)
{
  return { x.r + y.r, x.g + y.g, x.b + y.b, x.a + y.a };
}
inline Rgba operator*(double s, const Rgba& x)
{
  return { s * x.r, s * x.g, s * x.b, s * x.a };
}

/// How the value is combined where several grids cover the same depth interval
/// (the overset case the thesis' 32-bit in_out flag could only detect, 3.1.5).
enum class OverlapPolicy : int
{
  Average = 0,  ///< mean of the covering grids' own interpolated fields
  Priority = 1, ///< the covering grid with the highest priority wins
  Sum = 2       ///< grids are separate media: extinction and emission add
};

/// Which covering grid wins under OverlapPolicy::Priority.
enum class PriorityRule : int
{
  FinestCell = 0, ///< the grid whose current cell is smallest (typical overset rule)
  BlockOrder = 1  ///< the grid that comes first in the input
};

/// How a covered depth interval (between two consecutive crossings) is
/// integrated (3.1.6 and beyond).
enum class IntegrationMethod : int
{
  Homogeneous = 0,   ///< the thesis: the mean of the end values, integrated exponentially
  PreIntegrated = 1, ///< exact for a scalar linear along the interval (PreIntegrationTable)
  Subdivided = 2     ///< N homogeneous sub-steps (RenderSettings::subdivisions)
};

/// How a ray's samples combine into its pixel (vtkVolumeMapper's blend modes).
enum class BlendMode : int
{
  Composite = 0,        ///< emission and absorption, front to back (3.1.6)
  MaximumIntensity = 1, ///< the largest scalar along the ray, through the transfer function
  MinimumIntensity = 2, ///< the smallest scalar along the ray
  AverageIntensity = 3, ///< mean of s * opacity(s) over the length whose s is in a range; grey
  Additive = 4,         ///< integral of s * opacity(s) per unit distance; grey
  /// Surfaces where the field crosses RenderSettings::isoValues, each of the
  /// colour and opacity the transfer function gives its value, composited
  /// front to back (VTK's ISOSURFACE_BLEND).
  Isosurface = 5,
  /// The field where each ray meets RenderSettings::slicePlane, through the
  /// transfer functions: one sample, no integration (VTK's SLICE_BLEND).
  Slice = 6
};

/// A clipping plane: the half-space dot(p - origin, normal) >= 0 is kept
/// (the side the normal points to, as VTK's clipping planes).
struct Plane
{
  Vec3 origin, normal;
};

/// One triangle of a cell face, as the data module hands it to the renderer.
/// The normal n = (v1 - v0) x (v2 - v0) decides the sides: cellPos lies on the
/// side n points to, cellNeg on the other. -1 means "outside the grid", so a
/// boundary face has exactly one of them negative and an interior face none.
/// Per view, the renderer turns this into the cell the ray is in after the
/// crossing, which gives both the entry/exit flag of 3.1.5 and cell scalars.
struct Face
{
  std::uint32_t v[3];
  std::int32_t cellPos;
  std::int32_t cellNeg;
};

} // namespace slv
