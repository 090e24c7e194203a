#include "slv/StructuredGridBuilder.h"

#include "CellValidity.h"

#include <algorithm>
#include <cmath>

namespace slv
{
Grid buildStructuredGrid(StructuredInput in, BuildReport& report)
{
  Grid g;
  const int ni = in.dims[0], nj = in.dims[1], nk = in.dims[2];
  const std::size_t np = static_cast<std::size_t>(ni) * nj * nk;
  const bool hasCells = ni >= 2 && nj >= 2 && nk >= 2;
  const std::size_t nc =
    hasCells ? static_cast<std::size_t>(ni - 1) * (nj - 1) * (nk - 1) : std::size_t(0);

  const bool sizesOk = in.points.size() == np && in.scalars.size() == (in.cellScalars ? nc : np) &&
                       (in.pointVisible.empty() || in.pointVisible.size() == np) &&
                       (in.cellVisible.empty() || in.cellVisible.size() == nc) && np < UINT32_MAX &&
                       nc < INT32_MAX;
  if (!sizesOk)
  {
    report.error = "array sizes do not match the structured dimensions";
    g.faces = std::make_unique<ExplicitFaceSet>(std::vector<Face>{});
    return g;
  }
  const std::vector<unsigned char> pointOk =
    usablePoints(in.points, in.scalars, in.cellScalars, in.pointVisible, report);

  auto pid = [&](int i, int j, int k)
  {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(ni) * (j + static_cast<std::size_t>(nj) * k);
  };

  std::vector<unsigned char> cellValid(nc, 0);
  std::vector<signed char> handed(nc, 1);
  g.cellSize.assign(nc, 0.0f);
  for (int k = 0; k + 1 < nk; ++k)
    for (int j = 0; j + 1 < nj; ++j)
      for (int i = 0; i + 1 < ni; ++i)
      {
        const std::size_t c =
          i + static_cast<std::size_t>(ni - 1) * (j + static_cast<std::size_t>(nj - 1) * k);
        std::size_t ids[8];
        int n = 0;
        for (int dk = 0; dk < 2; ++dk)
          for (int dj = 0; dj < 2; ++dj)
            for (int di = 0; di < 2; ++di)
              ids[n++] = pid(i + di, j + dj, k + dk);
        if (!usableCell(c, ids, 8, pointOk, in.cellVisible, in.scalars, in.cellScalars, report))
          continue;
        // Orientation from the mean edge vectors; its sign decides which side
        // of an index-space face is outward (left-handed grids are common).
        const Vec3* P = in.points.data();
        const Vec3 di = 0.25 * ((P[ids[1]] - P[ids[0]]) + (P[ids[3]] - P[ids[2]]) +
                                 (P[ids[5]] - P[ids[4]]) + (P[ids[7]] - P[ids[6]]));
        const Vec3 dj = 0.25 * ((P[ids[2]] - P[ids[0]]) + (P[ids[3]] - P[ids[1]]) +
                                 (P[ids[6]] - P[ids[4]]) + (P[ids[7]] - P[ids[5]]));
        const Vec3 dk = 0.25 * ((P[ids[4]] - P[ids[0]]) + (P[ids[5]] - P[ids[1]]) +
                                 (P[ids[6]] - P[ids[2]]) + (P[ids[7]] - P[ids[3]]));
        const double vol = dot(cross(di, dj), dk);
        const double diag = boxDiagonal(P, ids, 8);
        if (!(std::abs(vol) > kDegenerateVolume * diag * diag * diag))
        {
          ++report.degenerateCells;
          continue;
        }
        cellValid[c] = 1;
        handed[c] = vol > 0 ? 1 : -1;
        g.cellSize[c] = static_cast<float>(diag);
      }

  g.points = std::move(in.points);
  g.scalars = std::move(in.scalars);
  g.cellScalars = in.cellScalars;
  g.faces = std::make_unique<StructuredFaceSet>(in.dims, std::move(cellValid), std::move(handed));
  return g;
}

StructuredFaceSet::StructuredFaceSet(
  std::array<int, 3> dims, std::vector<unsigned char> cellValid, std::vector<signed char> handed)
  : Dims(dims)
  , CellValid(std::move(cellValid))
  , Handed(std::move(handed))
{
  std::size_t first = 0;
  const bool hasCells = dims[0] >= 2 && dims[1] >= 2 && dims[2] >= 2;
  for (int d = 0; d < 3; ++d)
  {
    FirstOfDir[d] = first;
    if (!hasCells)
      continue;
    std::size_t n = 1;
    for (int e = 0; e < 3; ++e)
      n *= static_cast<std::size_t>(e == d ? dims[e] : dims[e] - 1);
    first += n;
  }
  Count = 2 * first;
}

bool StructuredFaceSet::face(std::size_t id, Face& f) const
{
  const std::size_t quad = id / 2;
  const int d = quad >= FirstOfDir[2] ? 2 : (quad >= FirstOfDir[1] ? 1 : 0);
  // Extent of the quad lattice of direction d: n_d planes of (n-1) x (n-1) quads.
  int m[3];
  for (int e = 0; e < 3; ++e)
    m[e] = e == d ? Dims[e] : Dims[e] - 1;
  std::size_t local = quad - FirstOfDir[d];
  int base[3];
  base[0] = static_cast<int>(local % m[0]);
  local /= m[0];
  base[1] = static_cast<int>(local % m[1]);
  base[2] = static_cast<int>(local / m[1]);

  auto cellId = [&](int i, int j, int k)
  {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(Dims[0] - 1) * (j + static_cast<std::size_t>(Dims[1] - 1) * k);
  };
  std::int32_t below = -1, above = -1; // cells at index-lower / index-upper side along d
  if (base[d] >= 1)
  {
    int c[3] = { base[0], base[1], base[2] };
    --c[d];
    const std::size_t id0 = cellId(c[0], c[1], c[2]);
    if (CellValid[id0])
      below = static_cast<std::int32_t>(id0);
  }
  if (base[d] <= Dims[d] - 2)
  {
    const std::size_t id1 = cellId(base[0], base[1], base[2]);
    if (CellValid[id1])
      above = static_cast<std::int32_t>(id1);
  }
  if (below < 0 && above < 0)
    return false;

  // In-plane axes (u, v) cyclic after d, so du x dv points along +d in a
  // right-handed cell.
  const int u = (d + 1) % 3, v = (d + 2) % 3;
  auto pid = [&](int du, int dv)
  {
    int c[3] = { base[0], base[1], base[2] };
    c[u] += du;
    c[v] += dv;
    return static_cast<std::uint32_t>(
      c[0] + static_cast<std::size_t>(Dims[0]) * (c[1] + static_cast<std::size_t>(Dims[1]) * c[2]));
  };
  // The lowest-ID corner is (0,0); the split diagonal runs through it.
  const std::uint32_t c00 = pid(0, 0), c10 = pid(1, 0), c11 = pid(1, 1), c01 = pid(0, 1);
  if (id % 2 == 0)
    f.v[0] = c00, f.v[1] = c10, f.v[2] = c11;
  else
    f.v[0] = c00, f.v[1] = c11, f.v[2] = c01;
  const int h = Handed[below >= 0 ? below : above];
  f.cellPos = h > 0 ? above : below;
  f.cellNeg = h > 0 ? below : above;
  return true;
}

} // namespace slv
