#include "vtkScanlineSceneBuilder.h"

#include "vtkAbstractMapper.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDataObjectTree.h"
#include "vtkDataObjectTreeIterator.h"
#include "vtkDataSetAttributes.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkRectilinearGrid.h"
#include "vtkSmartPointer.h"
#include "vtkStructuredGrid.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include "slv/StructuredGridBuilder.h"
#include "slv/UnstructuredGridBuilder.h"

#include <cmath>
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
      if (static_cast<unsigned char>(ghost->GetTuple1(i)) & hiddenBit)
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

std::vector<slv::Vec3> pointsOf(vtkDataSet* ds)
{
  std::vector<slv::Vec3> pts(ds->GetNumberOfPoints());
  double p[3];
  for (vtkIdType i = 0; i < ds->GetNumberOfPoints(); ++i)
  {
    ds->GetPoint(i, p);
    pts[i] = { p[0], p[1], p[2] };
  }
  return pts;
}

} // namespace

std::size_t vtkScanlineSceneBuilder::Build(
  vtkDataObject* input, const Selection& sel, vtkObject* owner)
{
  this->Grids.clear();
  this->ArrayName.clear();
  this->CellScalars = false;
  this->Bounds[0] = this->Bounds[2] = this->Bounds[4] = VTK_DOUBLE_MAX;
  this->Bounds[1] = this->Bounds[3] = this->Bounds[5] = VTK_DOUBLE_MIN;
  if (auto* ds = vtkDataSet::SafeDownCast(input))
  {
    this->AddBlock(ds, "block 0", sel, owner);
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
      name << "block " << it->GetCurrentFlatIndex();
      if (it->HasCurrentMetaData() && it->GetCurrentMetaData()->Has(vtkCompositeDataSet::NAME()))
        name << " (" << it->GetCurrentMetaData()->Get(vtkCompositeDataSet::NAME()) << ")";
      auto* leaf = vtkDataSet::SafeDownCast(it->GetCurrentDataObject());
      if (!leaf)
      {
        vtkWarningWithObjectMacro(owner, << name.str() << ": not a dataset ("
                                         << it->GetCurrentDataObject()->GetClassName()
                                         << "), skipped.");
        continue;
      }
      this->AddBlock(leaf, name.str(), sel, owner);
    }
  }
  else if (input)
  {
    // ParaView's client side hands an empty placeholder: nothing to draw.
    vtkDebugWithObjectMacro(owner, << "input " << input->GetClassName() << " has no blocks");
  }
  return this->Grids.size();
}

bool vtkScanlineSceneBuilder::AddBlock(
  vtkDataSet* ds, const std::string& name, const Selection& sel, vtkObject* owner)
{
  if (ds->GetNumberOfPoints() == 0 || ds->GetNumberOfCells() == 0)
  {
    vtkWarningWithObjectMacro(owner, << name << ": empty (" << ds->GetNumberOfPoints()
                                     << " points, " << ds->GetNumberOfCells()
                                     << " cells), skipped.");
    return false;
  }
  const bool structured = vtkStructuredGrid::SafeDownCast(ds) || vtkImageData::SafeDownCast(ds) ||
                          vtkRectilinearGrid::SafeDownCast(ds);
  auto* ug = vtkUnstructuredGrid::SafeDownCast(ds);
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
    else
      vtkErrorWithObjectMacro(owner, << name << ": no scalar array"
                                     << (named ? " named '" + sel.arrayName + "'" : std::string())
                                     << "; block skipped.");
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
  if (scalars && scalars->GetNumberOfComponents() > 1)
    vtkDebugWithObjectMacro(owner, << name << ": using component 0 of " << scalars->GetName());
  std::vector<float> values(nvals, 0.0f);
  for (vtkIdType i = 0; scalars && i < nvals; ++i)
    values[i] = static_cast<float>(scalars->GetComponent(i, 0));

  const vtkIdType np = ds->GetNumberOfPoints();
  std::vector<unsigned char> pointVis =
    visibility(ds->GetPointData(), np, vtkDataSetAttributes::HIDDENPOINT);
  applyIBlank(ds->GetPointData(), np, pointVis);
  std::vector<unsigned char> cellVis =
    visibility(ds->GetCellData(), ds->GetNumberOfCells(), vtkDataSetAttributes::HIDDENCELL);

  slv::BuildReport report;
  slv::Grid grid;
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
    in.points = pointsOf(ds);
    in.scalars = std::move(values);
    in.cellScalars = cellScalars;
    in.pointVisible = std::move(pointVis);
    in.cellVisible = std::move(cellVis);
    in.quadSplit = sel.quadSplit;
    grid = slv::buildStructuredGrid(std::move(in), report);
  }
  else
  {
    slv::UnstructuredInput in;
    in.points = pointsOf(ds);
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
    grid = slv::buildUnstructuredGrid(std::move(in), report);
  }

  if (!report.error.empty())
  {
    vtkErrorWithObjectMacro(owner, << name << ": " << report.error << "; block skipped.");
    return false;
  }
  if (report.unsupportedCells)
    vtkWarningWithObjectMacro(owner, << name << ": " << report.unsupportedCells
                                     << " cells of unsupported type (not tetra, hexahedron, wedge, "
                                        "pyramid or voxel) skipped.");
  if (report.invalidPoints)
    vtkWarningWithObjectMacro(owner, << name << ": " << report.invalidPoints
                                     << " points with NaN/Inf coordinates or scalars; the cells "
                                        "touching them are left out.");
  if (report.invalidCellScalars)
    vtkWarningWithObjectMacro(owner,
      << name << ": " << report.invalidCellScalars << " cells with NaN/Inf scalars left out.");
  if (report.degenerateCells)
    vtkWarningWithObjectMacro(owner,
      << name << ": " << report.degenerateCells << " degenerate (zero-volume) cells skipped.");
  if (report.nonManifoldFaces)
    vtkWarningWithObjectMacro(
      owner, << name << ": " << report.nonManifoldFaces
             << " faces shared by more than two cells; treated as boundary.");
  if (grid.faces->size() == 0)
  {
    vtkWarningWithObjectMacro(owner, << name << ": no renderable cells left, skipped.");
    return false;
  }
  grid.name = name;
  if (this->Grids.empty() && scalars)
  {
    this->ArrayName = scalars->GetName() ? scalars->GetName() : "";
    this->CellScalars = cellScalars;
  }
  // Bounds of the finite points only: vtkDataSet::GetBounds skips NaN but
  // not Inf, and one Inf point would push the depth centre to infinity.
  for (const slv::Vec3& p : grid.points)
  {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      continue;
    const double c[3] = { p.x, p.y, p.z };
    for (int k = 0; k < 3; ++k)
    {
      this->Bounds[2 * k] = std::min(this->Bounds[2 * k], c[k]);
      this->Bounds[2 * k + 1] = std::max(this->Bounds[2 * k + 1], c[k]);
    }
  }
  this->Grids.push_back(std::move(grid));
  return true;
}
