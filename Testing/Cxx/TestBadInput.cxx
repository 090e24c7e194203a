// Bad, degenerate and absurd input: every case must warn or fail with an
// error that names the block, must not crash or read out of bounds (these
// tests also run under ASan/UBSan), and must not produce a silently wrong
// image: the image is empty, or equals the render of the valid part alone.
#include "ScanlineTestUtil.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataSetAttributes.h>
#include <vtkFloatArray.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkMath.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRectilinearGrid.h>
#include <vtkSphereSource.h>
#include <vtkStringArray.h>
#include <vtkStructuredGrid.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <limits>

using namespace slvt;

namespace
{
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();
constexpr int kSize = 24;

double field(const double p[3])
{
  return 0.6 + 0.4 * std::sin(2 * p[0]) * std::cos(1.5 * p[1]) + 0.2 * p[2];
}

/// n^3 points on [-0.5, 0.5]^3, gently warped, point scalars "s".
vtkSmartPointer<vtkStructuredGrid> grid(int n, double shift = 0)
{
  auto sg = vtkSmartPointer<vtkStructuredGrid>::New();
  sg->SetDimensions(n, n, n);
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> s;
  s->SetName("s");
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        double p[3] = { -0.5 + double(i) / (n - 1) + shift, -0.5 + double(j) / (n - 1),
          -0.5 + double(k) / (n - 1) };
        p[0] += 0.08 * std::sin(3 * p[1]);
        pts->InsertNextPoint(p);
        s->InsertNextValue(field(p));
      }
  sg->SetPoints(pts);
  sg->GetPointData()->AddArray(s);
  return sg;
}

/// The same cells as hexahedra of a vtkUnstructuredGrid (same point ids).
vtkSmartPointer<vtkUnstructuredGrid> toHexahedra(vtkStructuredGrid* sg)
{
  int d[3];
  sg->GetDimensions(d);
  auto ug = vtkSmartPointer<vtkUnstructuredGrid>::New();
  ug->SetPoints(sg->GetPoints());
  ug->GetPointData()->ShallowCopy(sg->GetPointData());
  auto id = [&](int i, int j, int k)
  { return vtkIdType(i) + d[0] * (vtkIdType(j) + d[1] * vtkIdType(k)); };
  for (int k = 0; k + 1 < d[2]; ++k)
    for (int j = 0; j + 1 < d[1]; ++j)
      for (int i = 0; i + 1 < d[0]; ++i)
      {
        const vtkIdType h[8] = { id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
          id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1) };
        ug->InsertNextCell(VTK_HEXAHEDRON, 8, h);
      }
  return ug;
}

vtkSmartPointer<vtkDoubleArray> scalarsOf(vtkPoints* pts)
{
  auto s = vtkSmartPointer<vtkDoubleArray>::New();
  s->SetName("s");
  for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i)
  {
    double p[3];
    pts->GetPoint(i, p);
    s->InsertNextValue(field(p));
  }
  return s;
}

/// An unstructured grid over the given points (scalars "s" from field()).
vtkSmartPointer<vtkUnstructuredGrid> cells(const std::vector<std::array<double, 3>>& points,
  const std::vector<std::pair<int, std::vector<vtkIdType>>>& list)
{
  auto ug = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  for (const auto& p : points)
    pts->InsertNextPoint(p.data());
  ug->SetPoints(pts);
  ug->GetPointData()->AddArray(scalarsOf(pts));
  for (const auto& c : list)
    ug->InsertNextCell(c.first, static_cast<vtkIdType>(c.second.size()), c.second.data());
  return ug;
}

const std::vector<std::array<double, 3>> kTetPoints = { { { -0.5, -0.4, -0.3 } },
  { { 0.5, -0.4, -0.2 } }, { { 0.0, 0.5, -0.4 } }, { { 0.05, 0.0, 0.5 } } };

vtkSmartPointer<vtkVolumeProperty> property()
{
  return rampProperty(0.0, 1.2, 0.8, 0.4);
}

/// A render with a fixed perspective camera on [-0.5, 0.5]^3 and observers
/// for errors and warnings (added before anything can emit them).
struct Case
{
  Render r;
  vtkNew<MessageCounter> messages;
  explicit Case(const char* array = "s", bool cellData = false)
  {
    r.mapper->AddObserver(vtkCommand::ErrorEvent, messages);
    r.mapper->AddObserver(vtkCommand::WarningEvent, messages);
    if (array)
      r.mapper->SelectScalarArray(array);
    if (cellData)
      r.mapper->SetScalarModeToUseCellFieldData();
    else
      r.mapper->SetScalarModeToUsePointFieldData();
    vtkCamera* cam = r.renderer->GetActiveCamera();
    cam->SetPosition(1.4, 1.1, 2.4);
    cam->SetFocalPoint(0, 0, 0);
    cam->SetViewUp(0, 1, 0);
    cam->SetViewAngle(35);
  }
  std::vector<float> run(
    vtkDataObject* data, vtkVolumeProperty* prop = nullptr, int w = kSize, int h = kSize)
  {
    auto p = prop ? vtkSmartPointer<vtkVolumeProperty>(prop) : property();
    return r.run(data, p, w, h);
  }
  bool mentions(const char* what) const { return messages->text.find(what) != std::string::npos; }
};

bool allFinite(const std::vector<float>& img)
{
  return std::all_of(img.begin(), img.end(), [](float v) { return std::isfinite(v); });
}

double maxAlpha(const std::vector<float>& img)
{
  double m = 0;
  for (std::size_t k = 3; k < img.size(); k += 4)
    m = std::max(m, double(img[k]));
  return m;
}

int visiblePixels(const std::vector<float>& img)
{
  int n = 0;
  for (std::size_t k = 3; k < img.size(); k += 4)
    n += img[k] > 1e-3f;
  return n;
}

/// The reference image for the case's camera (point scalars "s").
std::vector<double> reference(Case& c, vtkDataObject* data, vtkVolumeProperty* prop, int w = kSize,
  int h = kSize, const char* array = "s", bool cellData = false)
{
  slvref::Options opt;
  opt.arrayName = array;
  opt.cellData = cellData;
  return slvref::Render(data, prop, c.r.renderer->GetActiveCamera(), w, h, opt);
}

/// Render of `valid` alone, with a fresh mapper and the same camera.
std::vector<float> alone(vtkDataObject* valid, const char* array = "s", bool cellData = false)
{
  Case c(array, cellData);
  auto img = c.run(valid);
  EXPECT_EQ(c.messages->errors + c.messages->warnings, 0) << c.messages->text;
  EXPECT_GT(visiblePixels(img), 50) << "the valid part must be visible";
  return img;
}

/// Copy of `g` with a cell ghost array that hides `hidden` cells.
template<class T>
vtkSmartPointer<T> hideCells(T* g, const std::vector<vtkIdType>& hidden)
{
  auto c = vtkSmartPointer<T>::New();
  c->DeepCopy(g);
  vtkNew<vtkUnsignedCharArray> ghosts;
  ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
  ghosts->SetNumberOfTuples(c->GetNumberOfCells());
  ghosts->FillValue(0);
  for (vtkIdType id : hidden)
    ghosts->SetValue(id, vtkDataSetAttributes::HIDDENCELL);
  c->GetCellData()->AddArray(ghosts);
  return c;
}

/// Cells of ds that use point `pid`.
std::vector<vtkIdType> cellsOfPoint(vtkDataSet* ds, vtkIdType pid)
{
  std::vector<vtkIdType> out;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < ds->GetNumberOfCells(); ++c)
  {
    ds->GetCellPoints(c, ids);
    if (ids->IsId(pid) >= 0)
      out.push_back(c);
  }
  return out;
}
} // namespace

// Messages name a block of a composite input by its composite (flat) index,
// ParaView's "Block ID": the root is 0, so the first child of a
// vtkMultiBlockDataSet is "block 1"; a plain dataset is "block 0".

// ------------------------------------------------------------ empty input

TEST(BadInput, EmptyMultiBlock)
{
  vtkNew<vtkMultiBlockDataSet> mb;
  Case c;
  vtkNew<vtkImageData> out;
  c.r.mapper->SetInputDataObject(mb);
  c.r.volume->SetProperty(property());
  EXPECT_FALSE(c.r.mapper->RenderToImage(c.r.renderer, c.r.volume, kSize, kSize, out));
  // The header: "Returns false (with an error) if nothing could be rendered."
  EXPECT_GE(c.messages->errors + c.messages->warnings, 1) << "an empty input must be reported";
  EXPECT_EQ(c.r.mapper->GetNumberOfGrids(), 0);

  // Blocks that are all null pointers are empty too.
  vtkNew<vtkMultiBlockDataSet> nulls;
  nulls->SetNumberOfBlocks(3);
  Case d;
  EXPECT_TRUE(d.run(nulls).empty());
  EXPECT_GE(d.messages->errors + d.messages->warnings, 1);
}

TEST(BadInput, EmptyUnstructuredBlockBesideAValidBlock)
{
  auto valid = grid(5);
  vtkNew<vtkUnstructuredGrid> empty;
  vtkNew<vtkMultiBlockDataSet> mb;
  mb->SetBlock(0, empty);
  mb->SetBlock(1, valid);
  Case c;
  const auto img = c.run(mb);
  EXPECT_EQ(c.messages->errors, 0) << c.messages->text;
  EXPECT_EQ(c.messages->warnings, 1) << c.messages->text;
  EXPECT_TRUE(c.mentions("block 1")) << c.messages->text;
  EXPECT_TRUE(c.mentions("empty")) << c.messages->text;
  EXPECT_EQ(c.r.mapper->GetNumberOfGrids(), 1);
  EXPECT_LT(maxDiff(img, alone(valid)), 1e-6);

  // An empty grid alone: nothing to render, reported.
  Case e;
  EXPECT_TRUE(e.run(empty).empty());
  EXPECT_GE(e.messages->errors + e.messages->warnings, 1);
  EXPECT_TRUE(e.mentions("block 0")) << e.messages->text;
}

// ------------------------------------------------------------ arrays

TEST(BadInput, MissingArrayName)
{
  auto g = grid(5);
  Case c("no_such_array");
  EXPECT_TRUE(c.run(g).empty()) << "nothing to render: RenderToImage must fail";
  EXPECT_EQ(c.messages->errors, 2)
    << "the block's error, then RenderToImage's: " << c.messages->text;
  EXPECT_TRUE(c.mentions("block 0")) << c.messages->text;
  EXPECT_TRUE(c.mentions("no_such_array")) << c.messages->text;

  // Beside blocks that have it (a partial array, common in multiblock
  // CFD data: a solid zone without the flow's variables): those render, and
  // one warning names every block without it.
  vtkNew<vtkMultiBlockDataSet> mb;
  mb->SetBlock(0, g);
  for (int b = 1; b < 8; ++b)
  {
    auto other = grid(4, 1.2 + b);
    other->GetPointData()->GetArray("s")->SetName("t");
    mb->SetBlock(b, other);
  }
  Case d;
  const auto img = d.run(mb);
  EXPECT_EQ(d.messages->errors, 0) << d.messages->text;
  EXPECT_EQ(d.messages->warnings, 1) << d.messages->text;
  EXPECT_TRUE(d.mentions("7 of 8 blocks have no array 's'")) << d.messages->text;
  EXPECT_TRUE(d.mentions("block 2") && d.mentions("and 2 more")) << d.messages->text;
  EXPECT_EQ(d.r.mapper->GetNumberOfGrids(), 1);
  EXPECT_LT(maxDiff(img, alone(g)), 1e-6);
  // Said once per build, not per frame.
  d.r.renderer->GetActiveCamera()->Azimuth(10);
  d.run(mb);
  EXPECT_EQ(d.messages->warnings, 1) << d.messages->text;
}

TEST(BadInput, WrongLengthArrays)
{
  // Scalars, ghost arrays (point and cell) and IBlank of the wrong length:
  // an error naming the block and the array, the block skipped; a good
  // block beside it still renders.
  const auto withArray = [](const char* arrayName, bool cells, vtkIdType tuples)
  {
    auto g = grid(5);
    vtkNew<vtkUnsignedCharArray> a;
    a->SetName(arrayName);
    a->SetNumberOfTuples(tuples);
    a->FillValue(0);
    if (cells)
      g->GetCellData()->AddArray(a);
    else if (std::string(arrayName) == "s")
      g->GetPointData()->RemoveArray("s"), g->GetPointData()->AddArray(a);
    else
      g->GetPointData()->AddArray(a);
    return g;
  };
  const std::string ghost = vtkDataSetAttributes::GhostArrayName();
  for (const auto& [arrayName, cells] : { std::pair<std::string, bool>{ "s", false },
         { ghost, false }, { ghost, true }, { "IBlank", false } })
  {
    auto bad = withArray(arrayName.c_str(), cells, 7);
    auto good = grid(4, 1.2);
    vtkNew<vtkMultiBlockDataSet> mb;
    mb->SetBlock(0, good);
    mb->SetBlock(1, bad);
    Case c;
    const auto img = c.run(mb);
    EXPECT_EQ(c.messages->errors, 1) << arrayName << ": " << c.messages->text;
    EXPECT_TRUE(c.mentions("block 2")) << c.messages->text;
    EXPECT_TRUE(c.mentions(("'" + arrayName + "' has 7 tuples").c_str())) << c.messages->text;
    EXPECT_EQ(c.r.mapper->GetNumberOfGrids(), 1) << arrayName;
    EXPECT_LT(maxDiff(img, alone(good)), 1e-6) << arrayName;
  }
}

TEST(BadInput, NonNumericArray)
{
  auto g = grid(5);
  vtkNew<vtkStringArray> text;
  text->SetName("label");
  text->SetNumberOfValues(g->GetNumberOfPoints());
  for (vtkIdType i = 0; i < g->GetNumberOfPoints(); ++i)
    text->SetValue(i, "x");
  g->GetPointData()->AddArray(text);
  Case c("label");
  EXPECT_TRUE(c.run(g).empty());
  EXPECT_EQ(c.messages->errors, 2)
    << "the block's error, then RenderToImage's: " << c.messages->text;
  EXPECT_TRUE(c.mentions("block 0")) << c.messages->text;
  EXPECT_TRUE(c.mentions("numeric")) << c.messages->text;

  // As cell data.
  vtkNew<vtkStringArray> cellText;
  cellText->SetName("clabel");
  cellText->SetNumberOfValues(g->GetNumberOfCells());
  g->GetCellData()->AddArray(cellText);
  Case d("clabel", true);
  EXPECT_TRUE(d.run(g).empty());
  EXPECT_EQ(d.messages->errors, 2)
    << "the block's error, then RenderToImage's: " << d.messages->text;
  EXPECT_TRUE(d.mentions("numeric")) << d.messages->text;
}

// ------------------------------------------------------------ NaN / Inf

namespace
{
/// Runs the engine on `bad` and on `expected` (the same grid with the
/// offending cells hidden); they must agree and `bad` must warn once about
/// non-finite values ("Inf") naming the block. Also compares with the reference on `bad`
/// (which leaves out cells touching non-finite points or scalars as well).
void expectLeftOut(
  vtkDataObject* bad, vtkDataObject* expected, const char* what, bool cellData = false)
{
  Case c("s", cellData);
  const auto img = c.run(bad);
  ASSERT_FALSE(img.empty()) << what;
  EXPECT_TRUE(allFinite(img)) << what;
  EXPECT_EQ(c.messages->errors, 0) << what << ": " << c.messages->text;
  EXPECT_EQ(c.messages->warnings, 1) << what << ": " << c.messages->text;
  EXPECT_TRUE(c.mentions("block 0")) << what << ": " << c.messages->text;
  EXPECT_TRUE(c.mentions("Inf")) << what << ": " << c.messages->text;
  EXPECT_EQ(c.r.mapper->GetLastStateErrors(), 0u) << what;
  const auto good = alone(expected, "s", cellData);
  EXPECT_LT(maxDiff(img, good), 1e-5) << what << ": the bad cells must be left out exactly";
  auto prop = property();
  EXPECT_LT(maxDiff(img, reference(c, bad, prop, kSize, kSize, "s", cellData)), 1e-3) << what;
  // The removed cells are visible from this camera: the test sees them.
  auto* full = vtkDataSet::SafeDownCast(expected);
  ASSERT_NE(full, nullptr);
  vtkSmartPointer<vtkDataSet> intact = vtkSmartPointer<vtkDataSet>::Take(full->NewInstance());
  intact->DeepCopy(full);
  intact->GetCellData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
  EXPECT_GT(maxDiff(img, alone(intact, "s", cellData)), 1e-3) << what << ": removed cells not seen";
}
} // namespace

TEST(BadInput, NaNAndInfPointsInStructuredGrid)
{
  for (double bad : { kNaN, kInf, -kInf })
  {
    auto g = grid(6);
    // An interior point (so the bounds do not change) and a coordinate of it.
    const vtkIdType pid = 2 + 6 * (3 + 6 * 2);
    double p[3];
    g->GetPoint(pid, p);
    auto expected = hideCells(g.GetPointer(), cellsOfPoint(g, pid));
    ASSERT_EQ(cellsOfPoint(g, pid).size(), 8u);
    p[1] = bad;
    g->GetPoints()->SetPoint(pid, p);
    expectLeftOut(g, expected,
      bad != bad ? "structured, NaN point"
      : bad > 0  ? "structured, +Inf point"
                 : "structured, -Inf point");
  }
}

TEST(BadInput, NaNAndInfPointsInUnstructuredGrid)
{
  for (double bad : { kNaN, kInf })
  {
    auto ug = toHexahedra(grid(6));
    const vtkIdType pid = 3 + 6 * (2 + 6 * 2);
    auto expected = hideCells(ug.GetPointer(), cellsOfPoint(ug, pid));
    auto g = vtkSmartPointer<vtkUnstructuredGrid>::New();
    g->DeepCopy(ug);
    double p[3];
    g->GetPoint(pid, p);
    p[0] = bad;
    g->GetPoints()->SetPoint(pid, p);
    expectLeftOut(g, expected, bad != bad ? "unstructured, NaN point" : "unstructured, Inf point");
  }
}

TEST(BadInput, NaNPointOnTheBoundary)
{
  // A corner point: it alone defines a corner of the bounds, which the
  // mapper reports and uses for its depth origin.
  auto g = grid(6);
  auto expected = hideCells(g.GetPointer(), cellsOfPoint(g, 0));
  double p[3];
  g->GetPoint(0, p);
  p[0] = p[1] = p[2] = kNaN;
  g->GetPoints()->SetPoint(0, p);
  expectLeftOut(g, expected, "structured, NaN corner point");
  Case c;
  c.r.mapper->SetInputDataObject(g);
  const double* b = c.r.mapper->GetBounds();
  for (int k = 0; k < 6; ++k)
    EXPECT_TRUE(std::isfinite(b[k])) << "bound " << k;
}

TEST(BadInput, InfPointOnTheBoundary)
{
  auto ug = toHexahedra(grid(5));
  auto expected = hideCells(ug.GetPointer(), cellsOfPoint(ug, 4));
  auto g = vtkSmartPointer<vtkUnstructuredGrid>::New();
  g->DeepCopy(ug);
  double p[3];
  g->GetPoint(4, p);
  p[0] = kInf;
  g->GetPoints()->SetPoint(4, p);
  expectLeftOut(g, expected, "unstructured, +Inf corner point");
  Case c;
  c.r.mapper->SetInputDataObject(g);
  const double* b = c.r.mapper->GetBounds();
  for (int k = 0; k < 6; ++k)
    EXPECT_TRUE(std::isfinite(b[k])) << "bound " << k << " = " << b[k];
}

/// NaN scalars are data without a value: their cells are drawn in the
/// colour map's NaN colour and opacity, silently, as ParaView draws NaN on
/// surfaces. `bad` holds them; `leftOut` is `bad` with those cells hidden
/// and `intact` without the NaN. With NaN opacity 0 the image is
/// `leftOut`'s; with a constant colour map and the NaN colour and opacity
/// equal to it, `intact`'s (the NaN cells abut the others without a crack).
void expectNaNColour(vtkDataObject* bad, vtkDataObject* leftOut, vtkDataObject* intact,
  const char* what, bool cellData = false)
{
  const auto constant = [](double nanOpacity)
  {
    auto prop = vtkSmartPointer<vtkVolumeProperty>::New();
    vtkNew<vtkColorTransferFunction> c;
    c->AddRGBPoint(0.0, 0.3, 0.6, 0.9);
    c->AddRGBPoint(1.2, 0.3, 0.6, 0.9);
    c->SetNanColor(0.3, 0.6, 0.9);
    c->SetNanOpacity(nanOpacity);
    vtkNew<vtkPiecewiseFunction> o;
    o->AddPoint(0.0, 0.5);
    o->AddPoint(1.2, 0.5);
    prop->SetColor(c);
    prop->SetScalarOpacity(o);
    prop->SetScalarOpacityUnitDistance(0.4);
    return prop;
  };
  for (double nanOpacity : { 0.0, 0.5 })
  {
    auto prop = constant(nanOpacity);
    Case c("s", cellData);
    const auto img = c.run(bad, prop);
    ASSERT_FALSE(img.empty()) << what;
    EXPECT_TRUE(allFinite(img)) << what;
    EXPECT_EQ(c.messages->errors + c.messages->warnings, 0) << what << ": " << c.messages->text;
    EXPECT_EQ(c.r.mapper->GetLastStateErrors(), 0u) << what;
    Case e("s", cellData);
    const auto expected = e.run(nanOpacity > 0 ? intact : leftOut, prop);
    EXPECT_LT(maxDiff(img, expected), 1e-5) << what << ", NaN opacity " << nanOpacity;
  }
  // The NaN cells are visible from this camera: the test sees them.
  Case l("s", cellData), i("s", cellData);
  EXPECT_GT(maxDiff(l.run(leftOut, constant(0)), i.run(intact, constant(0))), 1e-3) << what;
  // In another colour they show in it.
  auto prop = constant(0.5);
  vtkColorTransferFunction::SafeDownCast(prop->GetRGBTransferFunction())->SetNanColor(1, 1, 0);
  Case y("s", cellData);
  const auto yellow = y.run(bad, prop);
  EXPECT_GT(maxDiff(yellow, i.run(intact, constant(0.5))), 1e-3) << what;
}

TEST(BadInput, DoublesBeyondFloatAndFloatResolution)
{
  // Scalars are kept as float: doubles past +-3.4e38 are said to be exactly
  // that (not "NaN/Inf"), and their cells are left out as for Inf.
  auto g = grid(5);
  auto* s = vtkDoubleArray::SafeDownCast(g->GetPointData()->GetArray("s"));
  s->SetValue(7, 1e39);
  s->SetValue(8, -2e300);
  Case c;
  c.run(g);
  EXPECT_EQ(c.messages->errors, 0) << c.messages->text;
  EXPECT_EQ(c.messages->warnings, 1) << c.messages->text;
  EXPECT_TRUE(c.mentions("block 0: array 's' has 2 values beyond float's range"))
    << c.messages->text;
  EXPECT_FALSE(c.mentions("NaN")) << c.messages->text;
  // A field of 1e9 + [0, 1]: float keeps about 10 distinct values.
  auto h = grid(5);
  auto* t = vtkDoubleArray::SafeDownCast(h->GetPointData()->GetArray("s"));
  for (vtkIdType i = 0; i < t->GetNumberOfTuples(); ++i)
    t->SetValue(i, 1e9 + double(i) / t->GetNumberOfTuples());
  Case d;
  d.run(h);
  EXPECT_EQ(d.messages->warnings, 1) << d.messages->text;
  EXPECT_TRUE(d.mentions("resolves in only about")) << d.messages->text;
  // The usual field says nothing.
  Case e;
  e.run(grid(5));
  EXPECT_EQ(e.messages->warnings + e.messages->errors, 0) << e.messages->text;
}

TEST(BadInput, NaNScalars)
{
  // Point scalars: the cells touching the point are NaN cells.
  {
    auto g = grid(6);
    const vtkIdType pid = 3 + 6 * (3 + 6 * 3);
    auto leftOut = hideCells(g.GetPointer(), cellsOfPoint(g, pid));
    auto intact = vtkSmartPointer<vtkStructuredGrid>::New();
    intact->DeepCopy(g);
    g->GetPointData()->GetArray("s")->SetComponent(pid, 0, kNaN);
    expectNaNColour(g, leftOut, intact, "NaN point scalar");
  }
  {
    auto ug = toHexahedra(grid(6));
    const vtkIdType pid = 2 + 6 * (3 + 6 * 3);
    auto leftOut = hideCells(ug.GetPointer(), cellsOfPoint(ug, pid));
    auto g = vtkSmartPointer<vtkUnstructuredGrid>::New();
    g->DeepCopy(ug);
    g->GetPointData()->GetArray("s")->SetComponent(pid, 0, kNaN);
    expectNaNColour(g, leftOut, ug, "NaN point scalar, unstructured");
  }
  // Inf is not NaN: its cells are left out, with a warning.
  {
    auto ug = toHexahedra(grid(6));
    const vtkIdType pid = 2 + 6 * (3 + 6 * 3);
    auto expected = hideCells(ug.GetPointer(), cellsOfPoint(ug, pid));
    auto g = vtkSmartPointer<vtkUnstructuredGrid>::New();
    g->DeepCopy(ug);
    g->GetPointData()->GetArray("s")->SetComponent(pid, 0, kInf);
    expectLeftOut(g, expected, "Inf point scalar, unstructured");
  }
  // Cell scalars: that cell alone.
  {
    auto g = grid(5);
    vtkNew<vtkDoubleArray> cs;
    cs->SetName("s");
    for (vtkIdType c = 0; c < g->GetNumberOfCells(); ++c)
      cs->InsertNextValue(0.2 + 0.8 * double(c % 7) / 6);
    g->GetCellData()->AddArray(cs);
    g->GetPointData()->RemoveArray("s");
    const vtkIdType bad = 1 + 4 * (2 + 4 * 1);
    auto leftOut = hideCells(g.GetPointer(), { bad });
    auto intact = vtkSmartPointer<vtkStructuredGrid>::New();
    intact->DeepCopy(g);
    cs->SetValue(bad, kNaN);
    expectNaNColour(g, leftOut, intact, "NaN cell scalar", true);
    cs->SetValue(bad, -kInf);
    expectLeftOut(g, leftOut, "-Inf cell scalar", true);
  }
}

// ------------------------------------------------------------ cells

TEST(BadInput, DegenerateCells)
{
  // Point 0..3: a valid tetra; 4..11: a hexahedron squashed flat (all its
  // points in the plane z = 0.1: zero volume); a tetra with a repeated point.
  std::vector<std::array<double, 3>> pts = kTetPoints;
  for (int k = 0; k < 2; ++k)
    for (auto xy : { std::array<double, 2>{ { -0.3, -0.3 } }, { { 0.3, -0.3 } }, { { 0.3, 0.3 } },
           { { -0.3, 0.3 } } })
      pts.push_back({ { xy[0], xy[1], 0.1 } });
  auto ug =
    cells(pts, { { VTK_TETRA, { 0, 1, 2, 3 } }, { VTK_HEXAHEDRON, { 4, 5, 6, 7, 8, 9, 10, 11 } },
                 { VTK_TETRA, { 0, 1, 1, 3 } }, { VTK_TETRA, { 4, 5, 6, 6 } } });
  Case c;
  const auto img = c.run(ug);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(c.messages->errors, 0) << c.messages->text;
  EXPECT_EQ(c.messages->warnings, 1) << c.messages->text;
  EXPECT_TRUE(c.mentions("block 0")) << c.messages->text;
  EXPECT_TRUE(c.mentions("3 degenerate")) << c.messages->text;
  EXPECT_TRUE(allFinite(img));
  EXPECT_EQ(c.r.mapper->GetLastStateErrors(), 0u);
  EXPECT_LT(maxDiff(img, alone(cells(pts, { { VTK_TETRA, { 0, 1, 2, 3 } } }))), 1e-6);

  // A hexahedron with repeated points that still has a volume (collapsed to
  // a wedge) renders as that wedge.
  const std::vector<std::array<double, 3>> box = { { { -0.4, -0.4, -0.4 } },
    { { 0.4, -0.4, -0.4 } }, { { 0.4, 0.4, -0.4 } }, { { -0.4, 0.4, -0.4 } },
    { { -0.4, -0.4, 0.4 } }, { { 0.4, -0.4, 0.4 } }, { { 0.4, 0.4, 0.4 } },
    { { -0.4, 0.4, 0.4 } } };
  auto collapsed = cells(box, { { VTK_HEXAHEDRON, { 0, 1, 2, 2, 4, 5, 6, 6 } } });
  auto wedge = cells(box, { { VTK_WEDGE, { 0, 1, 2, 4, 5, 6 } } });
  Case w;
  const auto a = w.run(collapsed);
  ASSERT_FALSE(a.empty());
  EXPECT_TRUE(allFinite(a));
  EXPECT_EQ(w.r.mapper->GetLastStateErrors(), 0u);
  EXPECT_LT(maxDiff(a, alone(wedge)), 1e-5) << "a hexahedron collapsed to a wedge";
  auto prop = property();
  EXPECT_LT(maxDiff(a, reference(w, wedge, prop)), 1e-3);
}

TEST(BadInput, InvertedCellsRenderLikeCorrectlyOrientedOnes)
{
  auto good = cells(kTetPoints, { { VTK_TETRA, { 0, 1, 2, 3 } } });
  auto inverted = cells(kTetPoints, { { VTK_TETRA, { 0, 2, 1, 3 } } });
  {
    // Check the premise: the orientations differ.
    double p[4][3];
    for (int k = 0; k < 4; ++k)
      good->GetPoint(k, p[k]);
    double e1[3], e2[3], e3[3], x[3];
    for (int a = 0; a < 3; ++a)
      e1[a] = p[1][a] - p[0][a], e2[a] = p[2][a] - p[0][a], e3[a] = p[3][a] - p[0][a];
    vtkMath::Cross(e1, e2, x);
    EXPECT_GT(vtkMath::Dot(x, e3), 0)
      << "VTK's tetra orientation: 0,1,2 counter-clockwise seen from 3";
  }
  Case c;
  const auto img = c.run(inverted);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(c.r.mapper->GetLastStateErrors(), 0u);
  const auto ref = alone(good);
  EXPECT_LT(maxDiff(img, ref), 1e-6) << "inverted tetra";
  EXPECT_GT(visiblePixels(img), 50);

  // An inverted hexahedron (top and bottom swapped) in a mesh of good ones.
  auto ug = toHexahedra(grid(4));
  auto flipped = vtkSmartPointer<vtkUnstructuredGrid>::New();
  flipped->SetPoints(ug->GetPoints());
  flipped->GetPointData()->ShallowCopy(ug->GetPointData());
  vtkNew<vtkIdList> ids;
  for (vtkIdType cell = 0; cell < ug->GetNumberOfCells(); ++cell)
  {
    ug->GetCellPoints(cell, ids);
    if (cell % 3 == 1)
    {
      vtkIdType h[8];
      for (int k = 0; k < 4; ++k)
        h[k] = ids->GetId(k + 4), h[k + 4] = ids->GetId(k);
      flipped->InsertNextCell(VTK_HEXAHEDRON, 8, h);
    }
    else
      flipped->InsertNextCell(VTK_HEXAHEDRON, ids);
  }
  Case d;
  const auto a = d.run(flipped);
  EXPECT_EQ(d.r.mapper->GetLastStateErrors(), 0u);
  EXPECT_LT(maxDiff(a, alone(ug)), 1e-5) << "inverted hexahedra among good ones";

  // A left-handed structured grid (i reversed): compare with the reference
  // on the same grid.
  auto sg = grid(5);
  auto mirrored = vtkSmartPointer<vtkStructuredGrid>::New();
  mirrored->SetDimensions(5, 5, 5);
  vtkNew<vtkPoints> mp;
  mp->SetNumberOfPoints(sg->GetNumberOfPoints());
  vtkNew<vtkDoubleArray> ms;
  ms->SetName("s");
  ms->SetNumberOfTuples(sg->GetNumberOfPoints());
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 5; ++j)
      for (int i = 0; i < 5; ++i)
      {
        const vtkIdType src = i + 5 * (j + 5 * k), dst = (4 - i) + 5 * (j + 5 * k);
        double p[3];
        sg->GetPoint(src, p);
        mp->SetPoint(dst, p);
        ms->SetValue(dst, sg->GetPointData()->GetArray("s")->GetComponent(src, 0));
      }
  mirrored->SetPoints(mp);
  mirrored->GetPointData()->AddArray(ms);
  Case e;
  const auto m = e.run(mirrored);
  EXPECT_EQ(e.r.mapper->GetLastStateErrors(), 0u);
  auto prop = property();
  EXPECT_LT(maxDiff(m, reference(e, mirrored, prop)), 1e-3) << "left-handed structured grid";
  EXPECT_GT(visiblePixels(m), 50);
}

TEST(BadInput, UnsupportedCellTypes)
{
  // 0..3 tetra; 4..13 a quadratic tetra (corner points + edge midpoints);
  // 14..21 a cube given as a polyhedron.
  std::vector<std::array<double, 3>> pts = kTetPoints;
  const std::array<double, 3> q[4] = { { { 0.6, 0.6, 0.6 } }, { { 1.2, 0.6, 0.6 } },
    { { 0.6, 1.2, 0.6 } }, { { 0.6, 0.6, 1.2 } } };
  for (const auto& p : q)
    pts.push_back(p);
  const int edges[6][2] = { { 0, 1 }, { 1, 2 }, { 2, 0 }, { 0, 3 }, { 1, 3 }, { 2, 3 } };
  for (const auto& e : edges)
    pts.push_back({ { 0.5 * (q[e[0]][0] + q[e[1]][0]), 0.5 * (q[e[0]][1] + q[e[1]][1]),
      0.5 * (q[e[0]][2] + q[e[1]][2]) } });
  for (int k = 0; k < 8; ++k)
    pts.push_back({ { -1.2 + 0.4 * (k & 1), -1.2 + 0.4 * ((k >> 1) & 1), -1.2 + 0.4 * (k >> 2) } });
  auto ug = cells(pts, { { VTK_TETRA, { 0, 1, 2, 3 } },
                         { VTK_QUADRATIC_TETRA, { 4, 5, 6, 7, 8, 9, 10, 11, 12, 13 } } });
  const vtkIdType cube[8] = { 14, 15, 16, 17, 18, 19, 20, 21 };
  const vtkIdType faces[] = { 4, 14, 16, 17, 15, 4, 18, 19, 21, 20, 4, 14, 15, 19, 18, 4, 16, 20,
    21, 17, 4, 14, 18, 20, 16, 4, 15, 17, 21, 19 };
  ug->InsertNextCell(VTK_POLYHEDRON, 8, cube, 6, faces);
  ASSERT_EQ(ug->GetNumberOfCells(), 3);
  Case c;
  const auto img = c.run(ug);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(c.messages->errors, 0) << c.messages->text;
  EXPECT_EQ(c.messages->warnings, 1) << "one warning per block: " << c.messages->text;
  EXPECT_TRUE(c.mentions("block 0")) << c.messages->text;
  EXPECT_TRUE(c.mentions(": 2 cells of unsupported type")) << c.messages->text;
  // Same points (so the same bounds), the tetra alone.
  EXPECT_LT(maxDiff(img, alone(cells(pts, { { VTK_TETRA, { 0, 1, 2, 3 } } }))), 1e-6);

  // Two such blocks: one warning each, each naming its block.
  vtkNew<vtkMultiBlockDataSet> mb;
  mb->SetBlock(0, ug);
  mb->SetBlock(1, ug);
  Case d;
  d.run(mb);
  EXPECT_EQ(d.messages->warnings, 2) << d.messages->text;
  EXPECT_TRUE(d.mentions("block 1: 2 cells of unsupported type")) << d.messages->text;
  EXPECT_TRUE(d.mentions("block 2: 2 cells of unsupported type")) << d.messages->text;
}

TEST(BadInput, OutOfRangeConnectivity)
{
  // A tetra whose ids reach past the points (and one below 0) beside a good
  // one: the bad ones are skipped with a warning giving the valid range,
  // never read; the good one renders as it does alone.
  std::vector<std::array<double, 3>> pts = kTetPoints;
  auto ug = cells(pts, { { VTK_TETRA, { 0, 1, 2, 3 } }, { VTK_TETRA, { 0, 1, 2, 9999 } },
                         { VTK_TETRA, { -5, 1, 2, 3 } } });
  ASSERT_EQ(ug->GetNumberOfCells(), 3);
  Case c;
  const auto img = c.run(ug);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(c.messages->errors, 0) << c.messages->text;
  EXPECT_EQ(c.messages->warnings, 1) << c.messages->text;
  EXPECT_TRUE(c.mentions("block 0: 2 cells with point ids outside 0..3 skipped"))
    << c.messages->text;
  EXPECT_LT(maxDiff(img, alone(cells(pts, { { VTK_TETRA, { 0, 1, 2, 3 } } }))), 1e-6);
}

// vtkPolyData blocks are embedded surfaces (thesis 3.1.7): one with only
// lines is skipped with warnings naming it, one with a NaN point loses the
// triangles touching it, and a polydata alone draws as a surface.
TEST(BadInput, SurfaceBlocksWithoutPolygonsOrWithNaNPoints)
{
  vtkNew<vtkPolyData> lines;
  vtkNew<vtkPoints> pts;
  pts->InsertNextPoint(0, 0, 0);
  pts->InsertNextPoint(0.2, 0.1, 0);
  lines->SetPoints(pts);
  vtkNew<vtkCellArray> cells;
  const vtkIdType seg[2] = { 0, 1 };
  cells->InsertNextCell(2, seg);
  lines->SetLines(cells);
  auto valid = grid(5);
  vtkNew<vtkMultiBlockDataSet> mb;
  mb->SetBlock(0, valid);
  mb->SetBlock(1, lines);
  Case c;
  const auto img = c.run(mb);
  EXPECT_EQ(c.messages->errors, 0) << c.messages->text;
  EXPECT_EQ(c.messages->warnings, 2) << c.messages->text;
  EXPECT_TRUE(c.mentions("block 2: 1 vertex and line cells skipped")) << c.messages->text;
  EXPECT_TRUE(c.mentions("block 2: a surface block with no polygons")) << c.messages->text;
  EXPECT_LT(maxDiff(img, alone(valid)), 1e-6);

  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(0.3);
  sphere->Update();
  vtkNew<vtkPolyData> pd;
  pd->DeepCopy(sphere->GetOutput());
  pd->GetPoints()->SetPoint(3, kNaN, 0, 0);
  mb->SetBlock(1, pd);
  Case d;
  const auto withSurface = d.run(mb);
  EXPECT_EQ(d.messages->errors, 0) << d.messages->text;
  EXPECT_TRUE(d.mentions("block 2: 1 points with NaN/Inf coordinates")) << d.messages->text;
  EXPECT_TRUE(allFinite(withSurface));
  EXPECT_GT(maxDiff(withSurface, alone(valid)), 0.05) << "the rest of the sphere shows";
  EXPECT_EQ(d.r.mapper->GetNumberOfSurfaces(), 1);

  Case e;
  EXPECT_GT(visiblePixels(e.run(sphere->GetOutput())), 20);
  EXPECT_EQ(e.messages->errors + e.messages->warnings, 0) << e.messages->text;
}

TEST(BadInput, FlatStructuredGridIsSkipped)
{
  // 6 x 6 x 1 points: no volume.
  auto flat = vtkSmartPointer<vtkStructuredGrid>::New();
  flat->SetDimensions(6, 6, 1);
  vtkNew<vtkPoints> pts;
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 6; ++i)
      pts->InsertNextPoint(-0.5 + 0.2 * i, -0.5 + 0.2 * j, 0.0);
  flat->SetPoints(pts);
  flat->GetPointData()->AddArray(scalarsOf(pts));
  Case c;
  EXPECT_TRUE(c.run(flat).empty());
  EXPECT_GE(c.messages->warnings, 1) << c.messages->text;
  EXPECT_TRUE(c.mentions("block 0")) << c.messages->text;
  EXPECT_TRUE(c.mentions("6x6x1")) << c.messages->text;

  // 1 x 1 x 7: a line of points.
  auto line = vtkSmartPointer<vtkStructuredGrid>::New();
  line->SetDimensions(1, 1, 7);
  vtkNew<vtkPoints> lp;
  for (int k = 0; k < 7; ++k)
    lp->InsertNextPoint(0, 0, 0.1 * k);
  line->SetPoints(lp);
  line->GetPointData()->AddArray(scalarsOf(lp));

  // Beside a valid block: the valid one renders as alone.
  auto valid = grid(5);
  vtkNew<vtkMultiBlockDataSet> mb;
  mb->SetBlock(0, flat);
  mb->SetBlock(1, valid);
  mb->SetBlock(2, line);
  Case d;
  const auto img = d.run(mb);
  EXPECT_EQ(d.messages->errors, 0) << d.messages->text;
  EXPECT_EQ(d.messages->warnings, 2) << d.messages->text;
  EXPECT_TRUE(d.mentions("block 1")) << d.messages->text;
  EXPECT_TRUE(d.mentions("block 3")) << d.messages->text;
  EXPECT_LT(maxDiff(img, alone(valid)), 1e-6);
}

// A rectilinear grid's points come from its coordinate arrays: one shorter
// than the dimensions would have VTK read past it. The block is skipped
// with an error naming it; the block beside it renders as alone.
TEST(BadInput, RectilinearGridShortOfCoordinates)
{
  vtkNew<vtkRectilinearGrid> rg;
  rg->SetDimensions(4, 4, 4);
  vtkNew<vtkDoubleArray> x, y, z;
  for (double v : { -0.4, 0.4 }) // 2 of 4
    x->InsertNextValue(v);
  for (int k = 0; k < 4; ++k)
  {
    y->InsertNextValue(-0.4 + 0.8 * k / 3);
    z->InsertNextValue(-0.4 + 0.8 * k / 3);
  }
  rg->SetXCoordinates(x);
  rg->SetYCoordinates(y);
  rg->SetZCoordinates(z);
  vtkNew<vtkDoubleArray> s;
  s->SetName("s");
  s->SetNumberOfTuples(64);
  s->Fill(0.5);
  rg->GetPointData()->SetScalars(s);
  auto valid = grid(5);
  vtkNew<vtkMultiBlockDataSet> mb;
  mb->SetBlock(0, valid);
  mb->SetBlock(1, rg);
  Case c;
  const auto img = c.run(mb);
  EXPECT_EQ(c.messages->errors, 1) << c.messages->text;
  EXPECT_TRUE(c.mentions("block 2: a rectilinear grid with fewer coordinates than its dimensions"))
    << c.messages->text;
  EXPECT_LT(maxDiff(img, alone(valid)), 1e-6);
}

// ------------------------------------------------------------ parameters

TEST(BadInput, ParametersAreClamped)
{
  vtkNew<vtkScanlineVolumeMapper> m;
  m->SetImageSampleDistance(1e9);
  EXPECT_EQ(m->GetImageSampleDistance(), 32.0);
  m->SetImageSampleDistance(-5);
  EXPECT_EQ(m->GetImageSampleDistance(), 1.0);
  m->SetEarlyTerminationOpacity(7);
  EXPECT_EQ(m->GetEarlyTerminationOpacity(), 1.0);
  m->SetEarlyTerminationOpacity(-7);
  EXPECT_EQ(m->GetEarlyTerminationOpacity(), 0.0);
  m->SetOverlapPolicy(99);
  EXPECT_EQ(m->GetOverlapPolicy(), vtkScanlineVolumeMapper::SUM);
  m->SetOverlapPolicy(-99);
  EXPECT_EQ(m->GetOverlapPolicy(), vtkScanlineVolumeMapper::AVERAGE);
  m->SetPriorityRule(5);
  EXPECT_EQ(m->GetPriorityRule(), vtkScanlineVolumeMapper::BLOCK_ORDER);
  m->SetTransferFunctionSamples(1);
  EXPECT_EQ(m->GetTransferFunctionSamples(), 2);
  m->SetTransferFunctionSamples(1 << 30);
  EXPECT_EQ(m->GetTransferFunctionSamples(), 65536);

  // The coarsest allowed table still renders a finite image.
  auto g = grid(5);
  Case c;
  c.r.mapper->SetTransferFunctionSamples(2);
  const auto img = c.run(g);
  EXPECT_TRUE(allFinite(img));
  EXPECT_GT(visiblePixels(img), 50);
  // Early termination at 0: the first segment ends every ray; still finite.
  Case e;
  e.r.mapper->SetEarlyTerminationOpacity(0);
  const auto first = e.run(g);
  EXPECT_TRUE(allFinite(first));
  EXPECT_GT(visiblePixels(first), 50);
}

TEST(BadInput, ImageSizes)
{
  auto g = grid(5);
  auto prop = property();
  // Zero or negative sizes: error, false, nothing written.
  for (auto wh : { std::pair<int, int>{ 0, 10 }, { 10, 0 }, { -3, 10 }, { 10, -1 }, { 0, 0 } })
  {
    Case c;
    c.r.mapper->SetInputDataObject(g);
    c.r.volume->SetProperty(prop);
    vtkNew<vtkImageData> out;
    EXPECT_FALSE(c.r.mapper->RenderToImage(c.r.renderer, c.r.volume, wh.first, wh.second, out))
      << wh.first << "x" << wh.second;
    EXPECT_EQ(c.messages->errors, 1) << wh.first << "x" << wh.second << ": " << c.messages->text;
    EXPECT_EQ(out->GetNumberOfPoints(), 0);
  }
  // Null arguments.
  {
    Case c;
    c.r.mapper->SetInputDataObject(g);
    c.r.volume->SetProperty(prop);
    vtkNew<vtkImageData> out;
    EXPECT_FALSE(c.r.mapper->RenderToImage(nullptr, c.r.volume, 8, 8, out));
    EXPECT_FALSE(c.r.mapper->RenderToImage(c.r.renderer, nullptr, 8, 8, out));
    EXPECT_FALSE(c.r.mapper->RenderToImage(c.r.renderer, c.r.volume, 8, 8, nullptr));
    EXPECT_EQ(c.messages->errors, 3) << c.messages->text;
  }
  // A volume without a property.
  {
    Case c;
    c.r.mapper->SetInputDataObject(g);
    vtkNew<vtkVolume> bare;
    bare->SetMapper(c.r.mapper);
    vtkNew<vtkImageData> out;
    // vtkVolume::GetProperty creates a default property: it renders, finite,
    // as with a default vtkVolumeProperty given explicitly.
    ASSERT_TRUE(c.r.mapper->RenderToImage(c.r.renderer, bare, 8, 8, out)) << c.messages->text;
    EXPECT_EQ(c.messages->errors, 0) << c.messages->text;
    auto* a = vtkFloatArray::SafeDownCast(out->GetPointData()->GetScalars());
    ASSERT_NE(a, nullptr);
    ASSERT_EQ(a->GetNumberOfValues(), 8 * 8 * 4);
    for (vtkIdType k = 0; k < a->GetNumberOfValues(); ++k)
      EXPECT_TRUE(std::isfinite(a->GetValue(k)));
    Case d;
    vtkNew<vtkVolumeProperty> defaults;
    const auto img = d.run(g, defaults, 8, 8);
    ASSERT_EQ(img.size(), 8u * 8 * 4);
    EXPECT_TRUE(std::equal(img.begin(), img.end(), a->GetPointer(0)));
  }
  // 1 x 1: the one ray through the image centre, as the reference has it.
  {
    Case c;
    const auto img = c.run(g, prop, 1, 1);
    ASSERT_EQ(img.size(), 4u);
    EXPECT_TRUE(allFinite(img));
    EXPECT_GT(img[3], 0.01);
    EXPECT_LT(maxDiff(img, reference(c, g, prop, 1, 1)), 1e-3);
  }
  // 4000 x 1 (a huge aspect ratio): agrees with the reference. Parallel
  // projection, scaled so that the volume spans some 2000 pixels of the row.
  {
    Case c;
    c.r.renderer->GetActiveCamera()->ParallelProjectionOn();
    c.r.renderer->GetActiveCamera()->SetParallelScale(2.5e-4);
    const auto img = c.run(g, prop, 4000, 1);
    ASSERT_EQ(img.size(), 4u * 4000);
    EXPECT_TRUE(allFinite(img));
    EXPECT_GT(visiblePixels(img), 20);
    EXPECT_LT(maxDiff(img, reference(c, g, prop, 4000, 1)), 1e-3);
    EXPECT_EQ(c.r.mapper->GetLastStateErrors(), 0u);
  }
  // 1 x 4000.
  {
    Case c;
    c.r.renderer->GetActiveCamera()->ParallelProjectionOn();
    c.r.renderer->GetActiveCamera()->SetParallelScale(0.5);
    const auto img = c.run(g, prop, 1, 4000);
    ASSERT_EQ(img.size(), 4u * 4000);
    EXPECT_TRUE(allFinite(img));
    EXPECT_GT(visiblePixels(img), 1000);
    EXPECT_LT(maxDiff(img, reference(c, g, prop, 1, 4000)), 1e-3);
  }
}

// The camera inside the volume is no error: the near plane cuts the grid
// (case 7 of Testing/Stability.md; checked against the ground truth in
// TestIntegrationAccuracy). No warning, a finite image in range, every ray
// inside.
TEST(BadInput, CameraInsideTheVolume)
{
  auto g = grid(6);
  Case c;
  vtkCamera* cam = c.r.renderer->GetActiveCamera();
  cam->SetPosition(0.05, 0.02, 0.1);
  cam->SetFocalPoint(0.05, 0.02, -1);
  const auto img = c.run(g);
  ASSERT_FALSE(img.empty());
  EXPECT_TRUE(allFinite(img));
  EXPECT_GT(c.r.mapper->GetLastNearClippedCount(), 0u);
  EXPECT_EQ(c.r.mapper->GetLastStateErrors(), 0u);
  EXPECT_EQ(c.messages->warnings, 0) << c.messages->text;
  EXPECT_EQ(c.messages->errors, 0) << c.messages->text;
  for (std::size_t k = 0; k < img.size(); ++k)
    ASSERT_TRUE(img[k] >= 0 && img[k] <= 1.0001) << k << ": " << img[k];
}

TEST(BadInput, VertexJustInFrontOfTheEye)
{
  // A tetra with one vertex 4e-9 in front of the eye (just beyond the
  // engine's near limit of 1e-9 x the larger of the distances to the scene
  // centre and to the focal point, 2 here) and 0.5 to the side: it projects
  // some 1e10 pixels off screen, beyond int range.
  // The rest of the tetra is in view and must render as the reference has it.
  // The near clipping plane is put below that limit, or it would cut the
  // vertex off.
  const std::vector<std::array<double, 3>> pts = { { { 0.5, 0.0, 2.0 - 4e-9 } },
    { { -0.5, -0.5, -0.5 } }, { { 0.5, -0.5, -0.3 } }, { { 0.0, 0.5, -0.4 } } };
  auto tet = cells(pts, { { VTK_TETRA, { 0, 1, 2, 3 } } });
  Case c;
  vtkCamera* cam = c.r.renderer->GetActiveCamera();
  cam->SetPosition(0, 0, 2);
  cam->SetFocalPoint(0, 0, 0);
  cam->SetClippingRange(1e-10, 10);
  const auto img = c.run(tet);
  ASSERT_FALSE(img.empty());
  EXPECT_TRUE(allFinite(img));
  EXPECT_EQ(c.r.mapper->GetLastNearClippedCount(), 0u);
  EXPECT_EQ(c.r.mapper->GetLastStateErrors(), 0u);
  auto prop = property();
  const auto ref = reference(c, tet, prop);
  EXPECT_GT(visiblePixels(img), 50);
  EXPECT_LT(maxDiff(img, ref), 1e-3);
}

TEST(BadInput, VolumeBehindTheEye)
{
  auto g = grid(6);
  Case c;
  vtkCamera* cam = c.r.renderer->GetActiveCamera();
  cam->SetPosition(0, 0, 3);
  cam->SetFocalPoint(0, 0, 6); // looking away from the volume
  const auto img = c.run(g);
  ASSERT_FALSE(img.empty());
  EXPECT_TRUE(allFinite(img));
  EXPECT_EQ(maxAlpha(img), 0.0) << "nothing behind the eye may show";
  EXPECT_EQ(c.messages->errors, 0) << c.messages->text;

  // Parallel projection looking away: the volume is behind the view plane.
  Case p;
  vtkCamera* pc = p.r.renderer->GetActiveCamera();
  pc->ParallelProjectionOn();
  pc->SetParallelScale(1);
  pc->SetPosition(0, 0, 3);
  pc->SetFocalPoint(0, 0, 6);
  const auto pimg = p.run(g);
  ASSERT_FALSE(pimg.empty());
  EXPECT_TRUE(allFinite(pimg));
  auto prop = property();
  const auto ref = reference(p, g, prop);
  EXPECT_LT(maxDiff(pimg, ref), 1e-3) << "rays start on the view plane (reference: t >= 0)";
}

TEST(BadInput, ZeroLengthViewDirection)
{
  // Focal point == position (vtkCamera keeps it: its minimum distance of
  // 1e-20 is lost in the rounding of the position).
  auto g = grid(5);
  for (bool parallel : { false, true })
  {
    Case c;
    vtkCamera* cam = c.r.renderer->GetActiveCamera();
    cam->SetParallelProjection(parallel);
    cam->SetPosition(1, 1, 1);
    cam->SetFocalPoint(1, 1, 1);
    const auto img = c.run(g, nullptr, 15, 15);
    // No projection is defined: refused with an error, no image at all.
    EXPECT_TRUE(img.empty()) << "parallel " << parallel;
    EXPECT_TRUE(c.mentions("camera")) << c.messages->text;
  }
}

TEST(BadInput, ViewUpAlongTheViewDirection)
{
  // Odd sizes put the projected centre on a pixel centre.
  auto g = grid(5);
  for (bool parallel : { false, true })
    for (int size : { 15, 16 })
    {
      Case c;
      vtkCamera* cam = c.r.renderer->GetActiveCamera();
      cam->SetParallelProjection(parallel);
      cam->SetParallelScale(1);
      cam->SetPosition(0, 0, 3);
      cam->SetFocalPoint(0, 0, 0);
      cam->SetViewUp(0, 0, 1);
      const auto img = c.run(g, nullptr, size, size);
      // vtkCamera keeps a view-up along the view direction; the image plane
      // is then undefined: refused with an error, no image at all.
      EXPECT_TRUE(img.empty()) << "parallel " << parallel << ", " << size;
      EXPECT_TRUE(c.mentions("camera")) << c.messages->text;
    }
}

TEST(BadInput, WideViewAngle)
{
  auto g = grid(5);
  Case c;
  c.r.renderer->GetActiveCamera()->SetViewAngle(179.9); // vtkCamera clamps to 179
  const auto img = c.run(g, nullptr, 15, 15);
  EXPECT_TRUE(allFinite(img));
  auto prop = property();
  EXPECT_LT(maxDiff(img, reference(c, g, prop, 15, 15)), 1e-3);
}

TEST(BadInput, ZeroViewAngle)
{
  // vtkCamera clamps the angle to 1e-8 degrees: some 1e11 pixels per unit,
  // so every vertex projects far outside the int range of pixel indices.
  // All 15 x 15 rays are practically the central ray: a uniform image.
  // Control: at 1e-4 degrees (1e7 pixels per unit, within int range) the
  // same scene agrees with the reference.
  auto g = grid(5);
  auto prop = property();
  for (double angle : { 1e-4, 0.0 })
  {
    Case c;
    c.r.renderer->GetActiveCamera()->SetViewAngle(angle);
    const auto img = c.run(g, prop, 15, 15);
    EXPECT_EQ(img.size(), 4u * 15 * 15) << "view angle " << angle;
    EXPECT_TRUE(allFinite(img)) << "view angle " << angle;
    const auto ref = reference(c, g, prop, 15, 15);
    EXPECT_GT(ref[4 * (7 * 15 + 7) + 3], 0.5);
    EXPECT_LT(maxDiff(img, ref), 1e-3) << "view angle " << angle;
  }
}

TEST(BadInput, ZeroParallelScale)
{
  auto g = grid(5);
  Case c;
  c.r.renderer->GetActiveCamera()->ParallelProjectionOn();
  c.r.renderer->GetActiveCamera()->SetParallelScale(0);
  const auto img = c.run(g, nullptr, 15, 15);
  EXPECT_TRUE(allFinite(img)) << "parallel scale 0";
  EXPECT_GE(c.messages->errors, 1) << "an unusable camera must be reported";
  EXPECT_TRUE(c.mentions("camera")) << c.messages->text;
}

TEST(BadInput, TransferFunctions)
{
  auto g = grid(5);
  // All-zero opacity: an empty image, exactly.
  {
    auto prop = property();
    vtkNew<vtkPiecewiseFunction> zero;
    zero->AddPoint(0, 0);
    zero->AddPoint(1.2, 0);
    prop->SetScalarOpacity(zero);
    Case c;
    const auto img = c.run(g, prop);
    ASSERT_FALSE(img.empty());
    EXPECT_EQ(maxAlpha(img), 0.0);
    EXPECT_EQ(*std::max_element(img.begin(), img.end()), 0.0f);
  }
  // One point in each function: constant, as VTK evaluates it.
  {
    auto prop = vtkSmartPointer<vtkVolumeProperty>::New();
    vtkNew<vtkColorTransferFunction> col;
    col->AddRGBPoint(0.7, 0.9, 0.4, 0.1);
    vtkNew<vtkPiecewiseFunction> op;
    op->AddPoint(0.7, 0.5);
    prop->SetColor(col);
    prop->SetScalarOpacity(op);
    prop->SetScalarOpacityUnitDistance(0.5);
    Case c;
    const auto img = c.run(g, prop);
    ASSERT_FALSE(img.empty());
    EXPECT_TRUE(allFinite(img));
    EXPECT_GT(visiblePixels(img), 50);
    EXPECT_LT(maxDiff(img, reference(c, g, prop)), 1e-3);
    // Same as the two-point constant function.
    auto two = constantProperty(0.5, 0.0, 1.5);
    two->GetRGBTransferFunction()->RemoveAllPoints();
    two->GetRGBTransferFunction()->AddRGBPoint(0.0, 0.9, 0.4, 0.1);
    two->GetRGBTransferFunction()->AddRGBPoint(1.5, 0.9, 0.4, 0.1);
    two->SetScalarOpacityUnitDistance(0.5);
    Case d;
    EXPECT_LT(maxDiff(img, d.run(g, two)), 1e-5);
  }
  // Empty functions (no points at all): no crash, finite.
  {
    auto prop = vtkSmartPointer<vtkVolumeProperty>::New();
    vtkNew<vtkColorTransferFunction> col;
    vtkNew<vtkPiecewiseFunction> op;
    prop->SetColor(col);
    prop->SetScalarOpacity(op);
    Case c;
    const auto img = c.run(g, prop);
    EXPECT_TRUE(allFinite(img));
  }
  // Opacity 1 and a zero unit distance: opaque, finite.
  {
    auto prop = constantProperty(1.0, 0, 1.5);
    prop->SetScalarOpacityUnitDistance(0);
    Case c;
    const auto img = c.run(g, prop);
    ASSERT_FALSE(img.empty());
    EXPECT_TRUE(allFinite(img));
    EXPECT_GT(maxAlpha(img), 0.99);
    EXPECT_LE(maxAlpha(img), 1.0);
  }
  // Gray transfer function.
  {
    auto prop = vtkSmartPointer<vtkVolumeProperty>::New();
    vtkNew<vtkPiecewiseFunction> gray;
    gray->AddPoint(0, 0.2);
    gray->AddPoint(1.2, 1.0);
    vtkNew<vtkPiecewiseFunction> op;
    op->AddPoint(0, 0.1);
    op->AddPoint(1.2, 0.6);
    prop->SetColor(gray);
    prop->SetScalarOpacity(op);
    prop->SetScalarOpacityUnitDistance(0.4);
    Case c;
    const auto img = c.run(g, prop);
    ASSERT_FALSE(img.empty());
    EXPECT_LT(maxDiff(img, reference(c, g, prop)), 1e-3);
  }
}

// Case 11 of Testing/Stability.md: under an address-space limit (ulimit -v)
// a block whose copy cannot fit is refused before it is copied, with both
// sizes and the block's name, and the process carries on. In a child
// process, so that the limit binds nothing else; the limit is set above
// what the child already uses, so it does not depend on the platform's
// libraries. (ASan reserves its shadow memory up front and cannot run under
// such a limit.)
TEST(BadInput, ABlockThatCannotFitIsRefusedUnderAMemoryLimit)
{
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "ASan cannot run under an address-space limit";
#else
  // 320^3 points: 131 MB of float scalars for VTK (image data has implicit
  // points), over 1 GB as the core's copy (coordinates, scalars, cells).
  vtkNew<vtkImageData> big;
  big->SetDimensions(320, 320, 320);
  big->SetSpacing(1.0 / 319, 1.0 / 319, 1.0 / 319);
  vtkNew<vtkFloatArray> s;
  s->SetName("s");
  s->SetNumberOfTuples(big->GetNumberOfPoints());
  s->FillValue(0.5f);
  big->GetPointData()->SetScalars(s);
  vtkNew<vtkMultiBlockDataSet> mb;
  mb->SetBlock(0, big);
  std::fflush(nullptr);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0)
  {
    std::ifstream statm("/proc/self/statm");
    std::size_t pages = 0;
    statm >> pages;
    rlimit limit;
    getrlimit(RLIMIT_AS, &limit);
    limit.rlim_cur = static_cast<rlim_t>(pages * 4096 + (std::size_t(384) << 20));
    if (setrlimit(RLIMIT_AS, &limit) != 0)
      _exit(4);
    Case c;
    const auto img = c.run(mb);
    const bool refused = c.mentions("block 1") && c.mentions("needs at least") &&
                         c.mentions("can allocate only") && c.mentions("block skipped");
    if (!refused)
      std::fprintf(stderr, "messages: %s\n", c.messages->text.c_str());
    _exit(refused && img.empty() ? 0 : 3);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << "the child died of signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 0) << "3: not refused as expected; 4: no limit could be set";
#endif
}
