// libFuzzer target for the VTK adapter layer: what the mapper is handed
// from a pipeline, built from the bytes. A composite tree (nested, with null
// and empty blocks) of structured, unstructured, image and rectilinear grids,
// polygonal surfaces and a non-dataset (vtkTable); points with NaN, Inf and
// 1e300; point and cell arrays of every common type and component count,
// some of the wrong length or not numeric; ghost and IBlank arrays right and
// wrong. These go through vtkScanlineSceneBuilder, whose grids must be
// consistent, then the core renderer, whose pixels must be in [0, 1]. The
// k-d tree's field data (vtkScanlineKdTreeArrays) are read both from arrays
// made straight from the bytes and from a real tree (vtkScanlineKdTreeFilter)
// with some values changed: Read must refuse them with a reason or give a
// tree that culls and renders without harm. Any violation aborts with a
// message, which libFuzzer reports with the input. No render window: the
// core renders into memory.
#include <fuzzer/FuzzedDataProvider.h>

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkLogger.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRectilinearGrid.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkStructuredGrid.h"
#include "vtkTable.h"
#include "vtkTypeUInt32Array.h"
#include "vtkTypeUInt64Array.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include "vtkScanlineKdTreeArrays.h"
#include "vtkScanlineKdTreeFilter.h"
#include "vtkScanlineScene.h"
#include "vtkScanlineSceneBuilder.h"

#include "slv/Renderer.h"
#include "slv/ScreenTransform.h"
#include "slv/TransferTable.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

namespace
{

/// Swallows every message: the adapter warns about most fuzzed blocks, and
/// printing them would drown libFuzzer's output and slow it down. The
/// messages are still formatted, so their code runs.
class QuietOutputWindow : public vtkOutputWindow
{
public:
  static QuietOutputWindow* New();
  vtkTypeMacro(QuietOutputWindow, vtkOutputWindow);
  void DisplayText(const char*) override {}

protected:
  QuietOutputWindow() = default;
};
vtkStandardNewMacro(QuietOutputWindow);

void installQuietOutput()
{
  static bool done = false;
  if (done)
    return;
  done = true;
  vtkNew<QuietOutputWindow> quiet;
  vtkOutputWindow::SetInstance(quiet);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
}

[[noreturn]] void fail(const std::string& what)
{
  std::fprintf(stderr, "FuzzVtkAdapter: %s\n", what.c_str());
  std::abort();
}

// The names the selection picks from, so that arrays are often (not always)
// the selected one, the opacity array, or neither.
const char* const kArrayNames[] = { "s", "opacity", "other", "" };

/// Mostly moderate; sometimes what real files hold at their worst.
double anyValue(FuzzedDataProvider& in, double range)
{
  switch (in.ConsumeIntegralInRange<int>(0, 15))
  {
    case 0:
      return std::numeric_limits<double>::quiet_NaN();
    case 1:
      return in.ConsumeBool() ? std::numeric_limits<double>::infinity()
                              : -std::numeric_limits<double>::infinity();
    case 2:
      return in.ConsumeBool() ? 1e300 : -1e300;
    case 3:
      return in.ConsumeBool() ? 1e-300 : 3e38;
    default:
      return in.ConsumeFloatingPointInRange<double>(-range, range);
  }
}

/// A lattice point near (i, j, k), or now and then anything at all.
std::array<double, 3> latticePoint(FuzzedDataProvider& in, int i, int j, int k)
{
  if (in.ConsumeIntegralInRange<int>(0, 15) == 0)
    return { anyValue(in, 4), anyValue(in, 4), anyValue(in, 4) };
  const double jitter = in.ConsumeBool() ? 0 : 0.3;
  return { i + in.ConsumeFloatingPointInRange<double>(-jitter, jitter),
    j + in.ConsumeFloatingPointInRange<double>(-jitter, jitter),
    k + in.ConsumeFloatingPointInRange<double>(-jitter, jitter) };
}

/// A numeric array of one of the types pipelines hand over. Integer types
/// get integer values in their range, so that VTK itself never converts an
/// out-of-range double (which would be undefined in VTK, not in our code).
vtkSmartPointer<vtkDataArray> numericArray(
  FuzzedDataProvider& in, const char* name, int components, vtkIdType tuples)
{
  static const int types[] = { VTK_FLOAT, VTK_DOUBLE, VTK_INT, VTK_UNSIGNED_CHAR, VTK_ID_TYPE };
  const int type = types[in.ConsumeIntegralInRange<int>(0, 4)];
  vtkSmartPointer<vtkDataArray> a;
  a.TakeReference(vtkDataArray::CreateDataArray(type));
  if (name && *name)
    a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(tuples);
  const bool floating = type == VTK_FLOAT || type == VTK_DOUBLE;
  for (vtkIdType t = 0; t < tuples; ++t)
    for (int c = 0; c < components; ++c)
    {
      double v;
      if (floating)
        v = anyValue(in, 2);
      else if (type == VTK_UNSIGNED_CHAR)
        v = in.ConsumeIntegral<unsigned char>();
      else
        v = in.ConsumeIntegralInRange<int>(-1000, 1000);
      a->SetComponent(t, c, v);
    }
  return a;
}

/// Off from the right count now and then: arrays of the wrong length are a
/// classic of hand-made pipelines.
vtkIdType tupleCount(FuzzedDataProvider& in, vtkIdType right)
{
  if (in.ConsumeIntegralInRange<int>(0, 7) != 0)
    return right;
  return std::max<vtkIdType>(0, right + in.ConsumeIntegralInRange<int>(-3, 3));
}

/// A vtkGhostType or IBlank array, of the right or a wrong length, of the
/// proper type or another; values are arbitrary bits or any number.
void addBlanking(FuzzedDataProvider& in, vtkDataSetAttributes* attrs, vtkIdType n, bool iblank)
{
  const vtkIdType tuples = tupleCount(in, n);
  const char* name = iblank ? "IBlank" : vtkDataSetAttributes::GhostArrayName();
  if (!iblank && in.ConsumeBool())
  {
    vtkNew<vtkUnsignedCharArray> g; // what VTK's own filters make
    g->SetName(name);
    g->SetNumberOfTuples(tuples);
    for (vtkIdType i = 0; i < tuples; ++i)
      g->SetValue(i, in.ConsumeBool() ? 0 : in.ConsumeIntegral<unsigned char>());
    attrs->AddArray(g);
    return;
  }
  if (iblank && in.ConsumeBool())
  {
    vtkNew<vtkIntArray> b; // what the PLOT3D reader makes
    b->SetName(name);
    b->SetNumberOfTuples(tuples);
    for (vtkIdType i = 0; i < tuples; ++i)
      b->SetValue(i, in.ConsumeBool() ? 1 : in.ConsumeIntegralInRange<int>(-2, 1000));
    attrs->AddArray(b);
    return;
  }
  attrs->AddArray(numericArray(in, name, 1, tuples));
}

/// Point or cell arrays for a dataset with n points or cells: numeric or
/// string, 1 to 4 components, named like the selection or not, sometimes
/// the attributes' active scalars, sometimes of the wrong length.
void addArrays(FuzzedDataProvider& in, vtkDataSetAttributes* attrs, vtkIdType n, bool points)
{
  for (int k = in.ConsumeIntegralInRange<int>(0, 3); k > 0; --k)
  {
    const char* name = kArrayNames[in.ConsumeIntegralInRange<int>(0, 3)];
    const vtkIdType tuples = tupleCount(in, n);
    if (in.ConsumeIntegralInRange<int>(0, 9) == 0)
    {
      vtkNew<vtkStringArray> s; // not numeric: refused by name, never read
      s->SetName(name);
      s->SetNumberOfTuples(tuples);
      for (vtkIdType i = 0; i < tuples; ++i)
        s->SetValue(i, "x");
      attrs->AddArray(s);
      continue;
    }
    vtkSmartPointer<vtkDataArray> a =
      numericArray(in, name, in.ConsumeIntegralInRange<int>(1, 4), tuples);
    if (in.ConsumeBool())
      attrs->SetScalars(a);
    else
      attrs->AddArray(a);
  }
  if (in.ConsumeIntegralInRange<int>(0, 5) == 0)
    addBlanking(in, attrs, n, false);
  if (points && in.ConsumeIntegralInRange<int>(0, 5) == 0)
    addBlanking(in, attrs, n, true);
}

void addAttributes(FuzzedDataProvider& in, vtkDataSet* ds)
{
  addArrays(in, ds->GetPointData(), ds->GetNumberOfPoints(), true);
  addArrays(in, ds->GetCellData(), ds->GetNumberOfCells(), false);
}

std::array<int, 3> anyDims(FuzzedDataProvider& in)
{
  // 1 in a dimension encloses no volume: allowed, the builder skips it.
  return { in.ConsumeIntegralInRange<int>(1, 6), in.ConsumeIntegralInRange<int>(1, 6),
    in.ConsumeIntegralInRange<int>(1, 6) };
}

/// A curvilinear block; its point count disagrees with its dimensions now
/// and then.
vtkSmartPointer<vtkDataObject> structuredGrid(FuzzedDataProvider& in)
{
  const std::array<int, 3> d = anyDims(in);
  vtkNew<vtkStructuredGrid> sg;
  sg->SetDimensions(d[0], d[1], d[2]);
  const vtkIdType right = static_cast<vtkIdType>(d[0]) * d[1] * d[2];
  const vtkIdType count = tupleCount(in, right);
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  for (vtkIdType p = 0; p < count; ++p)
  {
    const int i = static_cast<int>(p % d[0]), j = static_cast<int>(p / d[0] % d[1]),
              k = static_cast<int>(p / (d[0] * d[1]));
    const std::array<double, 3> x = latticePoint(in, i, j, k);
    pts->InsertNextPoint(x.data());
  }
  sg->SetPoints(pts);
  addAttributes(in, sg);
  return sg;
}

struct CellKind
{
  int type;
  int points;
};
// The volume cells the adapter renders, then kinds it must skip: surface
// and line cells, a polygon and a quadratic cell.
const CellKind kCellKinds[] = { { VTK_TETRA, 4 }, { VTK_HEXAHEDRON, 8 }, { VTK_WEDGE, 6 },
  { VTK_PYRAMID, 5 }, { VTK_VOXEL, 8 }, { VTK_TRIANGLE, 3 }, { VTK_QUAD, 4 }, { VTK_POLYGON, 5 },
  { VTK_LINE, 2 }, { VTK_VERTEX, 1 }, { VTK_QUADRATIC_TETRA, 10 } };

/// Point ids for a cell: mostly valid, sometimes just outside the points,
/// negative, or far beyond (what a corrupt file holds).
vtkIdType anyPointId(FuzzedDataProvider& in, vtkIdType np)
{
  switch (in.ConsumeIntegralInRange<int>(0, 31))
  {
    case 0:
      return np;
    case 1:
      return -1;
    case 2:
      return vtkIdType(1) << 40;
    default:
      return np > 0 ? in.ConsumeIntegralInRange<vtkIdType>(0, np - 1) : 0;
  }
}

/// Cells of every kind on a small lattice of points, with the wrong point
/// count or out-of-range ids now and then.
vtkSmartPointer<vtkDataObject> unstructuredGrid(FuzzedDataProvider& in)
{
  vtkNew<vtkUnstructuredGrid> ug;
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  const int np = in.ConsumeIntegralInRange<int>(0, 64);
  for (int p = 0; p < np; ++p)
  {
    const std::array<double, 3> x = latticePoint(in, p % 4, p / 4 % 4, p / 16);
    pts->InsertNextPoint(x.data());
  }
  ug->SetPoints(pts);
  const int nc = in.ConsumeIntegralInRange<int>(0, 24);
  ug->Allocate(nc);
  std::vector<vtkIdType> ids;
  for (int c = 0; c < nc; ++c)
  {
    const CellKind& kind =
      kCellKinds[in.ConsumeIntegralInRange<std::size_t>(0, std::size(kCellKinds) - 1)];
    const int n = in.ConsumeIntegralInRange<int>(0, 15) == 0 ? in.ConsumeIntegralInRange<int>(0, 12)
                                                             : kind.points;
    ids.resize(n);
    // A hexahedron on consecutive lattice corners most of the time, so
    // that some cells have volume; otherwise any ids.
    const vtkIdType base = np > 0 ? in.ConsumeIntegralInRange<vtkIdType>(0, np - 1) : 0;
    const vtkIdType corner[8] = { 0, 1, 5, 4, 16, 17, 21, 20 };
    for (int k = 0; k < n; ++k)
      ids[k] = in.ConsumeBool() && k < 8 ? base + corner[k] : anyPointId(in, np);
    ug->InsertNextCell(kind.type, n, ids.data());
  }
  addAttributes(in, ug);
  return ug;
}

vtkSmartPointer<vtkDataObject> imageData(FuzzedDataProvider& in)
{
  const std::array<int, 3> d = anyDims(in);
  vtkNew<vtkImageData> im;
  im->SetDimensions(d[0], d[1], d[2]);
  // Zero or negative spacing makes degenerate or mirrored cells.
  im->SetSpacing(in.ConsumeBool() ? 1.0 : anyValue(in, 2), in.ConsumeBool() ? 1.0 : anyValue(in, 2),
    in.ConsumeBool() ? 1.0 : anyValue(in, 2));
  im->SetOrigin(anyValue(in, 3), anyValue(in, 3), anyValue(in, 3));
  addAttributes(in, im);
  return im;
}

/// Coordinates along one axis: increasing mostly, anything sometimes.
vtkSmartPointer<vtkDoubleArray> axis(FuzzedDataProvider& in, int n)
{
  vtkNew<vtkDoubleArray> a;
  a->SetNumberOfTuples(n);
  double x = anyValue(in, 2);
  for (int i = 0; i < n; ++i)
  {
    a->SetValue(i, x);
    x = in.ConsumeIntegralInRange<int>(0, 7) == 0
          ? anyValue(in, 2)
          : x + in.ConsumeFloatingPointInRange<double>(0, 1);
  }
  return a;
}

vtkSmartPointer<vtkDataObject> rectilinearGrid(FuzzedDataProvider& in)
{
  const std::array<int, 3> d = anyDims(in);
  vtkNew<vtkRectilinearGrid> rg;
  rg->SetDimensions(d[0], d[1], d[2]);
  // Coordinate arrays shorter or longer than the dimensions now and then.
  rg->SetXCoordinates(axis(in, static_cast<int>(std::max<vtkIdType>(1, tupleCount(in, d[0])))));
  rg->SetYCoordinates(axis(in, static_cast<int>(std::max<vtkIdType>(1, tupleCount(in, d[1])))));
  rg->SetZCoordinates(axis(in, static_cast<int>(std::max<vtkIdType>(1, tupleCount(in, d[2])))));
  addAttributes(in, rg);
  return rg;
}

/// A polygonal block: an embedded surface to the adapter, with polygons,
/// strips, vertices and lines, colours and normals right or wrong.
vtkSmartPointer<vtkPolyData> polyData(FuzzedDataProvider& in)
{
  vtkNew<vtkPolyData> pd;
  vtkNew<vtkPoints> pts;
  const int np = in.ConsumeIntegralInRange<int>(0, 32);
  for (int p = 0; p < np; ++p)
  {
    const std::array<double, 3> x = latticePoint(in, p % 4, p / 4 % 4, p / 16);
    pts->InsertNextPoint(x.data());
  }
  pd->SetPoints(pts);
  vtkNew<vtkCellArray> polys, strips, verts, lines;
  std::vector<vtkIdType> ids;
  for (int c = in.ConsumeIntegralInRange<int>(0, 12); c > 0; --c)
  {
    const int kind = in.ConsumeIntegralInRange<int>(0, 3);
    ids.resize(in.ConsumeIntegralInRange<int>(kind == 2 ? 1 : 0, kind < 2 ? 6 : 2));
    for (vtkIdType& id : ids)
      id = anyPointId(in, np);
    vtkCellArray* to[] = { polys, strips, verts, lines };
    to[kind]->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  pd->SetPolys(polys);
  pd->SetStrips(strips);
  pd->SetVerts(verts);
  pd->SetLines(lines);
  if (in.ConsumeBool())
  {
    vtkNew<vtkUnsignedCharArray> colours;
    colours->SetNumberOfComponents(in.ConsumeIntegralInRange<int>(1, 4));
    colours->SetNumberOfTuples(tupleCount(in, np));
    for (vtkIdType i = 0; i < colours->GetNumberOfValues(); ++i)
      colours->SetValue(i, in.ConsumeIntegral<unsigned char>());
    pd->GetPointData()->SetScalars(colours);
  }
  if (in.ConsumeBool())
    pd->GetPointData()->SetNormals(numericArray(in, "Normals", 3, tupleCount(in, np)));
  return pd;
}

/// What the mapper cannot volume render and must skip by name.
vtkSmartPointer<vtkDataObject> table(FuzzedDataProvider& in)
{
  vtkNew<vtkTable> t;
  t->AddColumn(numericArray(in, "s", 1, in.ConsumeIntegralInRange<int>(0, 4)));
  return t;
}

vtkSmartPointer<vtkDataObject> anyLeaf(FuzzedDataProvider& in)
{
  switch (in.ConsumeIntegralInRange<int>(0, 5))
  {
    case 0:
      return structuredGrid(in);
    case 1:
      return unstructuredGrid(in);
    case 2:
      return imageData(in);
    case 3:
      return rectilinearGrid(in);
    case 4:
      return polyData(in);
    default:
      return table(in);
  }
}

/// A multiblock tree: leaves, null blocks, empty and nested multiblocks,
/// some with names (which messages quote).
vtkSmartPointer<vtkMultiBlockDataSet> multiBlock(FuzzedDataProvider& in, int depth)
{
  vtkNew<vtkMultiBlockDataSet> mb;
  const unsigned n = in.ConsumeIntegralInRange<unsigned>(0, 4);
  mb->SetNumberOfBlocks(n);
  for (unsigned b = 0; b < n; ++b)
  {
    switch (in.ConsumeIntegralInRange<int>(0, 7))
    {
      case 0:
        break; // a null block
      case 1:
        if (depth < 2)
          mb->SetBlock(b, multiBlock(in, depth + 1));
        break;
      default:
        mb->SetBlock(b, anyLeaf(in));
    }
    if (in.ConsumeBool())
      mb->GetMetaData(b)->Set(vtkCompositeDataSet::NAME(), in.ConsumeBool() ? "Zone" : "");
  }
  return mb;
}

vtkScanlineSceneBuilder::Selection anySelection(FuzzedDataProvider& in)
{
  vtkScanlineSceneBuilder::Selection sel;
  // VTK_SCALAR_MODE_DEFAULT .. USE_FIELD_DATA.
  sel.scalarMode = in.ConsumeIntegralInRange<int>(0, 5);
  const int name = in.ConsumeIntegralInRange<int>(0, 5);
  sel.arrayName =
    name < 4 ? kArrayNames[name] : (name == 4 ? vtkDataSetAttributes::GhostArrayName() : "missing");
  // By name when there is one (VTK_GET_ARRAY_BY_NAME), else by id.
  sel.arrayAccessMode = sel.arrayName.empty() ? 0 : 1;
  sel.arrayId = in.ConsumeIntegralInRange<int>(-1, 3);
  sel.geometryOnly = in.ConsumeIntegralInRange<int>(0, 7) == 0;
  sel.quadSplit = in.ConsumeBool() ? 2 : 4;
  sel.component = in.ConsumeIntegralInRange<int>(-1, 3);
  sel.dependentComponents = in.ConsumeBool();
  if (in.ConsumeIntegralInRange<int>(0, 3) == 0)
    sel.opacityArrayName = in.ConsumeBool() ? "opacity" : (in.ConsumeBool() ? "s" : "missing");
  sel.opacityComponent = in.ConsumeIntegralInRange<int>(-1, 4);
  return sel;
}

/// Every grid the builder made must be one the renderer can take: scalars
/// (and any colour field) one per point or per cell, cell sizes one per
/// cell, and faces whose vertices are points and whose cells are cells.
void checkGrids(const vtkScanlineSceneBuilder* builder)
{
  const std::vector<slv::Grid>& grids = builder->GetGrids();
  if (builder->GetSources().size() != grids.size() || builder->GetKeys().size() != grids.size() ||
      builder->GetNumberOfInputGrids() > grids.size())
    fail("the builder's sources, keys or input grid count disagree with its grids");
  for (const slv::Grid& g : grids)
  {
    const std::size_t cells = g.numberOfCells();
    const std::size_t expected = g.cellScalars ? cells : g.points.size();
    if (g.scalars.size() != expected)
      fail(g.name + ": " + std::to_string(g.scalars.size()) + " scalars for " +
           std::to_string(expected) + (g.cellScalars ? " cells" : " points"));
    if (g.hasColourField() && g.colourField.size() != expected)
      fail(g.name + ": colour field of " + std::to_string(g.colourField.size()) + " values for " +
           std::to_string(expected));
    if (!g.gradients.empty() && g.gradients.size() != g.points.size())
      fail(g.name + ": gradients not one per point");
    if (!g.faces)
      fail(g.name + ": no face set");
    if (g.surface && cells != 0)
      fail(g.name + ": a surface with cells");
    if (cells >= static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
      fail(g.name + ": more cells than a face can name");
    slv::Face f;
    for (std::size_t id = 0; id < g.faces->size(); ++id)
    {
      if (!g.faces->face(id, f))
        continue;
      for (std::uint32_t v : f.v)
        if (v >= g.points.size())
          fail(g.name + ": face " + std::to_string(id) + " has vertex " + std::to_string(v) +
               " of " + std::to_string(g.points.size()) + " points");
      for (std::int32_t c : { f.cellPos, f.cellNeg })
        if (c < -1 || c >= static_cast<std::int64_t>(cells))
          fail(g.name + ": face " + std::to_string(id) + " names cell " + std::to_string(c) +
               " of " + std::to_string(cells));
    }
  }
}

/// A view of the scene from any direction, a transfer function and settings
/// from the bytes, rendered small; every pixel must be finite in [0, 1].
void renderAndCheck(FuzzedDataProvider& in, const std::vector<const slv::Grid*>& grids,
  const double* bounds, const slv::KdTree* tree, const char* what)
{
  if (grids.empty())
    return;
  slv::Vec3 centre{ 0, 0, 0 };
  double radius = 1;
  if (bounds[0] <= bounds[1] && bounds[2] <= bounds[3] && bounds[4] <= bounds[5])
  {
    centre = { (bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2,
      (bounds[4] + bounds[5]) / 2 };
    radius = std::hypot(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4]);
    if (!std::isfinite(radius) || !(radius > 0))
      radius = 1;
  }
  slv::Camera cam;
  cam.focalPoint = centre;
  const slv::Vec3 dir{ in.ConsumeFloatingPointInRange<double>(-1, 1),
    in.ConsumeFloatingPointInRange<double>(-1, 1), in.ConsumeFloatingPointInRange<double>(-1, 1) };
  cam.position =
    centre + (3 * radius) * (dir.x == 0 && dir.y == 0 && dir.z == 0 ? slv::Vec3{ 0, 0, 1 } : dir);
  cam.viewUp = in.ConsumeBool() ? slv::Vec3{ 0, 1, 0 } : slv::Vec3{ 1, 0, 0 };
  cam.parallel = in.ConsumeBool();
  cam.parallelScale = radius;
  const int w = in.ConsumeIntegralInRange<int>(1, 16), h = in.ConsumeIntegralInRange<int>(1, 16);
  const slv::ScreenTransform xf(cam, w, h, w, h, centre);
  if (!xf.valid())
    return; // the mapper refuses such a camera (e.g. view-up along the view)

  const int samples = in.ConsumeIntegralInRange<int>(2, 6);
  std::vector<float> rgb(3 * samples), alpha(samples);
  for (float& v : rgb)
    v = in.ConsumeFloatingPointInRange<float>(0, 1);
  for (float& v : alpha)
    v = in.ConsumeFloatingPointInRange<float>(0, 4);
  const double lo = in.ConsumeFloatingPointInRange<double>(-2, 2);
  const double hi = lo + in.ConsumeFloatingPointInRange<double>(0.01, 4);
  slv::TransferTable tf = slv::TransferTable::fromSamples(
    lo, hi, rgb.data(), alpha.data(), samples, in.ConsumeFloatingPointInRange<double>(0.1, 2));
  if (in.ConsumeBool())
    tf.setNan(1, 0, 0, in.ConsumeFloatingPointInRange<double>(0, 1));

  slv::RenderSettings rs;
  rs.threads = 1;
  rs.overlap = static_cast<slv::OverlapPolicy>(in.ConsumeIntegralInRange<int>(0, 2));
  rs.integration = static_cast<slv::IntegrationMethod>(in.ConsumeIntegralInRange<int>(0, 2));
  rs.subdivisions = in.ConsumeIntegralInRange<int>(1, 4);
  rs.blend = static_cast<slv::BlendMode>(in.ConsumeIntegralInRange<int>(0, 6));
  if (rs.blend == slv::BlendMode::Isosurface)
    rs.isoValues = { in.ConsumeFloatingPointInRange<double>(-2, 2) };
  if (in.ConsumeBool())
  {
    // The restrict box: what the k-d tree culls against.
    rs.crop = true;
    for (int a = 0; a < 3; ++a)
    {
      const double l = bounds[2 * a], u = bounds[2 * a + 1];
      const double mid = std::isfinite(l) && std::isfinite(u) && l <= u ? (l + u) / 2 : 0;
      rs.cropBox.lo[a] = mid - in.ConsumeFloatingPointInRange<double>(0, radius);
      rs.cropBox.hi[a] = mid + in.ConsumeFloatingPointInRange<double>(0, radius);
    }
  }
  rs.tree = tree;

  slv::Image img;
  slv::RenderStats stats;
  slv::Renderer().render(grids, xf, tf, rs, nullptr, img, stats);
  if (stats.outOfMemory || stats.tooManyTriangles)
    return;
  if (img.width != w || img.height != h || img.rgba.size() != 4 * std::size_t(w) * h)
    fail(std::string(what) + ": image " + std::to_string(img.width) + " x " +
         std::to_string(img.height) + " for a " + std::to_string(w) + " x " + std::to_string(h) +
         " view");
  for (float v : img.rgba)
    if (!(v >= 0 && v <= 1))
      fail(std::string(what) + ": pixel value " + std::to_string(v) + " outside [0, 1]");
}

/// A tree that Read accepted must cull without harm: every range it selects
/// lies in its id array and names one of its nodes.
void checkTree(FuzzedDataProvider& in, const slv::KdTree& tree)
{
  slv::Box box;
  for (int a = 0; a < 3; ++a)
  {
    const double l = anyValue(in, 4), u = anyValue(in, 4);
    box.lo[a] = std::fmin(l, u);
    box.hi[a] = std::fmax(l, u);
  }
  std::vector<slv::KdTree::Range> ranges;
  tree.select([&box](const slv::KdNode& n) { return slv::KdTree::boxTest(n, box); }, ranges);
  for (const slv::KdTree::Range& r : ranges)
    if (r.begin > r.end || r.end > tree.ids().size() || r.node < 0 ||
        static_cast<std::size_t>(r.node) >= tree.nodes().size())
      fail("a read k-d tree selected the range [" + std::to_string(r.begin) + ", " +
           std::to_string(r.end) + ") of node " + std::to_string(r.node) + " (" +
           std::to_string(tree.ids().size()) + " ids, " + std::to_string(tree.nodes().size()) +
           " nodes)");
  for (std::uint32_t id : tree.ids())
    if (id >= tree.elementCount())
      fail("a read k-d tree holds id " + std::to_string(id) + " of " +
           std::to_string(tree.elementCount()));
}

/// Read, then (if it is accepted) cull and render the scene with the tree.
void readAndUse(FuzzedDataProvider& in, vtkFieldData* fd,
  const std::vector<const slv::Grid*>& grids, const double* bounds, const char* what)
{
  vtkScanlineKdTreeArrays::Contents c;
  std::string why;
  if (!vtkScanlineKdTreeArrays::Read(fd, c, why))
  {
    if (why.empty())
      fail(std::string(what) + ": Read refused the tree without a reason");
    return;
  }
  checkTree(in, c.tree);
  renderAndCheck(in, grids, bounds, &c.tree, what);
}

/// A value for an index column: mostly a small valid-looking index, else
/// what a corrupt or hostile file could hold.
double anyIndex(FuzzedDataProvider& in, int count)
{
  switch (in.ConsumeIntegralInRange<int>(0, 11))
  {
    case 0:
      return std::numeric_limits<double>::quiet_NaN();
    case 1:
      return 4294967295.0;
    case 2:
      return 2147483648.0;
    case 3:
      return -1;
    case 4:
      return 0.5;
    case 5:
      return anyValue(in, 1e12);
    default:
      return in.ConsumeIntegralInRange<int>(-1, count + 1);
  }
}

/// The tree's arrays made straight from the bytes: right or wrong types,
/// component counts, sizes, indices and values.
vtkSmartPointer<vtkFieldData> treeArraysFromBytes(FuzzedDataProvider& in)
{
  vtkNew<vtkFieldData> fd;
  const int nodes = in.ConsumeIntegralInRange<int>(0, 7);
  const int ids = in.ConsumeIntegralInRange<int>(0, 24);
  if (in.ConsumeIntegralInRange<int>(0, 15) != 0)
  {
    vtkSmartPointer<vtkDataArray> n;
    n.TakeReference(in.ConsumeIntegralInRange<int>(0, 15) == 0
                      ? static_cast<vtkDataArray*>(vtkFloatArray::New())
                      : static_cast<vtkDataArray*>(vtkDoubleArray::New()));
    n->SetName("ScanlineKdTree.Nodes");
    const int nc =
      in.ConsumeIntegralInRange<int>(0, 15) == 0 ? in.ConsumeIntegralInRange<int>(1, 40) : 36;
    n->SetNumberOfComponents(nc);
    n->SetNumberOfTuples(nodes);
    for (int t = 0; t < nodes; ++t)
      for (int k = 0; k < nc; ++k)
        n->SetComponent(t, k,
          k >= 30 ? anyIndex(in, k < 33 ? ids : nodes)
                  : (k % 2 == 0 ? -1 : 1) * in.ConsumeFloatingPointInRange<double>(0, 8));
    fd->AddArray(n);
  }
  if (in.ConsumeIntegralInRange<int>(0, 15) != 0)
  {
    const int count =
      std::max(0, ids + (in.ConsumeBool() ? 0 : in.ConsumeIntegralInRange<int>(-2, 2)));
    if (in.ConsumeIntegralInRange<int>(0, 15) == 0)
    {
      fd->AddArray(numericArray(in, "ScanlineKdTree.Ids", 1, count));
    }
    else
    {
      vtkNew<vtkTypeUInt32Array> a;
      a->SetName("ScanlineKdTree.Ids");
      a->SetNumberOfComponents(in.ConsumeIntegralInRange<int>(0, 15) == 0 ? 2 : 1);
      a->SetNumberOfTuples(count);
      for (vtkIdType v = 0; v < a->GetNumberOfValues(); ++v)
        a->SetValue(v, in.ConsumeBool() ? in.ConsumeIntegralInRange<std::uint32_t>(0, ids)
                                        : in.ConsumeIntegral<std::uint32_t>());
      fd->AddArray(a);
    }
  }
  if (in.ConsumeIntegralInRange<int>(0, 15) != 0)
  {
    vtkNew<vtkTypeUInt64Array> a;
    a->SetName("ScanlineKdTree.GridSignatures");
    a->SetNumberOfTuples(in.ConsumeIntegralInRange<int>(0, 3));
    for (vtkIdType v = 0; v < a->GetNumberOfValues(); ++v)
      a->SetValue(v, in.ConsumeIntegral<std::uint64_t>());
    fd->AddArray(a);
  }
  if (in.ConsumeIntegralInRange<int>(0, 15) != 0)
  {
    vtkNew<vtkDoubleArray> a; // version, element count, leaf threshold
    a->SetName("ScanlineKdTree.Info");
    a->SetNumberOfTuples(
      in.ConsumeIntegralInRange<int>(0, 15) == 0 ? in.ConsumeIntegralInRange<int>(0, 4) : 3);
    for (vtkIdType v = 0; v < a->GetNumberOfTuples(); ++v)
      a->SetValue(v, v == 0 && in.ConsumeBool() ? 3 : anyIndex(in, ids));
    fd->AddArray(a);
  }
  for (int k = in.ConsumeIntegralInRange<int>(0, 2); k > 0; --k)
  {
    vtkNew<vtkFloatArray> a;
    a->SetName(in.ConsumeBool() ? "ScanlineKdTree.PointField.s" : "ScanlineKdTree.CellField.s");
    a->SetNumberOfComponents(
      in.ConsumeIntegralInRange<int>(0, 7) == 0 ? in.ConsumeIntegralInRange<int>(1, 10) : 9);
    a->SetNumberOfTuples(tupleCount(in, nodes));
    for (vtkIdType v = 0; v < a->GetNumberOfValues(); ++v)
      a->SetValue(v, static_cast<float>(anyValue(in, 2)));
    fd->AddArray(a);
  }
  return fd;
}

/// Changes a real tree's arrays a little: a value, a size, a type, or an
/// array gone. Integer arrays get integer values (see numericArray).
void damage(FuzzedDataProvider& in, vtkFieldData* fd)
{
  for (int times = in.ConsumeIntegralInRange<int>(1, 4); times > 0 && fd->GetNumberOfArrays() > 0;
       --times)
  {
    const int index = in.ConsumeIntegralInRange<int>(0, fd->GetNumberOfArrays() - 1);
    vtkDataArray* a = fd->GetArray(index);
    if (!a)
      continue;
    const vtkIdType values = a->GetNumberOfValues();
    switch (in.ConsumeIntegralInRange<int>(0, 4))
    {
      case 0: // resize, filling any new values
      {
        const vtkIdType before = a->GetNumberOfTuples();
        a->SetNumberOfTuples(
          std::max<vtkIdType>(0, before + in.ConsumeIntegralInRange<int>(-3, 3)));
        for (vtkIdType v = before * a->GetNumberOfComponents(); v < a->GetNumberOfValues(); ++v)
          a->SetComponent(
            v / a->GetNumberOfComponents(), static_cast<int>(v % a->GetNumberOfComponents()), 0);
        break;
      }
      case 1: // the same values as another type
      {
        vtkSmartPointer<vtkDataArray> other;
        other.TakeReference(in.ConsumeBool() ? static_cast<vtkDataArray*>(vtkFloatArray::New())
                                             : static_cast<vtkDataArray*>(vtkIntArray::New()));
        vtkNew<vtkDoubleArray> copy; // doubles convert to float without undefined behaviour
        copy->DeepCopy(a);
        other->SetNumberOfComponents(copy->GetNumberOfComponents());
        other->SetNumberOfTuples(copy->GetNumberOfTuples());
        for (vtkIdType v = 0; v < copy->GetNumberOfValues(); ++v)
        {
          const double x = copy->GetValue(v);
          other->SetComponent(v / copy->GetNumberOfComponents(),
            static_cast<int>(v % copy->GetNumberOfComponents()),
            other->IsA("vtkIntArray") ? (x >= -1e9 && x <= 1e9 ? std::floor(x) : 0) : x);
        }
        other->SetName(a->GetName());
        fd->RemoveArray(index);
        fd->AddArray(other);
        break;
      }
      case 2:
        fd->RemoveArray(index);
        break;
      default: // one value changed
      {
        if (values == 0)
          break;
        const vtkIdType v = in.ConsumeIntegralInRange<vtkIdType>(0, values - 1);
        const int nc = a->GetNumberOfComponents();
        if (auto* u32 = vtkTypeUInt32Array::SafeDownCast(a))
          u32->SetValue(
            v, in.ConsumeBool() ? u32->GetValue(v) + 1 : in.ConsumeIntegral<std::uint32_t>());
        else if (auto* u64 = vtkTypeUInt64Array::SafeDownCast(a))
          u64->SetValue(v, in.ConsumeIntegral<std::uint64_t>());
        else if (auto* d = vtkDoubleArray::SafeDownCast(a))
          d->SetValue(v, in.ConsumeBool() ? d->GetValue(v) + in.ConsumeIntegralInRange<int>(-2, 2)
                                          : anyIndex(in, static_cast<int>(a->GetNumberOfTuples())));
        else if (auto* f = vtkFloatArray::SafeDownCast(a))
          f->SetValue(v, static_cast<float>(anyValue(in, 2)));
        else
          a->SetComponent(
            v / nc, static_cast<int>(v % nc), in.ConsumeIntegralInRange<int>(-2, 100));
      }
    }
  }
}

std::vector<const slv::Grid*> pointers(const std::vector<slv::Grid>& grids)
{
  std::vector<const slv::Grid*> out;
  for (const slv::Grid& g : grids)
    out.push_back(&g);
  return out;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  installQuietOutput();
  FuzzedDataProvider in(data, size);

  // 1. The input: mostly a multiblock tree, sometimes a single block; and
  // sometimes a second input of surfaces.
  vtkSmartPointer<vtkDataObject> input;
  if (in.ConsumeIntegralInRange<int>(0, 3) == 0)
    input = anyLeaf(in);
  else
    input = multiBlock(in, 0);
  vtkSmartPointer<vtkDataObject> surfaces;
  if (in.ConsumeIntegralInRange<int>(0, 5) == 0)
    surfaces = polyData(in);
  const vtkScanlineSceneBuilder::Selection sel = anySelection(in);
  // The volume's matrix: identity, or an invertible scale and translation.
  double matrix[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  const bool transformed = in.ConsumeIntegralInRange<int>(0, 5) == 0;
  if (transformed)
    for (int k = 0; k < 3; ++k)
    {
      matrix[5 * k] = (in.ConsumeBool() ? 1 : -1) * in.ConsumeFloatingPointInRange<double>(0.1, 4);
      matrix[4 * k + 3] = in.ConsumeFloatingPointInRange<double>(-4, 4);
    }

  // 2. The scene builder; its grids must be consistent.
  vtkNew<vtkObject> owner; // the messages' source, as the mapper is
  vtkNew<vtkScanlineSceneBuilder> builder;
  builder->SetQuietEmptyBlocks(in.ConsumeBool());
  const std::size_t built =
    builder->Build(input, sel, owner, surfaces, transformed ? matrix : nullptr);
  if (built != builder->GetGrids().size())
    fail("Build returned " + std::to_string(built) + " for " +
         std::to_string(builder->GetGrids().size()) + " grids");
  checkGrids(builder);

  // 3. The core renders what was built.
  const std::vector<const slv::Grid*> grids = pointers(builder->GetGrids());
  renderAndCheck(in, grids, builder->GetBounds(), nullptr, "the scene");

  // 4a. Tree arrays straight from the bytes, on the scene just built.
  {
    vtkSmartPointer<vtkFieldData> fd = treeArraysFromBytes(in);
    readAndUse(in, fd, grids, builder->GetBounds(), "a tree from the bytes");
  }

  // 5. The k-d tree filter on the same input, and the scene the mapper
  // makes of its output (which reads and checks the attached tree).
  vtkNew<vtkScanlineKdTreeFilter> filter;
  filter->SetLeafThreshold(in.ConsumeIntegralInRange<int>(1, 64));
  filter->SetMaxDepth(in.ConsumeIntegralInRange<int>(1, 24));
  filter->SetQuadSplit(sel.quadSplit);
  filter->SetInputData(input);
  filter->Update();
  vtkDataObject* withTree = filter->GetOutputDataObject(0);
  if (!withTree)
    fail("the k-d tree filter gave no output");
  vtkNew<vtkScanlineScene> scene;
  std::array<double, 16> m;
  std::copy(matrix, matrix + 16, m.begin());
  scene->Update(withTree, surfaces, sel, true, m, owner);
  checkGrids(scene->GetBuilder());
  renderAndCheck(in, scene->GetGrids(), scene->GetBuilder()->GetBounds(),
    scene->GetTreeUsable() ? &scene->GetTree().tree : nullptr, "the scene with its k-d tree");

  // 4b. The filter's tree with some of its arrays changed.
  if (vtkScanlineKdTreeArrays::Present(withTree->GetFieldData()))
  {
    vtkNew<vtkFieldData> fd;
    fd->DeepCopy(withTree->GetFieldData());
    damage(in, fd);
    readAndUse(in, fd, scene->GetGrids(), scene->GetBuilder()->GetBounds(), "a damaged tree");
  }
  return 0;
}
