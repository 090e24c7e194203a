#include "vtkScanlineGroundTruth.h"

#include "OracleBoxClip.h"
#include "OracleCellPresence.h"
#include "OracleLeaves.h"
#include "OraclePixelRays.h"
#include "OracleTransfer.h"
#include "OracleVec3.h"

#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkCellTypes.h>
#include <vtkDataArray.h>
#include <vtkDataSet.h>
#include <vtkDataSetAttributes.h>
#include <vtkGenericCell.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPlane.h>
#include <vtkPlaneCollection.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>
#include <vtkStaticCellLocator.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <utility>

namespace slvgt
{
namespace
{
// Vectors, rays, box clipping, the transfer function, blanking and the
// leaf order: Testing/OracleCommon.
using namespace slvoracle;

// A point within this distance (parametric units) of a cell's parametric
// domain is in the cell, so points on a shared face belong to both cells.
const double kParametricTolerance = 1e-12;

// ------------------------------------------------------------------ blocks
// One block reduced to its present cells: an unstructured grid of them over
// the points they use (renumbered), with a cell locator and per-cell data.
struct Block
{
  int index = 0; // order among the blocks that have something to render
  bool cellData = false;
  vtkSmartPointer<vtkUnstructuredGrid> grid;
  vtkSmartPointer<vtkStaticCellLocator> locator;
  std::vector<double> pointValues; // per grid point (point data)
  std::vector<double> cellValues;  // per grid cell (cell data)
  std::vector<double> cellSize;    // bounding-box diagonal, for FinestCell priority
  std::vector<std::array<double, 6>> cellBounds;
  Vec3 lo{}, hi{};
  double tolerance = 0; // absolute slack on bounding boxes
};

vtkDataArray* RequestedArray(vtkDataSet* ds, const Options& opt)
{
  vtkDataSetAttributes* attributes = opt.cellData
                                       ? static_cast<vtkDataSetAttributes*>(ds->GetCellData())
                                       : static_cast<vtkDataSetAttributes*>(ds->GetPointData());
  return FindScalars(attributes, opt.arrayName);
}

// A point makes its cells absent when hidden, IBlank <= 0, or not finite
// (coordinates, or the point scalar with point data).
std::vector<char> UsablePoints(vtkDataSet* ds, vtkDataArray* scalars, bool cellData)
{
  vtkUnsignedCharArray* ghost = ds->GetPointGhostArray();
  vtkDataArray* iblank = ds->GetPointData()->GetArray("IBlank");
  std::vector<char> usable(ds->GetNumberOfPoints());
  for (vtkIdType id = 0; id < ds->GetNumberOfPoints(); ++id)
  {
    double p[3];
    ds->GetPoint(id, p);
    bool ok = IsFinite(ToVec(p));
    ok = ok && (cellData || std::isfinite(scalars->GetComponent(id, 0)));
    ok = ok && !(ghost && (ghost->GetValue(id) & vtkDataSetAttributes::HIDDENPOINT));
    ok = ok && !(iblank && !(iblank->GetComponent(id, 0) > 0));
    usable[id] = ok;
  }
  return usable;
}

// Grid point id of a block point, added to the grid on first use.
vtkIdType GridPoint(vtkDataSet* ds, vtkDataArray* scalars, vtkIdType id,
  std::vector<vtkIdType>& toGrid, vtkPoints* points, Block& block)
{
  if (toGrid[id] < 0)
  {
    toGrid[id] = points->InsertNextPoint(ds->GetPoint(id));
    if (!block.cellData)
      block.pointValues.push_back(scalars->GetComponent(id, 0));
  }
  return toGrid[id];
}

// The cell's connectivity in grid point ids: its point ids, or for a
// polyhedron its face stream (nfaces, n0, ids..., n1, ids..., ...).
void GridConnectivity(vtkDataSet* ds, vtkDataArray* scalars, vtkIdType c,
  std::vector<vtkIdType>& toGrid, vtkPoints* points, Block& block, vtkIdList* out)
{
  auto* ug = vtkUnstructuredGrid::SafeDownCast(ds);
  if (ug && ds->GetCellType(c) == VTK_POLYHEDRON)
  {
    ug->GetFaceStream(c, out);
    vtkIdType k = 1;
    for (vtkIdType f = 0; f < out->GetId(0); ++f)
    {
      const vtkIdType n = out->GetId(k++);
      for (vtkIdType e = 0; e < n; ++e, ++k)
        out->SetId(k, GridPoint(ds, scalars, out->GetId(k), toGrid, points, block));
    }
    return;
  }
  ds->GetCellPoints(c, out);
  for (vtkIdType k = 0; k < out->GetNumberOfIds(); ++k)
    out->SetId(k, GridPoint(ds, scalars, out->GetId(k), toGrid, points, block));
}

bool IsCellPresent(vtkDataSet* ds, vtkDataArray* scalars, vtkIdType c, bool cellData,
  const std::vector<char>& usable, vtkIdList* ids)
{
  if (vtkCellTypes::GetDimension(static_cast<unsigned char>(ds->GetCellType(c))) != 3 ||
      IsCellHidden(ds, c))
    return false;
  if (cellData && !std::isfinite(scalars->GetComponent(c, 0)))
    return false;
  ds->GetCellPoints(c, ids);
  for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    if (!usable[ids->GetId(k)])
      return false;
  return true;
}

// Copies the present cells of ds into block.grid.
void CopyPresentCells(vtkDataSet* ds, vtkDataArray* scalars, Block& block)
{
  const std::vector<char> usable = UsablePoints(ds, scalars, block.cellData);
  std::vector<vtkIdType> toGrid(ds->GetNumberOfPoints(), -1);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  block.grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  block.grid->Allocate();
  vtkNew<vtkIdList> ids, connectivity;
  for (vtkIdType c = 0; c < ds->GetNumberOfCells(); ++c)
  {
    if (!IsCellPresent(ds, scalars, c, block.cellData, usable, ids))
      continue;
    GridConnectivity(ds, scalars, c, toGrid, points, block, connectivity);
    block.grid->InsertNextCell(ds->GetCellType(c), connectivity);
    if (block.cellData)
      block.cellValues.push_back(scalars->GetComponent(c, 0));
  }
  block.grid->SetPoints(points);
}

void ComputeCellGeometry(Block& block)
{
  const vtkIdType numCells = block.grid->GetNumberOfCells();
  block.cellBounds.resize(numCells);
  block.cellSize.resize(numCells);
  for (vtkIdType c = 0; c < numCells; ++c)
  {
    std::array<double, 6>& b = block.cellBounds[c];
    block.grid->GetCellBounds(c, b.data());
    block.cellSize[c] = Norm({ b[1] - b[0], b[3] - b[2], b[5] - b[4] });
  }
  double b[6];
  block.grid->GetBounds(b);
  block.lo = { b[0], b[2], b[4] };
  block.hi = { b[1], b[3], b[5] };
  block.tolerance = 1e-9 * std::max(Norm(Sub(block.hi, block.lo)), 1e-300);
}

// False when the block has nothing to render (no array, no present cells).
bool BuildBlock(vtkDataSet* ds, const Options& opt, Block& block)
{
  vtkDataArray* scalars = RequestedArray(ds, opt);
  if (!scalars)
    return false;
  block.cellData = opt.cellData;
  CopyPresentCells(ds, scalars, block);
  if (block.grid->GetNumberOfCells() == 0)
    return false;
  ComputeCellGeometry(block);
  block.locator = vtkSmartPointer<vtkStaticCellLocator>::New();
  block.locator->SetDataSet(block.grid);
  block.locator->BuildLocator();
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

// Union of the blocks' bounds; false when there are no blocks.
bool SceneBounds(const std::vector<Block>& blocks, Vec3& lo, Vec3& hi)
{
  if (blocks.empty())
    return false;
  lo = blocks[0].lo;
  hi = blocks[0].hi;
  for (const Block& b : blocks)
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], b.lo[a]);
      hi[a] = std::max(hi[a], b.hi[a]);
    }
  return true;
}

double DefaultStepOf(const std::vector<Block>& blocks)
{
  Vec3 lo, hi;
  return SceneBounds(blocks, lo, hi) ? Norm(Sub(hi, lo)) / 200.0 : 0.0;
}

// ------------------------------------------------------------ point in cell
// Per-thread buffers for the cell search.
struct Scratch
{
  vtkNew<vtkGenericCell> cell;
  vtkNew<vtkIdList> candidates;
  std::vector<double> weights, derivs;
  explicit Scratch(int maxCellSize)
    : weights(std::max(maxCellSize, 8))
    , derivs(3 * weights.size())
  {
  }
};

// The parametric domain of a cell type. Cells of other types (polyhedra,
// convex point sets, prisms, quadratic pyramids) are left to their own
// EvaluatePosition, which decides containment (with VTK's tolerance) and
// gives the weights.
enum class Domain
{
  Cube,
  Tetrahedron,
  Wedge,
  Other
};

Domain DomainOf(int type)
{
  switch (type)
  {
    case VTK_VOXEL:
    case VTK_HEXAHEDRON:
    case VTK_PYRAMID: // the unit cube with its top face collapsed to the apex
    case VTK_QUADRATIC_HEXAHEDRON:
    case VTK_TRIQUADRATIC_HEXAHEDRON:
    case VTK_BIQUADRATIC_QUADRATIC_HEXAHEDRON:
    case VTK_LAGRANGE_HEXAHEDRON:
    case VTK_BEZIER_HEXAHEDRON:
      return Domain::Cube;
    case VTK_TETRA:
    case VTK_QUADRATIC_TETRA:
    case VTK_LAGRANGE_TETRAHEDRON:
    case VTK_BEZIER_TETRAHEDRON:
      return Domain::Tetrahedron;
    case VTK_WEDGE:
    case VTK_QUADRATIC_WEDGE:
    case VTK_QUADRATIC_LINEAR_WEDGE:
    case VTK_BIQUADRATIC_QUADRATIC_WEDGE:
    case VTK_LAGRANGE_WEDGE:
    case VTK_BEZIER_WEDGE:
      return Domain::Wedge;
    default:
      return Domain::Other;
  }
}

// How far pcoords p lie outside the domain (0 inside), in parametric units.
// (vtkCell::GetParametricDistance is not used: VTK 9.2's vtkTetra returns 0
// for points outside its simplex.)
double DistanceOutside(Domain domain, const double p[3])
{
  const double r = p[0], s = p[1], t = p[2];
  switch (domain)
  {
    case Domain::Tetrahedron:
      return std::max({ 0.0, -r, -s, -t, r + s + t - 1 });
    case Domain::Wedge:
      return std::max({ 0.0, -r, -s, r + s - 1, -t, t - 1 });
    default:
      return std::max({ 0.0, -r, r - 1, -s, s - 1, -t, t - 1 });
  }
}

// Newton's method on x(p) = sum_i w_i(p) X_i, from EvaluatePosition's pcoords:
// VTK stops its iteration for hexahedra, wedges and pyramids once the update
// is below about 1e-3, far from double precision. Ends at an update below
// 1e-15, a singular Jacobian or after 8 steps.
void RefineParametric(vtkGenericCell* cell, const Vec3& x, double p[3], Scratch& s)
{
  const int n = static_cast<int>(cell->GetNumberOfPoints());
  vtkPoints* points = cell->GetPoints();
  for (int iteration = 0; iteration < 8; ++iteration)
  {
    cell->InterpolateFunctions(p, s.weights.data());
    cell->InterpolateDerivs(p, s.derivs.data());
    Vec3 residual = x;
    std::array<Vec3, 3> column{}; // dx/dr, dx/ds, dx/dt
    for (int i = 0; i < n; ++i)
    {
      const Vec3 X = ToVec(points->GetPoint(i));
      residual = Sub(residual, Scale(X, s.weights[i]));
      for (int b = 0; b < 3; ++b)
        column[b] = Add(column[b], Scale(X, s.derivs[b * n + i]));
    }
    const double det = Dot(column[0], Cross(column[1], column[2]));
    if (!(std::abs(det) > 0))
      return;
    const Vec3 dp = { Dot(residual, Cross(column[1], column[2])) / det,
      Dot(column[0], Cross(residual, column[2])) / det,
      Dot(column[0], Cross(column[1], residual)) / det };
    if (!IsFinite(dp))
      return;
    for (int a = 0; a < 3; ++a)
      p[a] += dp[a];
    if (std::max({ std::abs(dp[0]), std::abs(dp[1]), std::abs(dp[2]) }) < 1e-15)
      return;
  }
}

// True when cell c of the block contains x; then s.weights holds the
// interpolation weights at x.
bool CellContains(const Block& block, vtkIdType c, const Vec3& x, Scratch& s)
{
  const std::array<double, 6>& b = block.cellBounds[c];
  for (int a = 0; a < 3; ++a)
    if (x[a] < b[2 * a] - block.tolerance || x[a] > b[2 * a + 1] + block.tolerance)
      return false;
  block.grid->GetCell(c, s.cell);
  double position[3] = { x[0], x[1], x[2] }, pcoords[3], dist2;
  int subId = 0;
  const int status =
    s.cell->EvaluatePosition(position, nullptr, subId, pcoords, dist2, s.weights.data());
  const Domain domain = DomainOf(s.cell->GetCellType());
  if (domain == Domain::Other)
    return status == 1;
  if (status < 0)
    return false;
  RefineParametric(s.cell, x, pcoords, s);
  if (!(DistanceOutside(domain, pcoords) <= kParametricTolerance))
    return false;
  s.cell->InterpolateFunctions(pcoords, s.weights.data());
  return true;
}

// The block's lowest-id cell containing x, or -1 (s.weights as above).
vtkIdType FindCell(const Block& block, const Vec3& x, Scratch& s)
{
  for (int a = 0; a < 3; ++a)
    if (x[a] < block.lo[a] - block.tolerance || x[a] > block.hi[a] + block.tolerance)
      return -1;
  double bbox[6] = { x[0], x[0], x[1], x[1], x[2], x[2] };
  block.locator->FindCellsWithinBounds(bbox, s.candidates);
  vtkIdType* first = s.candidates->GetPointer(0);
  vtkIdType* last = first + s.candidates->GetNumberOfIds();
  std::sort(first, last);
  for (const vtkIdType* c = first; c != last; ++c)
    if (CellContains(block, *c, x, s))
      return *c;
  return -1;
}

// The block's scalar at x in cell c (weights from FindCell).
double Interpolate(const Block& block, vtkIdType c, const Scratch& s)
{
  if (block.cellData)
    return block.cellValues[c];
  vtkIdList* ids = s.cell->GetPointIds();
  double value = 0;
  for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    value += s.weights[k] * block.pointValues[ids->GetId(k)];
  return value;
}

// ------------------------------------------------------------ overlap
// One block covering a sample point.
struct Cover
{
  int block;
  vtkIdType cell;
  double value;
  double cellSize;
};

// The cover whose value the Priority policy takes.
const Cover& PriorityWinner(const std::vector<Cover>& covers, PriorityRule rule)
{
  auto before = [&](const Cover& a, const Cover& b)
  {
    // Sizes equal to rounding are a tie, so equal meshes fall back to block order.
    const double larger = std::max(a.cellSize, b.cellSize);
    const bool tie = std::abs(a.cellSize - b.cellSize) <= 1e-12 * larger;
    if (rule == PriorityRule::FinestCell && !tie)
      return a.cellSize < b.cellSize;
    return a.block < b.block;
  };
  return *std::min_element(covers.begin(), covers.end(), before);
}

// Extinction and colour at a sample from the blocks covering it.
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
    s = PriorityWinner(covers, opt.priority).value;
  }
  tf.Evaluate(s, sigma, color);
}

// Whether the integrand can jump between two samples: a different set of
// covering blocks, with cell data a different cell, or under FinestCell
// priority a different winner. (Cell faces with point data are only kinks.)
bool SameCoverage(const std::vector<Cover>& a, const std::vector<Cover>& b, const Options& opt)
{
  if (a.size() != b.size())
    return false;
  for (size_t k = 0; k < a.size(); ++k)
    if (a[k].block != b[k].block || (opt.cellData && a[k].cell != b[k].cell))
      return false;
  if (opt.overlap == Overlap::Priority && !a.empty())
    return PriorityWinner(a, opt.priority).block == PriorityWinner(b, opt.priority).block;
  return true;
}

// ------------------------------------------------------------ integration
// Integrates single rays; one per thread.
class RayIntegrator
{
public:
  RayIntegrator(const std::vector<Block>& blocks, const Transfer& tf, const Options& opt,
    double bisectionTolerance, int maxCellSize)
    : Blocks(blocks)
    , Tf(tf)
    , Opt(opt)
    , BisectionTolerance(bisectionTolerance)
    , S(maxCellSize)
  {
  }

  // Composites [t0, t1] of the ray in ceil((t1 - t0) / step) equal steps.
  void Integrate(const Ray& ray, double t0, double t1, double step, double* rgba)
  {
    this->A = 0;
    this->C = { 0, 0, 0 };
    const double steps = std::clamp(std::ceil((t1 - t0) / step), 1.0, 1e9);
    const int n = static_cast<int>(steps);
    const double dt = (t1 - t0) / n;
    if (this->Opt.splitAtDiscontinuities)
      this->SplitSteps(ray, t0, t1, n, dt);
    else
      this->PlainSteps(ray, t0, n, dt);
    rgba[0] = this->C[0];
    rgba[1] = this->C[1];
    rgba[2] = this->C[2];
    rgba[3] = this->A;
  }

private:
  struct Probe
  {
    double t;
    std::vector<Cover> covers;
  };

  Probe Sample(const Ray& ray, double t)
  {
    Probe probe{ t, {} };
    const Vec3 x = ray.At(t);
    for (const Block& block : this->Blocks)
    {
      const vtkIdType c = FindCell(block, x, this->S);
      if (c >= 0)
        probe.covers.push_back(
          { block.index, c, Interpolate(block, c, this->S), block.cellSize[c] });
    }
    return probe;
  }

  // Adds one step of length dt with the sample's covers; true once the ray
  // reached the early-termination opacity.
  bool Accumulate(const std::vector<Cover>& covers, double dt)
  {
    if (!covers.empty() && dt > 0)
    {
      double sigma;
      Vec3 color;
      Combine(covers, this->Tf, this->Opt, sigma, color);
      const double a = 1.0 - std::exp(-sigma * dt);
      this->C = Add(this->C, Scale(color, (1 - this->A) * a));
      this->A += (1 - this->A) * a;
    }
    return this->Opt.earlyTermination < 1 && this->A >= this->Opt.earlyTermination;
  }

  void PlainSteps(const Ray& ray, double t0, int n, double dt)
  {
    for (int k = 0; k < n; ++k)
      if (this->Accumulate(this->Sample(ray, t0 + (k + 0.5) * dt).covers, dt))
        return;
  }

  // Appends to `changes` the parameters where the coverage changes between
  // the samples `from` and `to`, each located by bisection.
  void FindChanges(const Ray& ray, const Probe& from, const Probe& to, std::deque<double>& changes)
  {
    if (SameCoverage(from.covers, to.covers, this->Opt))
      return;
    Probe lo = from;
    for (int count = 0; count < 64 && !SameCoverage(lo.covers, to.covers, this->Opt); ++count)
    {
      Probe hi = to;
      while (hi.t - lo.t > this->BisectionTolerance)
      {
        Probe mid = this->Sample(ray, 0.5 * (lo.t + hi.t));
        if (mid.t <= lo.t || mid.t >= hi.t)
          break;
        if (SameCoverage(mid.covers, lo.covers, this->Opt))
          lo = std::move(mid);
        else
          hi = std::move(mid);
      }
      changes.push_back(0.5 * (lo.t + hi.t));
      lo = std::move(hi);
    }
  }

  // Step [a, b] cut at the given changes, each part sampled at its midpoint.
  bool AccumulateSplit(const Ray& ray, double a, double b, const std::vector<double>& cuts)
  {
    double start = a;
    for (size_t k = 0; k <= cuts.size(); ++k)
    {
      const double end = k < cuts.size() ? cuts[k] : b;
      if (end > start &&
          this->Accumulate(this->Sample(ray, 0.5 * (start + end)).covers, end - start))
        return true;
      start = std::max(start, end);
    }
    return false;
  }

  // Midpoint steps, each split where the coverage changes. The coverage is
  // probed at t0, at every midpoint and at t1; between two probes that
  // disagree the changes are located by bisection.
  void SplitSteps(const Ray& ray, double t0, double t1, int n, double dt)
  {
    std::deque<double> changes;
    Probe current = this->Sample(ray, t0 + 0.5 * dt);
    this->FindChanges(ray, this->Sample(ray, t0), current, changes);
    std::vector<double> cuts;
    for (int k = 0; k < n; ++k)
    {
      const double a = t0 + k * dt, b = k + 1 == n ? t1 : t0 + (k + 1) * dt;
      Probe next = this->Sample(ray, k + 1 < n ? t0 + (k + 1.5) * dt : t1);
      this->FindChanges(ray, current, next, changes);
      cuts.clear();
      while (!changes.empty() && changes.front() < b)
      {
        cuts.push_back(changes.front());
        changes.pop_front();
      }
      const bool done = cuts.empty() ? this->Accumulate(current.covers, b - a)
                                     : this->AccumulateSplit(ray, a, b, cuts);
      if (done)
        return;
      current = std::move(next);
    }
  }

  const std::vector<Block>& Blocks;
  const Transfer& Tf;
  const Options& Opt;
  double BisectionTolerance;
  Scratch S;
  double A = 0;
  Vec3 C{ 0, 0, 0 };
};

int MaxCellSize(const std::vector<Block>& blocks)
{
  int size = 0;
  for (const Block& b : blocks)
    size = std::max(size, b.grid->GetMaxCellSize());
  return size;
}

// The ray's parameter range to integrate: inside the scene bounds, the clip
// box and the depth limit, beyond the near clipping plane at view depth
// nearDepth (VTK's convention: the camera may be inside the volume). False
// when empty.
bool RayExtent(const Ray& ray, const Vec3& lo, const Vec3& hi, const Options& opt, double nearDepth,
  double depthLimit, double& t0, double& t1)
{
  const double bounds[6] = { lo[0], hi[0], lo[1], hi[1], lo[2], hi[2] };
  t0 = std::max(0.0, nearDepth / ray.depthPerT);
  t1 = HUGE_VAL;
  if (std::isfinite(depthLimit))
    t1 = depthLimit / ray.depthPerT;
  if (!ClipToBox(ray, bounds, t0, t1))
    return false;
  if (opt.clipBox && !ClipToBox(ray, opt.clipBox, t0, t1))
    return false;
  const int planes = opt.clipPlanes ? opt.clipPlanes->GetNumberOfItems() : 0;
  for (int i = 0; i < planes; ++i)
  {
    vtkPlane* p = opt.clipPlanes->GetItem(i);
    const Vec3 o = ToVec(p->GetOrigin()), n = ToVec(p->GetNormal());
    // n . (origin + t dir - o) >= 0
    const double a = Dot(ray.dir, n), b = Dot(Sub(ray.origin, o), n);
    if (a == 0)
    {
      if (b < 0)
        return false;
      continue;
    }
    if (a > 0)
      t0 = std::max(t0, -b / a);
    else
      t1 = std::min(t1, -b / a);
  }
  return t0 < t1;
}
} // namespace

double DefaultStep(vtkDataObject* input, const Options& opt)
{
  return DefaultStepOf(LoadBlocks(input, opt));
}

std::vector<double> Render(vtkDataObject* input, vtkVolumeProperty* prop, vtkCamera* cam, int width,
  int height, const Options& opt)
{
  if (width <= 0 || height <= 0)
    return {};
  std::vector<double> image(size_t(width) * height * 4, 0.0);
  if (!input || !prop || !cam)
    return image;
  const std::vector<Block> blocks = LoadBlocks(input, opt);
  Vec3 lo, hi;
  if (!SceneBounds(blocks, lo, hi))
    return image;
  const double diagonal = Norm(Sub(hi, lo));
  const double step = std::isfinite(opt.step) && opt.step > 0 ? opt.step : DefaultStepOf(blocks);
  if (!(step > 0))
    return image;
  const PixelRays rays(cam, width, height);
  const Transfer tf(prop);
  const int maxCellSize = MaxCellSize(blocks);
  const double nearDepth = cam->GetClippingRange()[0];
  const std::vector<double>* limits = opt.viewDepthLimit;
  const bool useLimits = limits && limits->size() == size_t(width) * height;

  // Rows are independent; the result does not depend on the thread count.
  vtkSMPTools::For(0, height,
    [&](vtkIdType rowBegin, vtkIdType rowEnd)
    {
      RayIntegrator integrator(blocks, tf, opt, 1e-13 * diagonal, maxCellSize);
      for (vtkIdType j = rowBegin; j < rowEnd; ++j)
        for (int i = 0; i < width; ++i)
        {
          const size_t pixel = size_t(j) * width + i;
          const Ray ray = rays.Through(i, static_cast<int>(j));
          const double limit = useLimits ? (*limits)[pixel] : HUGE_VAL;
          double t0, t1;
          if (RayExtent(ray, lo, hi, opt, nearDepth, limit, t0, t1))
            integrator.Integrate(ray, t0, t1, step, &image[4 * pixel]);
        }
    });
  return image;
}
} // namespace slvgt
