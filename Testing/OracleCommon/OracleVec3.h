// Double-precision 3-vectors for the oracles (Testing/Reference and
// Testing/GroundTruth), which share no code with the engine's geometry.
#ifndef OracleVec3_h
#define OracleVec3_h

#include <array>
#include <cmath>

namespace slvoracle
{
using Vec3 = std::array<double, 3>;

inline Vec3 Add(const Vec3& a, const Vec3& b)
{
  return { a[0] + b[0], a[1] + b[1], a[2] + b[2] };
}
inline Vec3 Sub(const Vec3& a, const Vec3& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
inline Vec3 Scale(const Vec3& a, double s)
{
  return { a[0] * s, a[1] * s, a[2] * s };
}
inline double Dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline Vec3 Cross(const Vec3& a, const Vec3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
inline double Norm(const Vec3& a)
{
  return std::sqrt(Dot(a, a));
}
inline Vec3 Normalized(const Vec3& a)
{
  return Scale(a, 1.0 / Norm(a));
}
inline Vec3 ToVec(const double p[3])
{
  return { p[0], p[1], p[2] };
}
inline bool IsFinite(const Vec3& p)
{
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}
}

#endif
