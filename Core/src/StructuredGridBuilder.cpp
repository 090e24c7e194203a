#include "slv/StructuredGridBuilder.h"

#include "CellValidity.h"
#include "CoincidentPoints.h"
#include "QuadDiagonal.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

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

  if (np >= UINT32_MAX || nc >= INT32_MAX)
  {
    report.error = blockLimitError(np, nc);
    g.faces = std::make_unique<ExplicitFaceSet>(std::vector<Face>{});
    return g;
  }
  const bool sizesOk = in.points.size() == np && in.scalars.size() == (in.cellScalars ? nc : np) &&
                       (in.pointVisible.empty() || in.pointVisible.size() == np) &&
                       (in.cellVisible.empty() || in.cellVisible.size() == nc);
  if (!sizesOk || !colourFieldFits(in.colourSource, in.colourField, in.scalars.size()))
  {
    report.error = "array sizes do not match the structured dimensions";
    g.faces = std::make_unique<ExplicitFaceSet>(std::vector<Face>{});
    return g;
  }
  report.weldedPoints = weldCoincidentPoints(in.dims, in.points);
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

  const int split = in.quadSplit == 4 ? 4 : 2;
  auto faces = std::make_unique<StructuredFaceSet>(
    in.dims, std::move(cellValid), std::move(handed), split, np);
  if (split == 2)
    faces->chooseDiagonals(in.points);
  if (split == 4)
  {
    // Quad q's centre becomes point np + q: the mean of its corners.
    const std::size_t nq = faces->quads();
    if (np + nq >= UINT32_MAX)
    {
      report.error = "too many points after splitting quadrilaterals in four";
      g.faces = std::make_unique<ExplicitFaceSet>(std::vector<Face>{});
      return g;
    }
    in.points.resize(np + nq);
    const bool pointColours = !in.cellScalars && !in.colourField.empty();
    if (!in.cellScalars)
      in.scalars.resize(np + nq);
    if (pointColours)
      in.colourField.resize(np + nq);
    std::uint32_t c[4];
    for (std::size_t q = 0; q < nq; ++q)
    {
      faces->quadCorners(q, c);
      in.points[np + q] =
        0.25 * (in.points[c[0]] + in.points[c[1]] + in.points[c[2]] + in.points[c[3]]);
      if (!in.cellScalars)
        in.scalars[np + q] =
          0.25f * (in.scalars[c[0]] + in.scalars[c[1]] + in.scalars[c[2]] + in.scalars[c[3]]);
      if (pointColours)
        in.colourField[np + q] = 0.25 * (in.colourField[c[0]] + in.colourField[c[1]] +
                                          in.colourField[c[2]] + in.colourField[c[3]]);
    }
  }
  g.points = std::move(in.points);
  g.scalars = std::move(in.scalars);
  g.cellScalars = in.cellScalars;
  g.colourSource = in.colourSource;
  g.colourField = std::move(in.colourField);
  g.faces = std::move(faces);
  for (const Vec3& p : g.points)
    g.bounds.add(p);
  return g;
}

StructuredFaceSet::StructuredFaceSet(std::array<int, 3> dims, std::vector<unsigned char> cellValid,
  std::vector<signed char> handed, int quadSplit, std::size_t centreBase)
  : Dims(dims)
  , PerQuad(quadSplit == 4 ? 4 : 2)
  , CentreBase(centreBase)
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
  Count = PerQuad * first;
  // Index steps and per-direction quad counts, so that decoding a face (every
  // triangle of every frame, twice: Y-buckets and active list) is adds and
  // multiplies only, apart from locate()'s two divisions.
  const std::array<std::size_t, 3> cellDims = { static_cast<std::size_t>(std::max(dims[0] - 1, 0)),
    static_cast<std::size_t>(std::max(dims[1] - 1, 0)),
    static_cast<std::size_t>(std::max(dims[2] - 1, 0)) };
  PointStride = { 1, static_cast<std::size_t>(dims[0]),
    static_cast<std::size_t>(dims[0]) * static_cast<std::size_t>(dims[1]) };
  CellStride = { 1, cellDims[0], cellDims[0] * cellDims[1] };
  for (int d = 0; d < 3; ++d)
  {
    StrideU[d] = PointStride[(d + 1) % 3];
    StrideV[d] = PointStride[(d + 2) % 3];
    for (int e = 0; e < 2; ++e)
      QuadDims[d][e] = static_cast<std::uint32_t>(e == d ? dims[e] : std::max(dims[e] - 1, 0));
  }
}

void StructuredFaceSet::quadCorners(std::size_t quad, std::uint32_t c[4]) const
{
  int d, base[3];
  locate(quad, d, base);
  corners(d, base, c);
}

void StructuredFaceSet::chooseDiagonals(const std::vector<Vec3>& points)
{
  const std::size_t nq = quads();
  SecondDiagonal.assign((nq + 63) / 64, 0);
  std::uint32_t c[4];
  for (std::size_t q = 0; q < nq; ++q)
  {
    quadCorners(q, c);
    if (splitOnSecondDiagonal(points[c[0]], points[c[1]], points[c[2]], points[c[3]]))
      SecondDiagonal[q >> 6] |= std::uint64_t(1) << (q & 63);
  }
}

void StructuredFaceSet::corners(int d, const int base[3], std::uint32_t c[4]) const
{
  // (0,0), (1,0), (1,1), (0,1) in the in-plane axes u, v cyclic after d.
  const std::size_t o = base[0] * PointStride[0] + base[1] * PointStride[1] +
                        static_cast<std::size_t>(base[2]) * PointStride[2];
  c[0] = static_cast<std::uint32_t>(o);
  c[1] = static_cast<std::uint32_t>(o + StrideU[d]);
  c[2] = static_cast<std::uint32_t>(o + StrideU[d] + StrideV[d]);
  c[3] = static_cast<std::uint32_t>(o + StrideV[d]);
}

void StructuredFaceSet::locate(std::size_t quad, int& d, int base[3]) const
{
  d = quad >= FirstOfDir[2] ? 2 : (quad >= FirstOfDir[1] ? 1 : 0);
  // 32-bit division: this runs for every triangle of every frame, and a
  // 64-bit one costs several times more on common CPUs. A direction has no
  // more quads than the grid has points, which the builder keeps below 2^32.
  const std::uint32_t l = static_cast<std::uint32_t>(quad - FirstOfDir[d]);
  const std::uint32_t m0 = QuadDims[d][0], m1 = QuadDims[d][1];
  const std::uint32_t rest = l / m0;
  base[0] = static_cast<int>(l - rest * m0);
  base[1] = static_cast<int>(rest % m1);
  base[2] = static_cast<int>(rest / m1);
}

bool StructuredFaceSet::face(std::size_t id, Face& f) const
{
  const std::size_t quad = PerQuad == 4 ? id >> 2 : id >> 1;
  const std::size_t part = id & static_cast<std::size_t>(PerQuad - 1);
  int d, base[3];
  locate(quad, d, base);

  // The cell at base, and the one before it along d (base[d] may be the
  // last point layer: then only the one before exists).
  const std::size_t cell = base[0] * CellStride[0] + base[1] * CellStride[1] +
                           static_cast<std::size_t>(base[2]) * CellStride[2];
  std::int32_t below = -1, above = -1; // cells at index-lower / index-upper side along d
  if (base[d] >= 1)
  {
    const std::size_t id0 = cell - CellStride[d];
    if (CellValid[id0])
      below = static_cast<std::int32_t>(id0);
  }
  if (base[d] <= Dims[d] - 2 && CellValid[cell])
    above = static_cast<std::int32_t>(cell);
  if (below < 0 && above < 0)
    return false;

  // Corners in cyclic order from the lowest-ID one, (0,0), (1,0), (1,1),
  // (0,1) in the in-plane axes cyclic after d, so the winding points along
  // +d in a right-handed cell.
  std::uint32_t c[4];
  corners(d, base, c);
  if (PerQuad == 4) // around the centre
    f.v[0] = c[part], f.v[1] = c[(part + 1) % 4],
    f.v[2] = static_cast<std::uint32_t>(CentreBase + quad);
  else
  {
    // The diagonal c0-c2, or c1-c3 (QuadDiagonal.h); the winding is kept.
    const int s = !SecondDiagonal.empty() && (SecondDiagonal[quad >> 6] >> (quad & 63) & 1) ? 1 : 0;
    f.v[0] = c[s];
    f.v[1] = c[s + 1 + part];
    f.v[2] = c[(s + 2 + part) & 3];
  }
  const int h = Handed[below >= 0 ? below : above];
  f.cellPos = h > 0 ? above : below;
  f.cellNeg = h > 0 ? below : above;
  return true;
}

} // namespace slv
