#include "vtkScanlineReference.h"

#include "OracleBoxClip.h"
#include "OracleCellPresence.h"
#include "OracleLeaves.h"
#include "OraclePixelRays.h"
#include "OracleTransfer.h"
#include "OracleVec3.h"

#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkDataSet.h>
#include <vtkDataSetAttributes.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkSMPTools.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace slvref
{
namespace
{
// Vectors, rays, box clipping, the transfer function, blanking and the
// leaf order: Testing/OracleCommon.
using namespace slvoracle;

// Hits of one block closer than this (relative) are one crossing: a ray
// through a shared edge or vertex hits every triangle that contains it.
bool SameT(double a, double b)
{
  return std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b));
}

// ---------------------------------------------------------------- topology
using Face = std::vector<int>;

// Faces in cyclic order, local point numbering of VTK's linear 3D cells.
// Orientation is irrelevant here: nothing depends on face normals.
const std::vector<Face>& LocalFaces(int cellType)
{
  static const std::vector<Face> tetra = { { 0, 1, 3 }, { 1, 2, 3 }, { 2, 0, 3 }, { 0, 2, 1 } };
  static const std::vector<Face> voxel = { { 0, 2, 6, 4 }, { 1, 5, 7, 3 }, { 0, 4, 5, 1 },
    { 2, 3, 7, 6 }, { 0, 1, 3, 2 }, { 4, 6, 7, 5 } };
  static const std::vector<Face> hexahedron = { { 0, 4, 7, 3 }, { 1, 2, 6, 5 }, { 0, 1, 5, 4 },
    { 3, 7, 6, 2 }, { 0, 3, 2, 1 }, { 4, 5, 6, 7 } };
  static const std::vector<Face> wedge = { { 0, 1, 2 }, { 3, 5, 4 }, { 0, 3, 4, 1 }, { 1, 4, 5, 2 },
    { 2, 5, 3, 0 } };
  static const std::vector<Face> pyramid = { { 0, 3, 2, 1 }, { 0, 1, 4 }, { 1, 2, 4 }, { 2, 3, 4 },
    { 3, 0, 4 } };
  static const std::vector<Face> none;
  switch (cellType)
  {
    case VTK_TETRA:
      return tetra;
    case VTK_VOXEL:
      return voxel;
    case VTK_HEXAHEDRON:
      return hexahedron;
    case VTK_WEDGE:
      return wedge;
    case VTK_PYRAMID:
      return pyramid;
    default:
      return none;
  }
}

using Tri = std::array<vtkIdType, 3>;

// Calls f for each triangle of a face given as block point ids in cyclic
// order. A quad is cut on its shorter diagonal; where the two are equal to
// 1e-6 (relative, in squared length), on the one through its least corner
// in (x, y, z) order. The rule reads coordinates only, so both cells sharing
// a face, and both copies of a face a grid meets twice, cut it alike; the
// renderer follows the same rule.
template<class F>
void ForEachTriangle(const std::vector<Vec3>& points, const vtkIdType* ids, int n, F&& f)
{
  if (n == 3)
  {
    f(Tri{ ids[0], ids[1], ids[2] });
    return;
  }
  auto sq = [&](vtkIdType a, vtkIdType b)
  {
    const Vec3 &u = points[a], &v = points[b];
    const double dx = v[0] - u[0], dy = v[1] - u[1], dz = v[2] - u[2];
    return dx * dx + dy * dy + dz * dz;
  };
  const double d02 = sq(ids[0], ids[2]), d13 = sq(ids[1], ids[3]);
  int r; // the corner the cut runs from
  if (std::abs(d02 - d13) > 1e-6 * (d02 + d13))
    r = d02 < d13 ? 0 : 1;
  else
  {
    r = 0;
    for (int k = 1; k < 4; ++k)
    {
      if (points[ids[k]] < points[ids[r]]) // std::array: lexicographic
        r = k;
    }
    r &= 1;
  }
  const vtkIdType q0 = ids[r], q1 = ids[(r + 1) % 4], q2 = ids[(r + 2) % 4], q3 = ids[(r + 3) % 4];
  f(Tri{ q0, q1, q2 });
  f(Tri{ q0, q2, q3 });
}

// ------------------------------------------------------------------ blocks
struct Cell
{
  int type;
  size_t first; // into Block::cellPointIds
  int count;
  Vec3 lo, hi;
  double size;  // diagonal of the bounding box, for FinestCell priority
  double value; // cell scalar (cell data only)
};

struct Triangle
{
  Vec3 p0, e1, e2;
  double s0, s1, s2;
};

// Uniform bins over a block's bounds listing the cells whose bounding boxes
// overlap each bin; only a filter in front of the exact point-in-cell test.
class CellBins
{
public:
  void Build(const std::vector<Cell>& cells, const Vec3& lo, const Vec3& hi)
  {
    this->Lo = lo;
    const int n = std::clamp(static_cast<int>(std::cbrt(double(cells.size()))) + 1, 1, 128);
    for (int a = 0; a < 3; ++a)
    {
      this->N[a] = n;
      const double extent = hi[a] - lo[a];
      this->Step[a] = extent > 0 ? extent / n : 1.0;
    }
    this->Start.assign(size_t(n) * n * n + 1, 0);
    // Two passes (count, then fill) give a compact bin -> cells table.
    for (int pass = 0; pass < 2; ++pass)
    {
      std::vector<size_t> fill(this->Start.begin(), this->Start.end() - 1);
      for (size_t c = 0; c < cells.size(); ++c)
      {
        const auto a = this->Clamp(cells[c].lo), b = this->Clamp(cells[c].hi);
        for (int k = a[2]; k <= b[2]; ++k)
          for (int j = a[1]; j <= b[1]; ++j)
            for (int i = a[0]; i <= b[0]; ++i)
            {
              const size_t bin = this->Index(i, j, k);
              if (pass == 0)
                ++this->Start[bin + 1];
              else
                this->Items[fill[bin]++] = static_cast<int>(c);
            }
      }
      if (pass == 0)
      {
        for (size_t b = 1; b < this->Start.size(); ++b)
          this->Start[b] += this->Start[b - 1];
        this->Items.resize(this->Start.back());
      }
    }
  }

  std::pair<const int*, const int*> Candidates(const Vec3& p) const
  {
    const auto ijk = this->Clamp(p);
    const size_t bin = this->Index(ijk[0], ijk[1], ijk[2]);
    const int* items = this->Items.data();
    return { items + this->Start[bin], items + this->Start[bin + 1] };
  }

private:
  std::array<int, 3> Clamp(const Vec3& p) const
  {
    std::array<int, 3> ijk;
    for (int a = 0; a < 3; ++a)
    {
      const double f = std::floor((p[a] - this->Lo[a]) / this->Step[a]);
      ijk[a] = static_cast<int>(std::clamp(f, 0.0, double(this->N[a] - 1)));
    }
    return ijk;
  }
  size_t Index(int i, int j, int k) const
  {
    return size_t(i) + size_t(this->N[0]) * (size_t(j) + size_t(this->N[1]) * size_t(k));
  }

  Vec3 Lo{}, Step{};
  std::array<int, 3> N{};
  std::vector<size_t> Start;
  std::vector<int> Items;
};

struct Block
{
  int index = 0; // order among the non-empty leaves, for priority ties
  bool cellData = false;
  std::vector<Vec3> points;
  std::vector<double> pointValues;
  std::vector<vtkIdType> cellPointIds;
  std::vector<Cell> cells; // present (non-blanked, supported) cells only
  std::vector<Triangle> triangles;
  Vec3 lo{}, hi{};
  double tolerance = 0; // absolute slack on bounding boxes
  CellBins bins;
};

// A point makes its cells absent when hidden, IBlank==0 or not finite.
std::vector<char> UsablePoints(vtkDataSet* ds, const Block& block)
{
  vtkUnsignedCharArray* ghost = ds->GetPointGhostArray();
  vtkDataArray* iblank = ds->GetPointData()->GetArray("IBlank");
  std::vector<char> usable(block.points.size());
  for (size_t id = 0; id < usable.size(); ++id)
  {
    bool ok = IsFinite(block.points[id]);
    ok = ok && (block.cellData || std::isfinite(block.pointValues[id]));
    ok = ok && !(ghost && (ghost->GetValue(id) & vtkDataSetAttributes::HIDDENPOINT));
    ok = ok && !(iblank && iblank->GetComponent(id, 0) == 0);
    usable[id] = ok;
  }
  return usable;
}

struct FaceRecord
{
  std::array<vtkIdType, 4> key; // sorted ids, -1 padded: identifies a shared face
  std::array<vtkIdType, 4> ids; // cyclic order
  int count;
  bool operator<(const FaceRecord& o) const { return this->key < o.key; }
};

void AddCell(Block& block, int type, const vtkIdType* ids, int count, double value,
  std::vector<FaceRecord>& faces)
{
  Cell cell{ type, block.cellPointIds.size(), count, block.points[ids[0]], block.points[ids[0]], 0,
    value };
  for (int k = 0; k < count; ++k)
  {
    block.cellPointIds.push_back(ids[k]);
    for (int a = 0; a < 3; ++a)
    {
      cell.lo[a] = std::min(cell.lo[a], block.points[ids[k]][a]);
      cell.hi[a] = std::max(cell.hi[a], block.points[ids[k]][a]);
    }
  }
  cell.size = Norm(Sub(cell.hi, cell.lo));
  block.cells.push_back(cell);
  for (const Face& local : LocalFaces(type))
  {
    FaceRecord f{ { -1, -1, -1, -1 }, { -1, -1, -1, -1 }, static_cast<int>(local.size()) };
    for (int k = 0; k < f.count; ++k)
      f.key[k] = f.ids[k] = ids[local[k]];
    std::sort(f.key.begin(), f.key.end());
    faces.push_back(f);
  }
}

// Every distinct face of the present cells, triangulated once.
void BuildTriangles(Block& block, std::vector<FaceRecord>& faces)
{
  std::stable_sort(faces.begin(), faces.end());
  auto same = [](const FaceRecord& a, const FaceRecord& b) { return a.key == b.key; };
  faces.erase(std::unique(faces.begin(), faces.end(), same), faces.end());
  for (const FaceRecord& f : faces)
  {
    ForEachTriangle(block.points, f.ids.data(), f.count,
      [&](const Tri& t)
      {
        const Vec3& p0 = block.points[t[0]];
        Triangle tri{ p0, Sub(block.points[t[1]], p0), Sub(block.points[t[2]], p0), 0, 0, 0 };
        if (!block.cellData)
        {
          tri.s0 = block.pointValues[t[0]];
          tri.s1 = block.pointValues[t[1]];
          tri.s2 = block.pointValues[t[2]];
        }
        block.triangles.push_back(tri);
      });
  }
}

// False when the block has nothing to render (no array, no present cells).
bool BuildBlock(vtkDataSet* ds, const Options& opt, Block& block)
{
  vtkDataArray* scalars =
    FindScalars(opt.cellData ? static_cast<vtkDataSetAttributes*>(ds->GetCellData())
                             : static_cast<vtkDataSetAttributes*>(ds->GetPointData()),
      opt.arrayName);
  if (!scalars)
    return false;
  block.cellData = opt.cellData;
  const vtkIdType numPoints = ds->GetNumberOfPoints();
  block.points.resize(numPoints);
  for (vtkIdType id = 0; id < numPoints; ++id)
  {
    double p[3];
    ds->GetPoint(id, p);
    block.points[id] = ToVec(p);
    if (!opt.cellData)
      block.pointValues.push_back(scalars->GetComponent(id, 0));
  }
  const std::vector<char> usable = UsablePoints(ds, block);

  std::vector<FaceRecord> faces;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < ds->GetNumberOfCells(); ++c)
  {
    const int type = ds->GetCellType(c);
    if (LocalFaces(type).empty() || IsCellHidden(ds, c))
      continue;
    const double value = opt.cellData ? scalars->GetComponent(c, 0) : 0.0;
    if (!std::isfinite(value))
      continue;
    ds->GetCellPoints(c, ids);
    const vtkIdType* p = ids->GetPointer(0);
    const int count = static_cast<int>(ids->GetNumberOfIds());
    if (std::all_of(p, p + count, [&](vtkIdType id) { return usable[id]; }))
      AddCell(block, type, p, count, value, faces);
  }
  if (block.cells.empty())
    return false;
  BuildTriangles(block, faces);

  block.lo = block.cells[0].lo;
  block.hi = block.cells[0].hi;
  for (const Cell& cell : block.cells)
    for (int a = 0; a < 3; ++a)
    {
      block.lo[a] = std::min(block.lo[a], cell.lo[a]);
      block.hi[a] = std::max(block.hi[a], cell.hi[a]);
    }
  block.tolerance = 1e-9 * std::max(Norm(Sub(block.hi, block.lo)), 1e-300);
  block.bins.Build(block.cells, block.lo, block.hi);
  return true;
}

std::vector<Block> LoadBlocks(vtkDataObject* input, const Options& opt)
{
  std::vector<Block> blocks;
  auto add = [&](vtkDataObject* object)
  {
    auto* ds = vtkDataSet::SafeDownCast(object);
    if (!ds || ds->GetNumberOfCells() == 0 || ds->GetNumberOfPoints() == 0)
      return;
    Block block;
    block.index = static_cast<int>(blocks.size());
    if (BuildBlock(ds, opt, block))
      blocks.push_back(std::move(block));
  };
  for (vtkDataObject* leaf : Leaves(input))
    add(leaf);
  return blocks;
}

// ------------------------------------------------------------ point in cell
// Barycentric test of p in tetrahedron (a,b,c,d), with a small tolerance so
// that points on a shared face belong to both neighbours.
bool InTetrahedron(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  const Vec3 e1 = Sub(b, a), e2 = Sub(c, a), e3 = Sub(d, a), r = Sub(p, a);
  const double det = Dot(e1, Cross(e2, e3));
  if (std::abs(det) <= 1e-14 * Norm(e1) * Norm(e2) * Norm(e3))
    return false;
  const double u = Dot(r, Cross(e2, e3)) / det;
  const double v = Dot(e1, Cross(r, e3)) / det;
  const double w = Dot(e1, Cross(e2, r)) / det;
  const double tol = 1e-10;
  return u >= -tol && v >= -tol && w >= -tol && u + v + w <= 1 + tol;
}

// The cell is the union of the tetrahedra joining its centroid to its face
// triangles: exactly the region bounded by the triangulated faces (for
// star-shaped cells), with no dependence on orientation.
bool CellContains(const Block& block, const Cell& cell, const Vec3& p)
{
  for (int a = 0; a < 3; ++a)
    if (p[a] < cell.lo[a] - block.tolerance || p[a] > cell.hi[a] + block.tolerance)
      return false;
  const vtkIdType* ids = block.cellPointIds.data() + cell.first;
  Vec3 centroid{ 0, 0, 0 };
  for (int k = 0; k < cell.count; ++k)
    centroid = Add(centroid, block.points[ids[k]]);
  centroid = Scale(centroid, 1.0 / cell.count);
  bool inside = false;
  for (const Face& local : LocalFaces(cell.type))
  {
    std::array<vtkIdType, 4> face;
    for (size_t k = 0; k < local.size(); ++k)
      face[k] = ids[local[k]];
    ForEachTriangle(block.points, face.data(), static_cast<int>(local.size()),
      [&](const Tri& t)
      {
        inside = inside || InTetrahedron(p, centroid, block.points[t[0]], block.points[t[1]],
                             block.points[t[2]]);
      });
    if (inside)
      return true;
  }
  return false;
}

// Index of the lowest-id present cell containing p, or -1.
int FindCell(const Block& block, const Vec3& p)
{
  for (int a = 0; a < 3; ++a)
    if (p[a] < block.lo[a] - block.tolerance || p[a] > block.hi[a] + block.tolerance)
      return -1;
  const auto range = block.bins.Candidates(p);
  for (const int* c = range.first; c != range.second; ++c)
    if (CellContains(block, block.cells[*c], p))
      return *c; // bins list cells in increasing id order
  return -1;
}

// ------------------------------------------------------------------ rays
struct Hit
{
  double t, s;
};

bool RayMissesBox(const Ray& ray, const Vec3& lo, const Vec3& hi, double tol)
{
  double tNear = 0, tFar = HUGE_VAL;
  for (int a = 0; a < 3; ++a)
  {
    const double l = lo[a] - tol, h = hi[a] + tol;
    if (ray.dir[a] == 0)
    {
      if (ray.origin[a] < l || ray.origin[a] > h)
        return true;
      continue;
    }
    double t0 = (l - ray.origin[a]) / ray.dir[a], t1 = (h - ray.origin[a]) / ray.dir[a];
    if (t0 > t1)
      std::swap(t0, t1);
    tNear = std::max(tNear, t0);
    tFar = std::min(tFar, t1);
  }
  return tNear > tFar;
}

// Moller-Trumbore, t >= 0; rays in the triangle's plane miss. The edges get a
// little slack so that a ray through a shared edge cannot slip between its two
// triangles by rounding; the resulting double hit is merged (SameT) or leaves
// a negligible sliver segment.
bool Intersect(const Ray& ray, const Triangle& tri, Hit& hit)
{
  const double slack = 1e-12;
  const Vec3 pvec = Cross(ray.dir, tri.e2);
  const double det = Dot(tri.e1, pvec);
  if (std::abs(det) <= 1e-13 * Norm(tri.e1) * Norm(tri.e2))
    return false;
  const Vec3 tvec = Sub(ray.origin, tri.p0);
  const double u = Dot(tvec, pvec) / det;
  if (u < -slack || u > 1 + slack)
    return false;
  const Vec3 qvec = Cross(tvec, tri.e1);
  const double v = Dot(ray.dir, qvec) / det;
  if (v < -slack || u + v > 1 + slack)
    return false;
  hit.t = Dot(tri.e2, qvec) / det;
  hit.s = (1 - u - v) * tri.s0 + u * tri.s1 + v * tri.s2;
  return hit.t >= 0;
}

// All crossings of the ray with the block's faces, sorted, merged per SameT.
std::vector<Hit> BlockHits(const Block& block, const Ray& ray)
{
  std::vector<Hit> hits;
  if (RayMissesBox(ray, block.lo, block.hi, block.tolerance))
    return hits;
  Hit hit{};
  for (const Triangle& tri : block.triangles)
    if (Intersect(ray, tri, hit))
      hits.push_back(hit);
  std::stable_sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) { return a.t < b.t; });
  auto same = [](const Hit& a, const Hit& b) { return SameT(a.t, b.t); };
  hits.erase(std::unique(hits.begin(), hits.end(), same), hits.end());
  return hits;
}

// The block's own field, linear in t between its hits bracketing tMid.
bool BlockValue(const std::vector<Hit>& hits, double tMid, double t0, double t1, double& mean)
{
  auto hi = std::upper_bound(
    hits.begin(), hits.end(), tMid, [](double t, const Hit& h) { return t < h.t; });
  if (hi == hits.begin() || hi == hits.end())
    return false;
  const Hit& a = *(hi - 1);
  const Hit& b = *hi;
  auto at = [&](double t) { return a.s + (b.s - a.s) * (t - a.t) / (b.t - a.t); };
  mean = 0.5 * (at(t0) + at(t1));
  return true;
}

// ------------------------------------------------------------ integration
struct Cover
{
  int block;
  double value; // homogeneous value on the segment
  double cellSize;
};

// Extinction and colour of one segment from the blocks covering it.
void Combine(const std::vector<Cover>& covers, const Transfer& tf, const Options& opt,
  double& sigma, Vec3& color)
{
  if (opt.overlap == Overlap::Sum)
  {
    sigma = 0;
    Vec3 weighted{ 0, 0, 0 };
    for (const Cover& c : covers)
    {
      double sb;
      Vec3 cb;
      tf.Evaluate(c.value, sb, cb);
      sigma += sb;
      weighted = Add(weighted, Scale(cb, sb));
    }
    color = sigma > 0 ? Scale(weighted, 1.0 / sigma) : Vec3{ 0, 0, 0 };
    return;
  }
  double s = 0;
  if (opt.overlap == Overlap::Average)
  {
    for (const Cover& c : covers)
      s += c.value / covers.size();
  }
  else
  {
    auto before = [&](const Cover& a, const Cover& b)
    {
      // Sizes equal to rounding are a tie, so equal meshes fall back to block order.
      const double larger = std::max(a.cellSize, b.cellSize);
      const bool tie = std::abs(a.cellSize - b.cellSize) <= 1e-12 * larger;
      if (opt.priority == PriorityRule::FinestCell && !tie)
        return a.cellSize < b.cellSize;
      return a.block < b.block;
    };
    s = std::min_element(covers.begin(), covers.end(), before)->value;
  }
  tf.Evaluate(s, sigma, color);
}

// Sorted distinct t of all blocks' hits: the segment boundaries.
std::vector<double> SegmentBounds(const std::vector<std::vector<Hit>>& hits)
{
  std::vector<double> ts;
  for (const auto& blockHits : hits)
    for (const Hit& h : blockHits)
      ts.push_back(h.t);
  std::sort(ts.begin(), ts.end());
  ts.erase(std::unique(ts.begin(), ts.end(), SameT), ts.end());
  return ts;
}

void IntegrateRay(const std::vector<Block>& blocks, const Ray& ray, double tMin, double tMax,
  const Transfer& tf, const Options& opt, double* rgba)
{
  std::vector<std::vector<Hit>> hits;
  for (const Block& block : blocks)
    hits.push_back(BlockHits(block, ray));
  const std::vector<double> ts = SegmentBounds(hits);

  double A = 0;
  Vec3 C{ 0, 0, 0 };
  std::vector<Cover> covers;
  for (size_t k = 0; k + 1 < ts.size() && ts[k] < tMax; ++k)
  {
    // Coverage is constant between consecutive hits: test the midpoint of the
    // whole segment even when the depth limit cuts it.
    if (ts[k + 1] <= tMin)
      continue;
    const double t0 = std::max(ts[k], tMin), t1 = std::min(ts[k + 1], tMax);
    const double tMid = 0.5 * (ts[k] + ts[k + 1]);
    const Vec3 mid = ray.At(tMid);
    covers.clear();
    for (size_t b = 0; b < blocks.size(); ++b)
    {
      const int cell = FindCell(blocks[b], mid);
      double value;
      if (cell < 0 || !BlockValue(hits[b], tMid, t0, t1, value))
        continue;
      const Cell& c = blocks[b].cells[cell];
      covers.push_back({ blocks[b].index, blocks[b].cellData ? c.value : value, c.size });
    }
    if (covers.empty())
      continue;
    double sigma;
    Vec3 color;
    Combine(covers, tf, opt, sigma, color);
    const double a = 1.0 - std::exp(-sigma * (t1 - t0));
    C = Add(C, Scale(color, (1 - A) * a));
    A += (1 - A) * a;
    if (opt.earlyTermination < 1 && A >= opt.earlyTermination)
      break;
  }
  rgba[0] = C[0];
  rgba[1] = C[1];
  rgba[2] = C[2];
  rgba[3] = A;
}
} // namespace

std::vector<double> Render(vtkDataObject* input, vtkVolumeProperty* prop, vtkCamera* cam, int width,
  int height, const Options& opt)
{
  if (width <= 0 || height <= 0)
    return {};
  std::vector<double> image(size_t(width) * height * 4, 0.0);
  if (!input || !prop || !cam)
    return image;
  const std::vector<Block> blocks = LoadBlocks(input, opt);
  if (blocks.empty())
    return image;
  const PixelRays rays(cam, width, height);
  const Transfer tf(prop);
  const std::vector<double>* limits = opt.viewDepthLimit;
  const bool useLimits = limits && limits->size() == size_t(width) * height;

  // Rows are independent; the result does not depend on the thread count.
  vtkSMPTools::For(0, height,
    [&](vtkIdType rowBegin, vtkIdType rowEnd)
    {
      for (vtkIdType j = rowBegin; j < rowEnd; ++j)
        for (int i = 0; i < width; ++i)
        {
          const size_t pixel = size_t(j) * width + i;
          const Ray ray = rays.Through(i, static_cast<int>(j));
          double tMin = -HUGE_VAL, tMax = HUGE_VAL;
          if (useLimits && std::isfinite((*limits)[pixel]))
            tMax = (*limits)[pixel] / ray.depthPerT;
          if (opt.clipBox && !ClipToBox(ray, opt.clipBox, tMin, tMax))
            continue;
          IntegrateRay(blocks, ray, tMin, tMax, tf, opt, &image[4 * pixel]);
        }
    });
  return image;
}
} // namespace slvref
