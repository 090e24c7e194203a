#include "slv/UnstructuredGridBuilder.h"

#include "CellValidity.h"
#include "QuadDiagonal.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace slv
{
namespace
{

// Local faces in cyclic order, VTK point numbering; -1 ends a triangle.
struct ShapeFaces
{
  int points;
  int count;
  int face[6][4];
};

const ShapeFaces& facesOf(CellShape s)
{
  static const ShapeFaces tetra{ 4, 4,
    { { 0, 1, 3, -1 }, { 1, 2, 3, -1 }, { 2, 0, 3, -1 }, { 0, 2, 1, -1 } } };
  static const ShapeFaces hexa{ 8, 6,
    { { 0, 4, 7, 3 }, { 1, 2, 6, 5 }, { 0, 1, 5, 4 }, { 3, 7, 6, 2 }, { 0, 3, 2, 1 },
      { 4, 5, 6, 7 } } };
  static const ShapeFaces wedge{ 6, 5,
    { { 0, 1, 2, -1 }, { 3, 5, 4, -1 }, { 0, 3, 4, 1 }, { 1, 4, 5, 2 }, { 2, 5, 3, 0 } } };
  static const ShapeFaces pyramid{ 5, 5,
    { { 0, 3, 2, 1 }, { 0, 1, 4, -1 }, { 1, 2, 4, -1 }, { 2, 3, 4, -1 }, { 3, 0, 4, -1 } } };
  static const ShapeFaces voxel{ 8, 6,
    { { 0, 4, 6, 2 }, { 1, 3, 7, 5 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 }, { 0, 2, 3, 1 },
      { 4, 5, 7, 6 } } };
  static const ShapeFaces none{ 0, 0, {} };
  switch (s)
  {
    case CellShape::Tetra:
      return tetra;
    case CellShape::Hexahedron:
      return hexa;
    case CellShape::Wedge:
      return wedge;
    case CellShape::Pyramid:
      return pyramid;
    case CellShape::Voxel:
      return voxel;
    default:
      return none;
  }
}

struct FaceRecord
{
  std::array<std::uint32_t, 4> key; // sorted vertex ids; UINT32_MAX pads a triangle
  std::uint32_t cell;
  std::uint8_t local;
  bool operator<(const FaceRecord& o) const { return key != o.key ? key < o.key : cell < o.cell; }
};

} // namespace

Grid buildUnstructuredGrid(UnstructuredInput in, BuildReport& report)
{
  Grid g;
  const std::size_t np = in.points.size();
  const std::size_t nc = in.shapes.size();
  if (np >= UINT32_MAX || nc >= INT32_MAX)
  {
    report.error = blockLimitError(np, nc);
    g.faces = std::make_unique<ExplicitFaceSet>(std::vector<Face>{});
    return g;
  }
  bool sizesOk = in.offsets.size() == nc + 1 && in.offsets.front() == 0 &&
                 in.scalars.size() == (in.cellScalars ? nc : np) &&
                 (in.pointVisible.empty() || in.pointVisible.size() == np) &&
                 (in.cellVisible.empty() || in.cellVisible.size() == nc) &&
                 colourFieldFits(in.colourSource, in.colourField, in.scalars.size());
  for (std::size_t c = 0; sizesOk && c < nc; ++c)
    sizesOk = in.offsets[c] <= in.offsets[c + 1] &&
              static_cast<std::size_t>(in.offsets[c + 1]) <= in.connectivity.size();
  if (!sizesOk)
  {
    report.error = "cell offsets, connectivity or array sizes are inconsistent";
    g.faces = std::make_unique<ExplicitFaceSet>(std::vector<Face>{});
    return g;
  }
  const std::vector<unsigned char> pointOk =
    usablePoints(in.points, in.scalars, in.cellScalars, in.pointVisible, report);

  g.cellSize.assign(nc, 0.0f);
  std::vector<Vec3> centroid(nc);
  std::vector<FaceRecord> records;
  records.reserve(nc * 5);
  const Vec3* P = in.points.data();
  for (std::size_t c = 0; c < nc; ++c)
  {
    const ShapeFaces& sf = facesOf(in.shapes[c]);
    const std::int64_t* ids = in.connectivity.data() + in.offsets[c];
    const std::int64_t n = in.offsets[c + 1] - in.offsets[c];
    if (sf.count == 0 || n != sf.points)
    {
      ++report.unsupportedCells;
      continue;
    }
    if (!usableCell(
          c, ids, static_cast<int>(n), pointOk, in.cellVisible, in.scalars, in.cellScalars, report))
      continue;
    Vec3 ctr;
    for (int k = 0; k < n; ++k)
    {
      ctr = ctr + P[ids[k]];
    }
    ctr = (1.0 / n) * ctr;
    // Volume by the divergence theorem over fan-triangulated faces; only its
    // magnitude matters (face orientation is decided geometrically below).
    double vol = 0;
    for (int f = 0; f < sf.count; ++f)
    {
      const int* lf = sf.face[f];
      const int nv = lf[3] < 0 ? 3 : 4;
      for (int t = 1; t + 1 < nv; ++t)
        vol += dot(P[ids[lf[0]]] - ctr, cross(P[ids[lf[t]]] - ctr, P[ids[lf[t + 1]]] - ctr));
    }
    const double diag = boxDiagonal(P, ids, static_cast<int>(n));
    if (!(std::abs(vol) > kDegenerateVolume * diag * diag * diag))
    {
      ++report.degenerateCells;
      continue;
    }
    centroid[c] = ctr;
    g.cellSize[c] = static_cast<float>(diag);
    for (int f = 0; f < sf.count; ++f)
    {
      FaceRecord r;
      const int* lf = sf.face[f];
      for (int k = 0; k < 4; ++k)
        r.key[k] = lf[k] < 0 ? UINT32_MAX : static_cast<std::uint32_t>(ids[lf[k]]);
      std::sort(r.key.begin(), r.key.end());
      r.cell = static_cast<std::uint32_t>(c);
      r.local = static_cast<std::uint8_t>(f);
      records.push_back(r);
    }
  }

  // Matching faces sit next to each other after sorting by their vertex set.
  std::sort(records.begin(), records.end());
  std::vector<Face> faces;
  faces.reserve(records.size() * 2);
  std::vector<Vec3> centres; // quadSplit 4: new points after the input's
  std::vector<float> centreValues;
  std::vector<Vec3> centreColours;
  for (std::size_t a = 0; a < records.size();)
  {
    std::size_t b = a + 1;
    while (b < records.size() && records[b].key == records[a].key)
      ++b;
    if (b - a > 2)
      report.nonManifoldFaces += b - a - 2;
    // Pairs become interior faces; a lone face (or a non-manifold leftover)
    // is a boundary face of its cell.
    for (std::size_t r = a; r < b; r += 2)
    {
      const FaceRecord& own = records[r];
      const std::int32_t other = (r + 1 < b) ? static_cast<std::int32_t>(records[r + 1].cell) : -1;
      const std::int64_t* ids = in.connectivity.data() + in.offsets[own.cell];
      const int* lf = facesOf(in.shapes[own.cell]).face[own.local];
      const int nv = lf[3] < 0 ? 3 : 4;
      std::uint32_t q[4];
      int first = 0;
      for (int k = 0; k < nv; ++k)
      {
        q[k] = static_cast<std::uint32_t>(ids[lf[k]]);
        if (q[k] < q[first])
          first = k;
      }
      std::uint32_t cyc[4];
      for (int k = 0; k < nv; ++k)
        cyc[k] = q[(first + k) % nv];
      // Newell normal of the polygon against the owner's centroid: the face
      // must point away from its owner (cellNeg), whatever the cell ordering.
      // Relative to the owner's centroid: on absolute coordinates the cross
      // products of points at 1e6 cancel to nothing for a cell 1e-3 wide
      // (Core/test/TestStability.cpp, DegenerateCellsKeepTheSlabExact).
      const Vec3& c0 = centroid[own.cell];
      Vec3 nrm, fc;
      for (int k = 0; k < nv; ++k)
      {
        const Vec3 p0 = P[cyc[k]] - c0;
        const Vec3 p1 = P[cyc[(k + 1) % nv]] - c0;
        nrm = nrm + cross(p0, p1);
        fc = fc + p0;
      }
      fc = (1.0 / nv) * fc;
      if (dot(nrm, fc) < 0)
        std::reverse(cyc + 1, cyc + nv);
      const std::int32_t neg = static_cast<std::int32_t>(own.cell);
      if (nv == 4 && in.quadSplit == 4)
      {
        const std::uint32_t centre = static_cast<std::uint32_t>(centres.size() + np);
        centres.push_back(0.25 * (P[cyc[0]] + P[cyc[1]] + P[cyc[2]] + P[cyc[3]]));
        if (!in.cellScalars)
          centreValues.push_back(0.25f * (in.scalars[cyc[0]] + in.scalars[cyc[1]] +
                                           in.scalars[cyc[2]] + in.scalars[cyc[3]]));
        if (!in.cellScalars && !in.colourField.empty())
        {
          const Vec3* C = in.colourField.data();
          centreColours.push_back(0.25 * (C[cyc[0]] + C[cyc[1]] + C[cyc[2]] + C[cyc[3]]));
        }
        for (int k = 0; k < 4; ++k)
          faces.push_back({ { cyc[k], cyc[(k + 1) % 4], centre }, other, neg });
        continue;
      }
      if (nv == 4 && splitOnSecondDiagonal(P[cyc[0]], P[cyc[1]], P[cyc[2]], P[cyc[3]]))
      {
        faces.push_back({ { cyc[1], cyc[2], cyc[3] }, other, neg });
        faces.push_back({ { cyc[1], cyc[3], cyc[0] }, other, neg });
        continue;
      }
      faces.push_back({ { cyc[0], cyc[1], cyc[2] }, other, neg });
      if (nv == 4)
        faces.push_back({ { cyc[0], cyc[2], cyc[3] }, other, neg });
    }
    a = b;
  }

  if (np + centres.size() >= UINT32_MAX)
  {
    report.error = "too many points after splitting quadrilaterals in four";
    g.faces = std::make_unique<ExplicitFaceSet>(std::vector<Face>{});
    return g;
  }
  g.points = std::move(in.points);
  g.points.insert(g.points.end(), centres.begin(), centres.end());
  g.scalars = std::move(in.scalars);
  g.scalars.insert(g.scalars.end(), centreValues.begin(), centreValues.end());
  g.cellScalars = in.cellScalars;
  g.colourSource = in.colourSource;
  g.colourField = std::move(in.colourField);
  g.colourField.insert(g.colourField.end(), centreColours.begin(), centreColours.end());
  g.faces = std::make_unique<ExplicitFaceSet>(std::move(faces));
  for (const Vec3& p : g.points)
    g.bounds.add(p);
  return g;
}

} // namespace slv
