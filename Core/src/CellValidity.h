// What makes a point or cell usable: shared by both grid builders.
#pragma once

#include "slv/Grid.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace slv
{

inline bool isFinite(const Vec3& p)
{
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

/// Does an input's colour field match its scalars: empty with
/// ColourSource::Scalars, one value per scalar otherwise?
inline bool colourFieldFits(ColourSource source, const std::vector<Vec3>& field, std::size_t values)
{
  return source == ColourSource::Scalars ? field.empty() : field.size() == values;
}

/// 1 for a point that is visible and has finite coordinates (and a finite
/// scalar when scalars are per point); invalid points are counted.
inline std::vector<unsigned char> usablePoints(const std::vector<Vec3>& points,
  const std::vector<float>& scalars, bool cellScalars, const std::vector<unsigned char>& visible,
  BuildReport& report)
{
  std::vector<unsigned char> ok(points.size(), 1);
  for (std::size_t p = 0; p < points.size(); ++p)
  {
    const bool valid = isFinite(points[p]) && (cellScalars || std::isfinite(scalars[p]));
    if (!valid)
      ++report.invalidPoints;
    ok[p] = valid && (visible.empty() || visible[p]);
  }
  return ok;
}

/// The error for a block past what triangle and cell ids can address.
inline std::string blockLimitError(std::size_t points, std::size_t cells)
{
  return std::to_string(points) + " points and " + std::to_string(cells) +
         " cells exceed a block's limit of 2^32 - 2 points and 2^31 - 2 cells (split it into "
         "several blocks)";
}

/// A cell is inside its grid when its point ids are in range, it is visible,
/// all its points are usable and (with cell scalars) its scalar is finite;
/// rejected cells are counted.
template<typename Id>
bool usableCell(std::size_t c, const Id* ids, int n, const std::vector<unsigned char>& pointOk,
  const std::vector<unsigned char>& cellVisible, const std::vector<float>& scalars,
  bool cellScalars, BuildReport& report)
{
  for (int k = 0; k < n; ++k)
    if (ids[k] < 0 || static_cast<std::size_t>(ids[k]) >= pointOk.size())
    {
      ++report.badConnectivityCells; // not blanking: corrupt input, reported
      return false;
    }
  bool ok = cellVisible.empty() || cellVisible[c];
  for (int k = 0; k < n; ++k)
    ok = ok && pointOk[ids[k]];
  if (cellScalars && !std::isfinite(scalars[c]))
  {
    ++report.invalidCellScalars;
    ok = false;
  }
  if (!ok)
    ++report.blankedCells;
  return ok;
}

/// Diagonal of the axis-aligned box of a cell's points: the cell size used by
/// the Priority policy and the scale of the degeneracy test.
template<typename Id>
double boxDiagonal(const Vec3* P, const Id* ids, int n)
{
  Vec3 lo = P[ids[0]], hi = P[ids[0]];
  for (int k = 1; k < n; ++k)
  {
    const Vec3& q = P[ids[k]];
    lo = { std::min(lo.x, q.x), std::min(lo.y, q.y), std::min(lo.z, q.z) };
    hi = { std::max(hi.x, q.x), std::max(hi.y, q.y), std::max(hi.z, q.z) };
  }
  return std::sqrt(dot(hi - lo, hi - lo));
}

/// A cell whose volume is below this fraction of diagonal^3 is degenerate.
constexpr double kDegenerateVolume = 1e-12;

} // namespace slv
