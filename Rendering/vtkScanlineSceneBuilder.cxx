#include "vtkScanlineSceneBuilder.h"

#include "slv/MemoryBudget.h"

#include "vtkAbstractMapper.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDataObjectTree.h"
#include "vtkDataObjectTreeIterator.h"
#include "vtkDataSetAttributes.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkLogger.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRectilinearGrid.h"
#include "vtkSmartPointer.h"
#include "vtkStructuredGrid.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include "slv/NanCells.h"
#include "slv/StructuredGridBuilder.h"
#include "slv/SurfaceBuilder.h"
#include "slv/UnstructuredGridBuilder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

vtkStandardNewMacro(vtkScanlineSceneBuilder);

namespace
{

std::vector<unsigned char> visibility(
  vtkDataSetAttributes* attrs, vtkIdType n, unsigned char hiddenBit)
{
  std::vector<unsigned char> vis;
  vtkDataArray* ghost = attrs->GetArray(vtkDataSetAttributes::GhostArrayName());
  if (ghost && ghost->GetNumberOfTuples() == n)
  {
    vis.assign(n, 1);
    for (vtkIdType i = 0; i < n; ++i)
      if (vtkScanlineSceneBuilder::GhostBits(ghost, i) & hiddenBit)
        vis[i] = 0;
  }
  return vis;
}

/// PLOT3D IBLANK: 1 = field point, 0 = hole, < 0 = fringe point whose value
/// belongs to another grid. vtkMultiBlockPLOT3DReader only hides 0.
void applyIBlank(vtkPointData* pd, vtkIdType n, std::vector<unsigned char>& vis)
{
  vtkDataArray* ib = pd->GetArray("IBlank");
  if (!ib || ib->GetNumberOfTuples() != n)
    return;
  if (vis.empty())
    vis.assign(n, 1);
  for (vtkIdType i = 0; i < n; ++i)
    if (ib->GetTuple1(i) <= 0)
      vis[i] = 0;
}

/// The value of tuple i that a block renders: component `component`, or
/// with -1 the magnitude over all components (summed in double, in
/// component order).
double renderedValue(vtkDataArray* a, vtkIdType i, int component, std::vector<double>& tuple)
{
  // A one-component array is its value in every mode (no absolute value).
  if (component >= 0 || a->GetNumberOfComponents() == 1)
    return a->GetComponent(i, std::max(component, 0));
  a->GetTuple(i, tuple.data());
  double sum = 0;
  for (double v : tuple)
    sum += v * v;
  return std::sqrt(sum);
}

/// The colour field of dependent components (Selection::dependentComponents)
/// of a 2- or 4-component array: component 0 for the colour function, or
/// components 0..2 as direct RGB, integer types divided by 255.
slv::ColourSource dependentColours(vtkDataArray* a, std::vector<slv::Vec3>& field)
{
  const vtkIdType n = a->GetNumberOfTuples();
  field.resize(static_cast<std::size_t>(n));
  if (a->GetNumberOfComponents() == 2)
  {
    for (vtkIdType i = 0; i < n; ++i)
      field[i] = { a->GetComponent(i, 0), 0, 0 };
    return slv::ColourSource::Component;
  }
  const double scale =
    a->GetDataType() == VTK_FLOAT || a->GetDataType() == VTK_DOUBLE ? 1.0 : 1.0 / 255;
  for (vtkIdType i = 0; i < n; ++i)
    field[i] = { scale * a->GetComponent(i, 0), scale * a->GetComponent(i, 1),
      scale * a->GetComponent(i, 2) };
  return slv::ColourSource::Direct;
}

slv::CellShape shapeOf(int vtkType)
{
  switch (vtkType)
  {
    case VTK_TETRA:
      return slv::CellShape::Tetra;
    case VTK_HEXAHEDRON:
      return slv::CellShape::Hexahedron;
    case VTK_WEDGE:
      return slv::CellShape::Wedge;
    case VTK_PYRAMID:
      return slv::CellShape::Pyramid;
    case VTK_VOXEL:
      return slv::CellShape::Voxel;
    default:
      return slv::CellShape::Unsupported;
  }
}

/// Adds the finite points' bounds to b: vtkDataSet::GetBounds skips NaN but
/// not Inf, and one Inf point would push the depth centre to infinity.
void addFinite(const slv::Vec3& p, double b[6])
{
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
    return;
  const double c[3] = { p.x, p.y, p.z };
  for (int k = 0; k < 3; ++k)
  {
    b[2 * k] = std::min(b[2 * k], c[k]);
    b[2 * k + 1] = std::max(b[2 * k + 1], c[k]);
  }
}

void emptyBounds(double b[6])
{
  b[0] = b[2] = b[4] = VTK_DOUBLE_MAX;
  b[1] = b[3] = b[5] = VTK_DOUBLE_MIN;
}

} // namespace

std::vector<slv::Vec3> vtkScanlineSceneBuilder::WorldPoints(vtkDataSet* ds)
{
  std::vector<slv::Vec3> pts(ds->GetNumberOfPoints());
  emptyBounds(this->BlockModelBounds);
  double p[3];
  for (vtkIdType i = 0; i < ds->GetNumberOfPoints(); ++i)
  {
    ds->GetPoint(i, p);
    pts[i] = { p[0], p[1], p[2] };
    addFinite(pts[i], this->BlockModelBounds);
    // An affine map (the caller checked): a finite point that overflows
    // here is reported and left out by the core builders, like any Inf.
    if (this->Transformed)
      pts[i] = this->ToWorld(pts[i]);
  }
  return pts;
}

slv::Vec3 vtkScanlineSceneBuilder::ToWorld(const slv::Vec3& p) const
{
  const double* m = this->Matrix;
  return { m[0] * p.x + m[1] * p.y + m[2] * p.z + m[3], m[4] * p.x + m[5] * p.y + m[6] * p.z + m[7],
    m[8] * p.x + m[9] * p.y + m[10] * p.z + m[11] };
}

slv::Vec3 vtkScanlineSceneBuilder::NormalToWorld(const slv::Vec3& v) const
{
  const double* n = this->NormalMatrix;
  const slv::Vec3 w{ n[0] * v.x + n[1] * v.y + n[2] * v.z, n[3] * v.x + n[4] * v.y + n[5] * v.z,
    n[6] * v.x + n[7] * v.y + n[8] * v.z };
  const double len = std::sqrt(slv::dot(w, w));
  return len > 0 ? (1.0 / len) * w : w;
}

unsigned char vtkScanlineSceneBuilder::GhostBits(vtkDataArray* ghosts, vtkIdType i)
{
  const double v = ghosts->GetTuple1(i);
  return v >= 0 && v <= 255 ? static_cast<unsigned char>(v) : 0;
}

bool vtkScanlineSceneBuilder::CoordinatesFit(vtkDataSet* ds)
{
  auto* rg = vtkRectilinearGrid::SafeDownCast(ds);
  if (!rg)
    return true;
  int dims[3];
  rg->GetDimensions(dims);
  vtkDataArray* axes[3] = { rg->GetXCoordinates(), rg->GetYCoordinates(), rg->GetZCoordinates() };
  for (int k = 0; k < 3; ++k)
    if (!axes[k] || axes[k]->GetNumberOfTuples() < dims[k])
      return false;
  return true;
}

bool vtkScanlineSceneBuilder::GetColourFields() const
{
  return std::any_of(
    this->Grids.begin(), this->Grids.end(), [](const slv::Grid& g) { return g.hasColourField(); });
}

void vtkScanlineSceneBuilder::Release()
{
  std::vector<slv::Grid>().swap(this->Grids);
  std::vector<PendingGrid>().swap(this->PendingNanCells);
  this->Sources.clear();
  this->Keys.clear();
  this->InputGrids = 0;
}

std::size_t vtkScanlineSceneBuilder::Build(vtkDataObject* input, const Selection& sel,
  vtkObject* owner, vtkDataObject* surfaces, const double* modelToWorld)
{
  this->Grids.clear();
  this->Sources.clear();
  this->Keys.clear();
  this->ArrayName.clear();
  this->CellScalars = false;
  this->ArrayComponent = 0;
  this->Blocks = this->QuietlySkipped = this->BlocksKept = 0;
  this->PendingNanCells.clear();
  this->LackingArray.clear();
  // Read once per build (it reads /proc), then drawn down block by block.
  this->Allocatable = slv::allocatableBytes();
  emptyBounds(this->Bounds);
  emptyBounds(this->ModelBounds);
  static const double identity[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  const double* m = modelToWorld ? modelToWorld : identity;
  std::copy(m, m + 16, this->Matrix);
  this->Transformed = !std::equal(m, m + 16, identity);
  // Normals go through the inverse transpose, which keeps them pointing
  // out through a reflection.
  double inv[16];
  vtkMatrix4x4::Invert(m, inv);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      this->NormalMatrix[3 * i + j] = inv[4 * j + i];
  this->AddTree(input, 0, "block", sel, owner);
  this->ReportLackingArray(sel.arrayName, owner);
  this->InputGrids = this->Grids.size();
  // NaN cells after all the input's grids, so that a k-d tree on the input
  // still indexes exactly the first ones; their keys sort there too.
  for (PendingGrid& p : this->PendingNanCells)
  {
    this->CurrentKey = p.key | kNanCellsKey;
    std::copy(p.modelBounds, p.modelBounds + 6, this->BlockModelBounds);
    this->Keep(std::move(p.grid), p.source);
  }
  this->PendingNanCells.clear();
  if (surfaces)
    this->AddTree(surfaces, 1, "surface input block", sel, owner);
  return this->Grids.size();
}

void vtkScanlineSceneBuilder::AddTree(
  vtkDataObject* input, int port, const std::string& prefix, const Selection& sel, vtkObject* owner)
{
  const auto keyOf = [port](unsigned flatIndex)
  { return (static_cast<std::uint64_t>(port) << 32) | flatIndex; };
  const auto add = [&](vtkDataSet* ds, const std::string& name)
  {
    ++this->Blocks;
    auto* pd = vtkPolyData::SafeDownCast(ds);
    if (pd ? this->AddSurface(pd, name, owner) : this->AddBlock(ds, name, sel, owner))
      ++this->BlocksKept;
  };
  if (auto* ds = vtkDataSet::SafeDownCast(input))
  {
    this->CurrentKey = keyOf(0);
    add(ds, prefix + " 0");
  }
  else if (auto* tree = vtkDataObjectTree::SafeDownCast(input))
  {
    vtkSmartPointer<vtkDataObjectTreeIterator> it;
    it.TakeReference(tree->NewTreeIterator());
    it->SkipEmptyNodesOn();
    it->VisitOnlyLeavesOn();
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      std::ostringstream name;
      name << prefix << " " << it->GetCurrentFlatIndex();
      if (it->HasCurrentMetaData() && it->GetCurrentMetaData()->Has(vtkCompositeDataSet::NAME()))
        name << " (" << it->GetCurrentMetaData()->Get(vtkCompositeDataSet::NAME()) << ")";
      auto* leaf = vtkDataSet::SafeDownCast(it->GetCurrentDataObject());
      if (!leaf)
      {
        ++this->Blocks;
        vtkWarningWithObjectMacro(owner, << name.str() << ": not a dataset ("
                                         << it->GetCurrentDataObject()->GetClassName()
                                         << "), skipped.");
        continue;
      }
      this->CurrentKey = keyOf(it->GetCurrentFlatIndex());
      add(leaf, name.str());
    }
  }
  else if (input)
  {
    // ParaView's client side hands an empty placeholder: nothing to draw.
    vtkDebugWithObjectMacro(owner, << "input " << input->GetClassName() << " has no blocks");
  }
}

void vtkScanlineSceneBuilder::ReportLackingArray(
  const std::string& arrayName, vtkObject* owner) const
{
  if (this->LackingArray.empty())
    return;
  std::ostringstream names;
  const std::size_t shown = std::min<std::size_t>(this->LackingArray.size(), 5);
  for (std::size_t k = 0; k < shown; ++k)
    names << (k ? ", " : "") << this->LackingArray[k];
  if (shown < this->LackingArray.size())
    names << " and " << this->LackingArray.size() - shown << " more";
  if (this->LackingArray.size() == this->Blocks)
  {
    vtkErrorWithObjectMacro(owner, << "no block has an array named '" << arrayName << "' ("
                                   << names.str() << "); nothing to volume render.");
    return;
  }
  // As ParaView treats a partial array: the blocks it does not reach are
  // not coloured by it; here they are not volume rendered.
  vtkWarningWithObjectMacro(owner, << this->LackingArray.size() << " of " << this->Blocks
                                   << " blocks have no array '" << arrayName
                                   << "' and are not volume rendered: " << names.str() << ".");
}

bool vtkScanlineSceneBuilder::AddSurface(vtkPolyData* pd, const std::string& name, vtkObject* owner)
{
  const vtkIdType np = pd->GetNumberOfPoints();
  slv::SurfaceInput in;
  in.points = this->WorldPoints(pd);
  // Polygons as fans, strips as alternating triangles (VTK's orderings).
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  vtkCellArray* polys = pd->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
    for (vtkIdType k = 1; k + 1 < n; ++k)
      in.triangles.push_back({ ids[0], ids[k], ids[k + 1] });
  vtkCellArray* strips = pd->GetStrips();
  for (strips->InitTraversal(); strips->GetNextCell(n, ids);)
    for (vtkIdType k = 0; k + 2 < n; ++k)
      in.triangles.push_back(k % 2 == 0
                               ? std::array<std::int64_t, 3>{ ids[k], ids[k + 1], ids[k + 2] }
                               : std::array<std::int64_t, 3>{ ids[k + 1], ids[k], ids[k + 2] });
  const vtkIdType others = pd->GetNumberOfVerts() + pd->GetNumberOfLines();
  if (others > 0)
    vtkWarningWithObjectMacro(owner, << name << ": " << others
                                     << " vertex and line cells skipped (surfaces are drawn from "
                                        "polygons and triangle strips).");
  if (in.triangles.empty())
  {
    vtkWarningWithObjectMacro(owner, << name << ": a surface block with no polygons, skipped.");
    return false;
  }
  // Direct colours: unsigned char RGB or RGBA point scalars, as VTK's
  // mappers take them by default.
  vtkDataArray* sc = pd->GetPointData()->GetScalars();
  if (auto* uc = vtkUnsignedCharArray::SafeDownCast(sc))
  {
    const int nc = uc->GetNumberOfComponents();
    if ((nc == 3 || nc == 4) && uc->GetNumberOfTuples() == np)
    {
      in.colours.resize(np);
      for (vtkIdType p = 0; p < np; ++p)
      {
        const unsigned char* c = uc->GetPointer(p * nc);
        in.colours[p] = { c[0] / 255.0, c[1] / 255.0, c[2] / 255.0, nc == 4 ? c[3] / 255.0 : 1.0 };
      }
    }
  }
  vtkDataArray* normals = pd->GetPointData()->GetNormals();
  if (normals && normals->GetNumberOfComponents() == 3 && normals->GetNumberOfTuples() == np)
  {
    in.normals.resize(np);
    double v[3];
    for (vtkIdType p = 0; p < np; ++p)
    {
      normals->GetTuple(p, v);
      const slv::Vec3 w{ v[0], v[1], v[2] };
      in.normals[p] = this->Transformed ? this->NormalToWorld(w) : w;
    }
  }
  slv::BuildReport report;
  slv::Grid grid = slv::buildSurface(std::move(in), report);
  if (!report.error.empty())
  {
    vtkErrorWithObjectMacro(owner, << name << ": " << report.error << "; block skipped.");
    return false;
  }
  if (report.invalidPoints)
    vtkWarningWithObjectMacro(owner, << name << ": " << report.invalidPoints
                                     << " points with NaN/Inf coordinates; the polygons touching "
                                        "them are left out.");
  if (report.degenerateCells)
    vtkWarningWithObjectMacro(
      owner, << name << ": " << report.degenerateCells << " zero-area triangles skipped.");
  if (grid.faces->size() == 0)
  {
    vtkWarningWithObjectMacro(owner, << name << ": no drawable polygons left, skipped.");
    return false;
  }
  grid.name = name;
  this->Keep(std::move(grid), pd);
  return true;
}

void vtkScanlineSceneBuilder::Keep(slv::Grid grid, vtkDataObject* source)
{
  for (const slv::Vec3& p : grid.points)
    addFinite(p, this->Bounds);
  for (int k = 0; k < 3; ++k)
  {
    this->ModelBounds[2 * k] = std::min(this->ModelBounds[2 * k], this->BlockModelBounds[2 * k]);
    this->ModelBounds[2 * k + 1] =
      std::max(this->ModelBounds[2 * k + 1], this->BlockModelBounds[2 * k + 1]);
  }
  this->Grids.push_back(std::move(grid));
  this->Sources.push_back(source);
  this->Keys.push_back(this->CurrentKey);
}

bool vtkScanlineSceneBuilder::AddBlock(
  vtkDataSet* ds, const std::string& name, const Selection& sel, vtkObject* owner)
{
  if (ds->GetNumberOfPoints() == 0 || ds->GetNumberOfCells() == 0)
  {
    // In parallel a process's share of a partitioned dataset may be empty.
    if (this->QuietEmptyBlocks)
      ++this->QuietlySkipped;
    else
      vtkWarningWithObjectMacro(owner, << name << ": empty (" << ds->GetNumberOfPoints()
                                       << " points, " << ds->GetNumberOfCells()
                                       << " cells), skipped.");
    return false;
  }
  if (ds->GetNumberOfPoints() >= vtkIdType(UINT32_MAX) ||
      ds->GetNumberOfCells() >= vtkIdType(INT32_MAX))
  {
    // Before anything is copied: the core's builders say the same.
    vtkErrorWithObjectMacro(owner, << name << ": " << ds->GetNumberOfPoints() << " points and "
                                   << ds->GetNumberOfCells()
                                   << " cells exceed a block's limit of 2^32 - 2 points and 2^31 "
                                      "- 2 cells (split it into several blocks); block skipped.");
    return false;
  }
  if (!vtkScanlineSceneBuilder::CoordinatesFit(ds))
  {
    vtkErrorWithObjectMacro(owner, << name
                                   << ": a rectilinear grid with fewer coordinates than its "
                                      "dimensions; block skipped.");
    return false;
  }
  const bool structured = vtkStructuredGrid::SafeDownCast(ds) || vtkImageData::SafeDownCast(ds) ||
                          vtkRectilinearGrid::SafeDownCast(ds);
  auto* ug = vtkUnstructuredGrid::SafeDownCast(ds);
  {
    // The copy the core keeps, before it is made: a block that cannot fit
    // is refused whole. Faces: none stored on a lattice (they follow from
    // the indices), up to 12 triangles per hexahedron elsewhere.
    const std::size_t points = static_cast<std::size_t>(ds->GetNumberOfPoints());
    const std::size_t cells = static_cast<std::size_t>(ds->GetNumberOfCells());
    const std::size_t need = slv::blockBytes(points, cells, structured ? 0 : 12 * cells);
    const std::size_t have = this->Allocatable;
    if (need > have)
    {
      vtkErrorWithObjectMacro(
        owner, << name << ": needs at least " << (need >> 20) << " MiB (" << points << " points, "
               << cells << " cells) but this process can allocate only " << (have >> 20)
               << " MiB more (available memory or its address-space "
                  "limit); block skipped.");
      return false;
    }
    this->Allocatable -= need;
  }
  if (!structured && !ug)
  {
    vtkWarningWithObjectMacro(owner, << name << ": " << ds->GetClassName()
                                     << " holds no volume cells this mapper renders, skipped.");
    return false;
  }

  int cellFlag = 0;
  vtkDataArray* scalars =
    sel.geometryOnly
      ? nullptr
      : vtkAbstractMapper::GetScalars(ds, sel.scalarMode, sel.arrayAccessMode, sel.arrayId,
          sel.arrayName.empty() ? nullptr : sel.arrayName.c_str(), cellFlag);
  if (!scalars && !sel.geometryOnly)
  {
    const bool named = !sel.arrayName.empty();
    vtkAbstractArray* other = named
                                ? (ds->GetPointData()->GetAbstractArray(sel.arrayName.c_str())
                                      ? ds->GetPointData()->GetAbstractArray(sel.arrayName.c_str())
                                      : ds->GetCellData()->GetAbstractArray(sel.arrayName.c_str()))
                                : nullptr;
    if (other)
      vtkErrorWithObjectMacro(owner, << name << ": array '" << sel.arrayName << "' is "
                                     << other->GetClassName() << ", not numeric; block skipped.");
    else if (named)
      this->LackingArray.push_back(name); // a partial array: said once, for all
    else
      vtkErrorWithObjectMacro(owner, << name << ": no scalar array; block skipped.");
    return false;
  }
  if (cellFlag == 2)
  {
    vtkErrorWithObjectMacro(
      owner, << name << ": field-data scalars cannot be volume rendered; block skipped.");
    return false;
  }
  const bool cellScalars = cellFlag == 1;
  const vtkIdType nvals = cellScalars ? ds->GetNumberOfCells() : ds->GetNumberOfPoints();
  if (scalars && scalars->GetNumberOfTuples() != nvals)
  {
    vtkErrorWithObjectMacro(owner, << name << ": array '" << scalars->GetName() << "' has "
                                   << scalars->GetNumberOfTuples() << " tuples, expected " << nvals
                                   << "; block skipped.");
    return false;
  }
  // The scalars: one-component arrays as they are; of others the magnitude
  // or the chosen component (the mapper's VectorMode).
  const int ncomp = scalars ? scalars->GetNumberOfComponents() : 1;
  int component = 0;
  const bool separateOpacity = !sel.opacityArrayName.empty() && scalars;
  const bool dependent = !separateOpacity && sel.dependentComponents && (ncomp == 2 || ncomp == 4);
  if (!separateOpacity && sel.dependentComponents && ncomp > 1 && !dependent)
    vtkWarningWithObjectMacro(owner, << name << ": array '" << scalars->GetName() << "' has "
                                     << ncomp
                                     << " components; dependent components (IndependentComponents "
                                        "off) need 2 or 4, so they are rendered as independent.");
  if (dependent)
    component = ncomp - 1; // the opacity's component
  else if (ncomp > 1)
  {
    component = sel.component;
    if (component >= ncomp)
    {
      vtkWarningWithObjectMacro(owner, << name << ": array '" << scalars->GetName() << "' has "
                                       << ncomp << " components, no component " << component
                                       << "; component " << ncomp - 1 << " rendered.");
      component = ncomp - 1;
    }
  }
  // Scalars are kept as float (the core's precision): a finite double
  // beyond float's range becomes Inf, and a narrow range far from 0 keeps
  // few distinct values. Both are said as what they are.
  std::vector<float> values(nvals, 0.0f);
  std::vector<double> tuple(ncomp);
  std::size_t overflowed = 0;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (vtkIdType i = 0; scalars && i < nvals; ++i)
  {
    const double v = renderedValue(scalars, i, component, tuple);
    values[i] = static_cast<float>(v);
    if (std::isfinite(v) && !std::isfinite(values[i]))
      ++overflowed;
    else if (std::isfinite(v))
    {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (overflowed)
    vtkWarningWithObjectMacro(
      owner, << name << ": array '" << scalars->GetName() << "' has " << overflowed
             << " values beyond float's range (+-" << std::numeric_limits<float>::max()
             << "), where scalars are kept; their " << (cellScalars ? "cells" : "points' cells")
             << " are left out.");
  const double magnitude = std::max(std::abs(lo), std::abs(hi));
  const double steps = (hi - lo) / (magnitude * std::numeric_limits<float>::epsilon());
  if (hi > lo && steps < 256)
    vtkWarningWithObjectMacro(owner, << name << ": array '" << scalars->GetName() << "' spans "
                                     << lo << " .. " << hi << ", which float (where scalars are "
                                     << "kept) resolves in only about " << std::lround(steps)
                                     << " steps; subtract an offset (e.g. with a Calculator) "
                                        "for full resolution.");
  slv::ColourSource colourSource = slv::ColourSource::Scalars;
  std::vector<slv::Vec3> colourField;
  if (dependent)
    colourSource = dependentColours(scalars, colourField);
  if (separateOpacity)
  {
    // The selected array colours; the opacity array's values become the scalars.
    vtkDataSetAttributes* attrs = cellScalars
                                    ? static_cast<vtkDataSetAttributes*>(ds->GetCellData())
                                    : static_cast<vtkDataSetAttributes*>(ds->GetPointData());
    const char* kind = cellScalars ? "cell" : "point";
    vtkDataArray* opacity = attrs->GetArray(sel.opacityArrayName.c_str());
    if (!opacity)
    {
      vtkAbstractArray* other = attrs->GetAbstractArray(sel.opacityArrayName.c_str());
      if (other)
        vtkErrorWithObjectMacro(owner, << name << ": opacity array '" << sel.opacityArrayName
                                       << "' is " << other->GetClassName()
                                       << ", not numeric; block skipped.");
      else
        vtkErrorWithObjectMacro(owner, << name << ": no " << kind << " array '"
                                       << sel.opacityArrayName
                                       << "' for the opacity; block skipped.");
      return false;
    }
    if (opacity->GetNumberOfTuples() != nvals)
    {
      vtkErrorWithObjectMacro(owner, << name << ": opacity array '" << sel.opacityArrayName
                                     << "' has " << opacity->GetNumberOfTuples()
                                     << " tuples, expected " << nvals << "; block skipped.");
      return false;
    }
    const int oc = opacity->GetNumberOfComponents();
    const int opacityComponent =
      sel.opacityComponent < 0 || sel.opacityComponent >= oc ? -1 : sel.opacityComponent;
    std::vector<double> opacityTuple(oc);
    colourField.resize(values.size());
    for (vtkIdType i = 0; i < nvals; ++i)
    {
      colourField[i] = { values[i], 0, 0 };
      values[i] = static_cast<float>(renderedValue(opacity, i, opacityComponent, opacityTuple));
    }
    colourSource = slv::ColourSource::Component;
  }

  // Ghosts as VTK's mappers skip them: hidden points and cells, and
  // duplicate cells, which another block owns (under Sum a ghost layer
  // would otherwise count twice). Duplicate points stay: they are the
  // corners of the block's own cells. A blanking array of the wrong length
  // cannot say which are hidden: the block is not drawn rather than drawn
  // with its holes filled.
  const vtkIdType np = ds->GetNumberOfPoints();
  const struct
  {
    vtkDataArray* array;
    vtkIdType expected;
    const char* kind;
  } blanking[] = {
    { ds->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName()), np, "point" },
    { ds->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName()), ds->GetNumberOfCells(),
      "cell" },
    { ds->GetPointData()->GetArray("IBlank"), np, "point" },
  };
  for (const auto& b : blanking)
    if (b.array && b.array->GetNumberOfTuples() != b.expected)
    {
      vtkErrorWithObjectMacro(owner, << name << ": " << b.kind << " array '" << b.array->GetName()
                                     << "' has " << b.array->GetNumberOfTuples()
                                     << " tuples, expected " << b.expected
                                     << ", so what it blanks is unknown; block skipped.");
      return false;
    }
  std::vector<unsigned char> pointVis =
    visibility(ds->GetPointData(), np, vtkDataSetAttributes::HIDDENPOINT);
  applyIBlank(ds->GetPointData(), np, pointVis);
  std::vector<unsigned char> cellVis = visibility(ds->GetCellData(), ds->GetNumberOfCells(),
    vtkDataSetAttributes::HIDDENCELL | vtkDataSetAttributes::DUPLICATECELL);

  slv::BuildReport report, nanReport;
  slv::Grid grid, nanCells;
  if (structured)
  {
    slv::StructuredInput in;
    int dims[3] = { 0, 0, 0 };
    if (auto* sg = vtkStructuredGrid::SafeDownCast(ds))
      sg->GetDimensions(dims);
    else if (auto* im = vtkImageData::SafeDownCast(ds))
      im->GetDimensions(dims);
    else
      vtkRectilinearGrid::SafeDownCast(ds)->GetDimensions(dims);
    if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
    {
      vtkWarningWithObjectMacro(owner, << name << ": structured dimensions " << dims[0] << "x"
                                       << dims[1] << "x" << dims[2]
                                       << " enclose no volume, skipped.");
      return false;
    }
    in.dims = { dims[0], dims[1], dims[2] };
    in.points = this->WorldPoints(ds);
    in.scalars = std::move(values);
    in.cellScalars = cellScalars;
    in.pointVisible = std::move(pointVis);
    in.cellVisible = std::move(cellVis);
    in.quadSplit = sel.quadSplit;
    in.colourSource = colourSource;
    in.colourField = std::move(colourField);
    nanCells = slv::buildNanCells(in, nanReport);
    grid = slv::buildStructuredGrid(std::move(in), report);
  }
  else
  {
    slv::UnstructuredInput in;
    in.points = this->WorldPoints(ds);
    const vtkIdType nc = ug->GetNumberOfCells();
    in.shapes.resize(nc);
    in.offsets.resize(nc + 1);
    in.offsets[0] = 0;
    vtkIdType npts = 0;
    const vtkIdType* ids = nullptr;
    for (vtkIdType c = 0; c < nc; ++c)
    {
      in.shapes[c] = shapeOf(ug->GetCellType(c));
      ug->GetCellPoints(c, npts, ids);
      in.connectivity.insert(in.connectivity.end(), ids, ids + npts);
      in.offsets[c + 1] = static_cast<std::int64_t>(in.connectivity.size());
    }
    in.scalars = std::move(values);
    in.cellScalars = cellScalars;
    in.pointVisible = std::move(pointVis);
    in.cellVisible = std::move(cellVis);
    in.quadSplit = sel.quadSplit;
    in.colourSource = colourSource;
    in.colourField = std::move(colourField);
    nanCells = slv::buildNanCells(in, nanReport);
    grid = slv::buildUnstructuredGrid(std::move(in), report);
  }

  if (!report.error.empty())
  {
    vtkErrorWithObjectMacro(owner, << name << ": " << report.error << "; block skipped.");
    return false;
  }
  if (report.badConnectivityCells)
    vtkWarningWithObjectMacro(owner, << name << ": " << report.badConnectivityCells
                                     << " cells with point ids outside 0.."
                                     << ds->GetNumberOfPoints() - 1 << " skipped.");
  if (report.unsupportedCells)
    vtkWarningWithObjectMacro(owner, << name << ": " << report.unsupportedCells
                                     << " cells of unsupported type (not tetra, hexahedron, wedge, "
                                        "pyramid or voxel) skipped.");
  // NaN scalars are data (no value there): their cells are drawn in the
  // colour map's NaN colour, silently, as ParaView draws NaN on surfaces.
  // What else is not finite is left out, with a warning.
  // Values beyond float's range were said above, as what they are.
  const std::size_t nonNanPoints = report.invalidPoints - nanReport.nanPoints;
  const std::size_t nonNanCells = report.invalidCellScalars - nanReport.nanCellScalars;
  const std::size_t overflowedHere = std::min(cellScalars ? nonNanCells : nonNanPoints, overflowed);
  const std::size_t badPoints = nonNanPoints - (cellScalars ? 0 : overflowedHere);
  const std::size_t badCellScalars = nonNanCells - (cellScalars ? overflowedHere : 0);
  if (badPoints)
    vtkWarningWithObjectMacro(owner, << name << ": " << badPoints
                                     << " points with NaN/Inf coordinates or Inf scalars; the "
                                        "cells touching them are left out.");
  if (badCellScalars)
    vtkWarningWithObjectMacro(
      owner, << name << ": " << badCellScalars << " cells with Inf scalars left out.");
  if (report.degenerateCells)
    vtkWarningWithObjectMacro(owner,
      << name << ": " << report.degenerateCells << " degenerate (zero-volume) cells skipped.");
  if (report.nonManifoldFaces)
    vtkWarningWithObjectMacro(
      owner, << name << ": " << report.nonManifoldFaces
             << " faces shared by more than two cells; treated as boundary.");
  // Not a fault of the data (cuts and seams computed twice differ by
  // rounding), so said only at the logger's INFO level.
  if (report.weldedPoints)
    vtkLogF(INFO,
      "%s: %zu points within rounding of a cut, seam or collapsed grid line made "
      "equal to it.",
      name.c_str(), report.weldedPoints);
  // A block of ghost or blanked cells only (a process's ghost layer, a
  // fully blanked grid) is normal: skipped silently. (A structured grid's
  // faces are derived from IDs, so it has faces even then.)
  const std::size_t cells = static_cast<std::size_t>(ds->GetNumberOfCells());
  const bool allBlanked =
    report.blankedCells == cells && report.invalidPoints == 0 && report.invalidCellScalars == 0;
  const bool hasNanCells = nanCells.faces->size() > 0;
  // Cells of NaN values only: the finite grid has no cell (a structured
  // grid's faces come from its IDs, so it has faces even then).
  const bool noFiniteCells =
    grid.faces->size() == 0 || report.blankedCells + report.degenerateCells >= cells;
  if ((noFiniteCells && !hasNanCells) || allBlanked)
  {
    if (allBlanked)
      ++this->QuietlySkipped;
    else
      vtkWarningWithObjectMacro(owner, << name << ": no renderable cells left, skipped.");
    return false;
  }
  const bool firstVolume = std::none_of(this->Grids.begin(), this->Grids.end(),
                             [](const slv::Grid& g) { return !g.surface; }) &&
                           this->PendingNanCells.empty();
  if (firstVolume && scalars)
  {
    this->ArrayName = scalars->GetName() ? scalars->GetName() : "";
    this->CellScalars = cellScalars;
    this->ArrayComponent = component;
  }
  if (hasNanCells)
  {
    nanCells.name = name + " NaN cells";
    PendingGrid p{ std::move(nanCells), ds, this->CurrentKey, {} };
    std::copy(this->BlockModelBounds, this->BlockModelBounds + 6, p.modelBounds);
    this->PendingNanCells.push_back(std::move(p));
  }
  if (!noFiniteCells)
  {
    grid.name = name;
    this->Keep(std::move(grid), ds);
  }
  return true;
}
