#include "slv/NanCells.h"

#include "CellValidity.h"

#include <cmath>
#include <limits>

namespace slv
{
namespace
{
Grid noCells()
{
  Grid g;
  g.faces = std::make_unique<ExplicitFaceSet>(std::vector<Face>{});
  return g;
}

/// Per point (point scalars): finite coordinates and a NaN scalar. Counts
/// them, or (cell scalars) the NaN cell values, into `report`.
std::vector<unsigned char> nanPoints(const std::vector<Vec3>& points,
  const std::vector<float>& scalars, bool cellScalars, BuildReport& report)
{
  std::vector<unsigned char> nan;
  if (cellScalars)
  {
    for (float s : scalars)
      report.nanCellScalars += std::isnan(s);
    return nan;
  }
  nan.resize(points.size(), 0);
  for (std::size_t p = 0; p < points.size(); ++p)
  {
    nan[p] = isFinite(points[p]) && std::isnan(scalars[p]);
    report.nanPoints += nan[p];
  }
  return nan;
}

/// The input with only the NaN cells visible, as cell scalars (zeros while
/// building), without a colour field: a NaN cell has one colour.
template<class Input>
Input nanInput(const Input& in, std::vector<unsigned char> mask)
{
  Input copy = in;
  copy.scalars.assign(mask.size(), 0.0f);
  copy.cellScalars = true;
  copy.cellVisible = std::move(mask);
  copy.colourSource = ColourSource::Scalars;
  copy.colourField.clear();
  return copy;
}

/// The built grid's cells become NaN.
Grid finish(Grid g, std::size_t cells, BuildReport& report)
{
  // (A structured grid has faces from its IDs even without a valid cell.)
  if (cells == 0 || !g.faces || g.faces->size() == 0)
    return noCells();
  g.scalars.assign(g.scalars.size(), std::numeric_limits<float>::quiet_NaN());
  g.nanCells = true;
  report.nanCells = cells;
  return g;
}

bool visibleCell(const std::vector<unsigned char>& cellVisible, std::size_t c)
{
  return cellVisible.empty() || cellVisible[c];
}

/// The NaN cells of `in` (nc cells; sizes already checked), built by
/// `build`: with cell scalars those whose value is NaN, else those for
/// which touchesNan(c, nanPoint) holds.
template<class Input, class Touches, class Build>
Grid nanCellsOf(
  const Input& in, std::size_t nc, Touches&& touchesNan, Build&& build, BuildReport& report)
{
  const std::vector<unsigned char> nanPoint =
    nanPoints(in.points, in.scalars, in.cellScalars, report);
  if (report.nanPoints == 0 && report.nanCellScalars == 0)
    return noCells();
  std::vector<unsigned char> mask(nc, 0);
  std::size_t cells = 0;
  for (std::size_t c = 0; c < nc; ++c)
  {
    if (!visibleCell(in.cellVisible, c))
      continue;
    mask[c] = in.cellScalars ? std::isnan(in.scalars[c]) : touchesNan(c, nanPoint);
    cells += mask[c];
  }
  BuildReport scratch; // the grid builder's counts are of the block's own build
  return finish(build(nanInput(in, std::move(mask)), scratch), cells, report);
}
} // namespace

Grid buildNanCells(const StructuredInput& in, BuildReport& report)
{
  const int ni = in.dims[0], nj = in.dims[1], nk = in.dims[2];
  if (ni < 2 || nj < 2 || nk < 2)
    return noCells();
  const std::size_t np = static_cast<std::size_t>(ni) * nj * nk;
  const std::size_t nc = static_cast<std::size_t>(ni - 1) * (nj - 1) * (nk - 1);
  // Inconsistent sizes are the grid builder's error to report.
  if (in.points.size() != np || in.scalars.size() != (in.cellScalars ? nc : np) ||
      !(in.cellVisible.empty() || in.cellVisible.size() == nc))
    return noCells();
  const auto touches = [&](std::size_t c, const std::vector<unsigned char>& nanPoint)
  {
    const std::size_t i = c % (ni - 1), j = c / (ni - 1) % (nj - 1),
                      k = c / (static_cast<std::size_t>(ni - 1) * (nj - 1));
    for (int d = 0; d < 8; ++d)
      if (nanPoint[i + (d & 1) + ni * (j + ((d >> 1) & 1) + nj * (k + (d >> 2)))])
        return true;
    return false;
  };
  return nanCellsOf(
    in, nc, touches,
    [](StructuredInput nan, BuildReport& r) { return buildStructuredGrid(std::move(nan), r); },
    report);
}

Grid buildNanCells(const UnstructuredInput& in, BuildReport& report)
{
  const std::size_t nc = in.shapes.size();
  const std::size_t np = in.points.size();
  if (in.offsets.size() != nc + 1 || in.scalars.size() != (in.cellScalars ? nc : np) ||
      !(in.cellVisible.empty() || in.cellVisible.size() == nc))
    return noCells();
  const auto touches = [&](std::size_t c, const std::vector<unsigned char>& nanPoint)
  {
    const std::int64_t b = in.offsets[c], e = in.offsets[c + 1];
    if (b < 0 || b > e || e > static_cast<std::int64_t>(in.connectivity.size()))
      return false; // the grid builder rejects the cell
    for (std::int64_t k = b; k < e; ++k)
    {
      const std::int64_t p = in.connectivity[static_cast<std::size_t>(k)];
      if (p >= 0 && static_cast<std::size_t>(p) < np && nanPoint[static_cast<std::size_t>(p)])
        return true;
    }
    return false;
  };
  return nanCellsOf(
    in, nc, touches,
    [](UnstructuredInput nan, BuildReport& r) { return buildUnstructuredGrid(std::move(nan), r); },
    report);
}

} // namespace slv
