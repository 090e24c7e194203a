// The engine on the real datasets of /work/shared/data (see its README.md for
// the files and the exact reader settings), against the independent
// brute-force reference (Testing/Reference) at small image sizes.
#include "ScanlineReportScenes.h"
#include "ScanlineTestUtil.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkDataSetAttributes.h>
#include <vtkIdList.h>
#include <vtkMath.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkMultiBlockPLOT3DReader.h>
#include <vtkPoints.h>
#include <vtkStructuredGrid.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnstructuredGridReader.h>
#include <vtkXMLStructuredGridReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>

using namespace slvt;

namespace
{
const std::string kData = SCANLINE_DATA_DIR;

// Tolerance against the reference: both integrate the same piecewise-linear
// field along the same rays with the same homogeneous rule, the same face
// triangulation (quads split on their shorter diagonal) and the same
// overlap policy. What is left is the engine's float storage of scalars and
// output and its 4096-entry transfer-function table (colour and extinction
// interpolated between samples, where the reference evaluates the VTK
// functions exactly): agreement is at the 1e-4 level. A crack, a missed or
// doubled face or a mis-sorted crossing changes a pixel by far more than 1e-2.
constexpr double kTol = 1e-3;
constexpr int kSize = 32;
// Where the data's field is two-valued (the non-conforming seam of post.vtk,
// see PostTetsPressure) either value is right; a dropped or doubled cell
// still changes such a pixel by more than 0.05.
constexpr double kTwoValuedTol = 1e-2;

using slvscenes::readPlot3D; // the data README's reader settings

vtkStructuredGrid* firstGrid(vtkMultiBlockDataSet* mb)
{
  return mb && mb->GetNumberOfBlocks() > 0 ? vtkStructuredGrid::SafeDownCast(mb->GetBlock(0))
                                           : nullptr;
}

/// Colour ramp and opacity ramp (0 at lo, maxAlpha at hi) over [lo, hi].
vtkSmartPointer<vtkVolumeProperty> dataProperty(
  const double range[2], double maxAlpha, const double bounds[6])
{
  const double diag = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
                                (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
                                (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  return rampProperty(range[0], range[1], maxAlpha, diag / 20);
}

/// A perspective camera that frames `bounds`, turned off the axes.
void frame(vtkRenderer* ren, const double bounds[6], double azimuth, double elevation)
{
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetPosition(0, 0, 1);
  cam->SetFocalPoint(0, 0, 0);
  cam->SetViewUp(0, 1, 0);
  cam->SetViewAngle(30);
  ren->ResetCamera(bounds[0], bounds[1], bounds[2], bounds[3], bounds[4], bounds[5]);
  cam->Azimuth(azimuth);
  cam->Elevation(elevation);
  cam->OrthogonalizeViewUp();
  cam->Zoom(1.3);
  // As an interactor or ParaView does after moving the camera: the turned
  // view's near plane must not cut the data (the mapper honours it).
  ren->ResetCameraClippingRange(bounds[0], bounds[1], bounds[2], bounds[3], bounds[4], bounds[5]);
}

struct Coverage
{
  int visible = 0;   // alpha > 1e-3
  int saturated = 0; // alpha > 0.99
};

Coverage coverage(const std::vector<float>& img)
{
  Coverage c;
  for (std::size_t k = 3; k < img.size(); k += 4)
  {
    c.visible += img[k] > 1e-3f;
    c.saturated += img[k] > 0.99f;
  }
  return c;
}

bool allFinite(const std::vector<float>& img)
{
  return std::all_of(img.begin(), img.end(), [](float v) { return std::isfinite(v); });
}

/// Renders `data` with the engine (camera framing the mapper's bounds) and
/// with the reference (same camera, same overlap policy), and checks that they
/// agree, that the image is neither empty nor saturated. Returns the image.
std::vector<float> compareWithReference(vtkDataObject* data, const char* array, bool cellData,
  double maxAlpha, double azimuth, double elevation, bool watertight, const char* what,
  vtkDataObject* referenceData = nullptr, const std::vector<char>* twoValued = nullptr,
  int n = kSize)
{
  Render r;
  r.mapper->SetInputDataObject(data);
  r.mapper->SelectScalarArray(array);
  if (cellData)
    r.mapper->SetScalarModeToUseCellFieldData();
  else
    r.mapper->SetScalarModeToUsePointFieldData();
  vtkNew<MessageCounter> messages;
  r.mapper->AddObserver(vtkCommand::ErrorEvent, messages);
  r.mapper->AddObserver(vtkCommand::WarningEvent, messages);

  double bounds[6];
  r.mapper->GetBounds(bounds);
  EXPECT_LE(bounds[0], bounds[1]) << what << ": mapper has no bounds";
  frame(r.renderer, bounds, azimuth, elevation);

  // The scalar range of the array over every block, for the transfer function.
  double range[2] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MIN };
  auto addRange = [&](vtkDataSet* ds)
  {
    vtkDataArray* a =
      cellData ? ds->GetCellData()->GetArray(array) : ds->GetPointData()->GetArray(array);
    if (!a)
      return;
    double rr[2];
    a->GetRange(rr, 0);
    range[0] = std::min(range[0], rr[0]);
    range[1] = std::max(range[1], rr[1]);
  };
  if (auto* mb = vtkMultiBlockDataSet::SafeDownCast(data))
  {
    for (unsigned b = 0; b < mb->GetNumberOfBlocks(); ++b)
      if (auto* ds = vtkDataSet::SafeDownCast(mb->GetBlock(b)))
        addRange(ds);
  }
  else
    addRange(vtkDataSet::SafeDownCast(data));
  EXPECT_LT(range[0], range[1]) << what << ": array " << array << " not found";
  auto prop = dataProperty(range, maxAlpha, bounds);

  const auto img = r.run(data, prop, n, n);
  EXPECT_EQ(img.size(), std::size_t(4 * n * n)) << what;
  if (img.size() != std::size_t(4 * n * n))
    return img;
  EXPECT_EQ(messages->errors, 0) << what << ": " << messages->text;
  EXPECT_TRUE(allFinite(img)) << what;

  slvref::Options opt;
  opt.arrayName = array;
  opt.cellData = cellData;
  opt.overlap = static_cast<slvref::Overlap>(r.mapper->GetOverlapPolicy());
  opt.priority = static_cast<slvref::PriorityRule>(r.mapper->GetPriorityRule());
  const std::vector<double> ref = slvref::Render(
    referenceData ? referenceData : data, prop, r.renderer->GetActiveCamera(), n, n, opt);

  // Largest difference over the pixels held to kTol (all but `twoValued`).
  double md = 0, mdTwoValued = 0;
  int worst = -1;
  for (std::size_t k = 0; k < img.size(); ++k)
  {
    const double d = std::abs(img[k] - ref[k]);
    if (twoValued && (*twoValued)[k / 4])
      mdTwoValued = std::max(mdTwoValued, d);
    else if (d > md)
    {
      md = d;
      worst = static_cast<int>(k);
    }
  }
  EXPECT_LT(mdTwoValued, kTwoValuedTol) << what << ": pixels where the field is two-valued";
  EXPECT_LT(md, kTol) << what << ": max |engine - reference| " << md << " at pixel ("
                      << (worst / 4) % n << ", " << (worst / 4) / n << ") channel " << worst % 4
                      << ": engine " << (worst >= 0 ? img[worst] : 0.f) << ", reference "
                      << (worst >= 0 ? ref[worst] : 0.0) << "; rms " << rmsDiff(img, ref);
  // SLV_DEBUG_MAP=1 prints where engine and reference differ ('#' > 1e-2,
  // '+' > 1e-3, '.' > 1e-5, 'o' visible and equal), top row first.
  if (std::getenv("SLV_DEBUG_MAP"))
  {
    for (int j = n - 1; j >= 0; --j)
    {
      for (int i = 0; i < n; ++i)
      {
        double d = 0;
        for (int c = 0; c < 4; ++c)
          d = std::max(d, std::abs(img[4 * (j * n + i) + c] - ref[4 * (j * n + i) + c]));
        const bool seen = img[4 * (j * n + i) + 3] > 1e-3;
        std::putchar(d > 1e-2 ? '#' : d > 1e-3 ? '+' : d > 1e-5 ? '.' : seen ? 'o' : ' ');
      }
      std::putchar('\n');
    }
  }
  if (watertight)
    EXPECT_EQ(r.mapper->GetLastStateErrors(), 0u) << what;
  const Coverage c = coverage(img);
  EXPECT_GT(c.visible, n * n / 8) << what << ": the volume must cover the image";
  EXPECT_LT(c.saturated, c.visible / 2) << what << ": the image must not be saturated";
  std::printf("[ %s ] %d visible, %d saturated pixels; max diff %.3g, rms %.3g, state errors %llu, "
              "%llu triangles, %d warnings\n",
    what, c.visible, c.saturated, std::max(md, mdTwoValued), rmsDiff(img, ref),
    static_cast<unsigned long long>(r.mapper->GetLastStateErrors()),
    static_cast<unsigned long long>(r.mapper->GetLastTriangleCount()), messages->warnings);
  return img;
}

vtkSmartPointer<vtkStructuredGrid> readVts(const std::string& file)
{
  vtkNew<vtkXMLStructuredGridReader> r;
  r->SetFileName((kData + "/" + file).c_str());
  r->Update();
  vtkSmartPointer<vtkStructuredGrid> g = r->GetOutput();
  return g;
}
} // namespace

TEST(RealData, BluntFinDensity)
{
  auto mb = readPlot3D("bluntfin/bluntfinxyz.bin", "bluntfin/bluntfinq.bin", false);
  vtkStructuredGrid* g = firstGrid(mb);
  ASSERT_NE(g, nullptr);
  ASSERT_EQ(g->GetNumberOfPoints(), 40960);
  ASSERT_NE(g->GetPointData()->GetArray("Density"), nullptr);
  compareWithReference(mb, "Density", false, 0.3, 35, 25, true, "bluntfin");
}

TEST(RealData, CombustorDensity)
{
  auto mb = readPlot3D("combustor/combxyz.bin", "combustor/combq.bin", false);
  vtkStructuredGrid* g = firstGrid(mb);
  ASSERT_NE(g, nullptr);
  ASSERT_EQ(g->GetNumberOfPoints(), 47025);
  compareWithReference(g, "Density", false, 0.3, 30, 20, true, "combustor");
}

namespace
{
/// A deep copy of g whose scalars `array` at points with IBlank <= 0 are `value`.
vtkSmartPointer<vtkStructuredGrid> withBlankedValues(
  vtkStructuredGrid* g, const char* array, double value)
{
  auto c = vtkSmartPointer<vtkStructuredGrid>::New();
  c->DeepCopy(g);
  vtkDataArray* ib = c->GetPointData()->GetArray("IBlank");
  vtkDataArray* s = c->GetPointData()->GetArray(array);
  for (vtkIdType i = 0; i < c->GetNumberOfPoints(); ++i)
    if (ib->GetComponent(i, 0) <= 0)
      s->SetComponent(i, 0, value);
  return c;
}
} // namespace

TEST(RealData, LoxPostIBlanking)
{
  auto mb = readPlot3D("lox_post/postxyz.bin", "lox_post/postq.bin", true);
  vtkStructuredGrid* g = firstGrid(mb);
  ASSERT_NE(g, nullptr);
  ASSERT_EQ(g->GetNumberOfPoints(), 109744);
  vtkDataArray* ib = g->GetPointData()->GetArray("IBlank");
  ASSERT_NE(ib, nullptr);
  int minus = 0, one = 0;
  for (vtkIdType i = 0; i < ib->GetNumberOfTuples(); ++i)
  {
    const double v = ib->GetComponent(i, 0);
    minus += v == -1;
    one += v == 1;
  }
  ASSERT_EQ(minus, 4332);
  ASSERT_EQ(one, 105412);
  // 630 000 triangles: 24 x 24 keeps the reference (pixels x triangles) quick.
  constexpr int kLoxSize = 24;
  const char* array = "StagnationEnergy"; // Density is 1 everywhere in this file
  double range[2];
  g->GetPointData()->GetArray(array)->GetRange(range, 0);

  // The reference only blanks IBlank == 0 (and ghost HIDDENPOINT/HIDDENCELL,
  // IsCellVisible); the engine's rule is IBlank <= 0. Give the reference a
  // copy in which the IBlank = -1 points also carry the HIDDENPOINT ghost bit,
  // so both see the same blanking.
  auto forRef = vtkSmartPointer<vtkStructuredGrid>::New();
  forRef->DeepCopy(g);
  {
    vtkNew<vtkUnsignedCharArray> ghosts;
    ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
    ghosts->SetNumberOfTuples(forRef->GetNumberOfPoints());
    vtkDataArray* old = forRef->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName());
    for (vtkIdType i = 0; i < forRef->GetNumberOfPoints(); ++i)
    {
      unsigned char v = old ? static_cast<unsigned char>(old->GetComponent(i, 0)) : 0;
      if (ib->GetComponent(i, 0) <= 0)
        v |= vtkDataSetAttributes::HIDDENPOINT;
      ghosts->SetValue(i, v);
    }
    forRef->GetPointData()->AddArray(ghosts);
  }
  const auto img = compareWithReference(
    g, array, false, 0.3, 30, 35, true, "lox post (blanked)", forRef, nullptr, kLoxSize);
  ASSERT_FALSE(img.empty());

  // Blanked cells are outside the grid whatever their values: a copy whose
  // scalars at every blanked point are huge (beyond the transfer function's
  // end, where it is nearly opaque) must render identically.
  auto huge = withBlankedValues(g, array, 1e30);
  double bounds[6];
  g->GetBounds(bounds);
  auto prop = dataProperty(range, 0.3, bounds);
  // Make the top end opaque so that any leak of the huge values shows.
  prop->GetScalarOpacity()->AddPoint(range[1] + 1e-3 * (range[1] - range[0]), 1.0);
  auto renderOf = [&](vtkDataObject* data)
  {
    Render r;
    r.mapper->SelectScalarArray(array);
    r.mapper->SetScalarModeToUsePointFieldData();
    r.mapper->SetInputDataObject(data);
    frame(r.renderer, r.mapper->GetBounds(), 30, 35);
    return r.run(data, prop, kLoxSize, kLoxSize);
  };
  const auto a = renderOf(g);
  const auto b = renderOf(huge);
  ASSERT_EQ(a.size(), std::size_t(4 * kLoxSize * kLoxSize));
  EXPECT_EQ(maxDiff(a, b), 0.0) << "values at blanked points leak into the image";

  // Control: without the IBlank array the same huge values do show, so the
  // comparison above tests something.
  auto unblanked = vtkSmartPointer<vtkStructuredGrid>::New();
  unblanked->DeepCopy(huge);
  unblanked->GetPointData()->RemoveArray("IBlank");
  unblanked->GetPointData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
  const auto c = renderOf(unblanked);
  EXPECT_GT(maxDiff(a, c), 0.1) << "the blanked region is not visible from this camera";
}

TEST(RealData, MultiCombSeamlessAndOrderIndependent)
{
  vtkSmartPointer<vtkStructuredGrid> blocks[3] = { readVts("multicomb/multicomb_0.vts"),
    readVts("multicomb/multicomb_1.vts"), readVts("multicomb/multicomb_2.vts") };
  const int ni[3] = { 6, 8, 9 };
  for (int b = 0; b < 3; ++b)
  {
    ASSERT_NE(blocks[b], nullptr);
    int dims[3];
    blocks[b]->GetDimensions(dims);
    ASSERT_EQ(dims[0], ni[b]);
    ASSERT_EQ(dims[1], 12);
    ASSERT_EQ(dims[2], 9);
  }
  vtkNew<vtkMultiBlockDataSet> mb;
  for (int b = 0; b < 3; ++b)
    mb->SetBlock(b, blocks[b]);
  const auto img = compareWithReference(mb, "Density", false, 0.3, 30, 20, true, "multicomb");
  ASSERT_FALSE(img.empty());

  // The same blocks in another order render the same image.
  vtkNew<vtkMultiBlockDataSet> shuffled;
  shuffled->SetBlock(0, blocks[2]);
  shuffled->SetBlock(1, blocks[0]);
  shuffled->SetBlock(2, blocks[1]);

  // The three blocks glued into one 21 x 12 x 9 grid: where the blocks share
  // an i-plane the merged grid has interior faces, so a seam (crack, doubled
  // or dropped face at a block boundary) shows as a localised difference.
  auto merged = vtkSmartPointer<vtkStructuredGrid>::New();
  const int mi = ni[0] + ni[1] + ni[2] - 2;
  merged->SetDimensions(mi, 12, 9);
  vtkNew<vtkPoints> pts;
  pts->SetNumberOfPoints(vtkIdType(mi) * 12 * 9);
  vtkNew<vtkFloatArray> dens;
  dens->SetName("Density");
  dens->SetNumberOfTuples(pts->GetNumberOfPoints());
  double seamGap = 0;
  for (int b = 0, i0 = 0; b < 3; i0 += ni[b] - 1, ++b)
  {
    vtkDataArray* d = blocks[b]->GetPointData()->GetArray("Density");
    for (int k = 0; k < 9; ++k)
      for (int j = 0; j < 12; ++j)
        for (int i = 0; i < ni[b]; ++i)
        {
          const vtkIdType src = i + ni[b] * (j + 12 * vtkIdType(k));
          const vtkIdType dst = (i0 + i) + mi * (j + 12 * vtkIdType(k));
          double p[3];
          blocks[b]->GetPoint(src, p);
          if (b > 0 && i == 0)
          {
            double q[3];
            pts->GetPoint(dst, q);
            seamGap = std::max(seamGap, std::sqrt(vtkMath::Distance2BetweenPoints(p, q)));
            seamGap = std::max(seamGap, std::abs(dens->GetValue(dst) - d->GetComponent(src, 0)));
          }
          pts->SetPoint(dst, p);
          dens->SetValue(dst, d->GetComponent(src, 0));
        }
  }
  ASSERT_LT(seamGap, 1e-6) << "the blocks do not share their i-planes";
  merged->SetPoints(pts);
  merged->GetPointData()->AddArray(dens);

  double range[2] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MIN };
  for (auto& b : blocks)
  {
    double rr[2];
    b->GetPointData()->GetArray("Density")->GetRange(rr, 0);
    range[0] = std::min(range[0], rr[0]);
    range[1] = std::max(range[1], rr[1]);
  }
  Render r;
  r.mapper->SelectScalarArray("Density");
  r.mapper->SetScalarModeToUsePointFieldData();
  r.mapper->SetInputDataObject(mb);
  double bounds[6];
  r.mapper->GetBounds(bounds);
  frame(r.renderer, bounds, 30, 20);
  auto prop = dataProperty(range, 0.3, bounds);
  const std::vector<float> a = r.run(mb, prop, kSize, kSize);
  const std::vector<float> b = r.run(shuffled, prop, kSize, kSize);
  ASSERT_EQ(a.size(), std::size_t(4 * kSize * kSize));
  EXPECT_EQ(r.mapper->GetLastStateErrors(), 0u) << "shuffled order";
  EXPECT_LT(maxDiff(a, b), 1e-4) << "block order changes the image";
  const std::vector<float> m = r.run(merged, prop, kSize, kSize);
  EXPECT_EQ(r.mapper->GetLastStateErrors(), 0u) << "merged grid";
  // Localised seam errors: no pixel differs from the seamless single grid by
  // more than the float rounding of the (identical) integration.
  EXPECT_LT(maxDiff(a, m), 1e-4) << "multiblock and merged single grid differ (seam)";
  std::printf(
    "[ multicomb ] order diff %.3g, merged-grid diff %.3g\n", maxDiff(a, b), maxDiff(a, m));
}

namespace
{
/// Hexahedra with a negative corner Jacobian: inverted or tangled corners.
/// In can.vtu (a crushed can) these cells fold over themselves (their
/// triangulated boundary self-intersects), so "inside" has no meaning there
/// and no two renderers need agree on them.
std::vector<vtkIdType> foldedHexahedra(vtkUnstructuredGrid* ug)
{
  static const int nb[8][3] = { { 1, 3, 4 }, { 2, 0, 5 }, { 3, 1, 6 }, { 0, 2, 7 }, { 7, 5, 0 },
    { 4, 6, 1 }, { 5, 7, 2 }, { 6, 4, 3 } };
  std::vector<vtkIdType> out;
  for (vtkIdType c = 0; c < ug->GetNumberOfCells(); ++c)
  {
    if (ug->GetCellType(c) != VTK_HEXAHEDRON)
      continue;
    vtkIdType n;
    const vtkIdType* ids;
    ug->GetCellPoints(c, n, ids);
    double p[8][3];
    for (int k = 0; k < 8; ++k)
      ug->GetPoint(ids[k], p[k]);
    bool folded = false;
    for (int k = 0; k < 8; ++k)
    {
      double e[3][3];
      for (int m = 0; m < 3; ++m)
        for (int a = 0; a < 3; ++a)
          e[m][a] = p[nb[k][m]][a] - p[k][a];
      double x[3];
      vtkMath::Cross(e[0], e[1], x);
      folded = folded || vtkMath::Dot(x, e[2]) < 0;
    }
    if (folded)
      out.push_back(c);
  }
  return out;
}

/// A deep copy of ds with the given cells hidden (vtkGhostType HIDDENCELL,
/// honoured by the engine and the reference alike).
vtkSmartPointer<vtkUnstructuredGrid> withHiddenCells(
  vtkUnstructuredGrid* ug, const std::vector<vtkIdType>& cells)
{
  auto c = vtkSmartPointer<vtkUnstructuredGrid>::New();
  c->DeepCopy(ug);
  vtkNew<vtkUnsignedCharArray> ghosts;
  ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
  ghosts->SetNumberOfTuples(c->GetNumberOfCells());
  ghosts->FillValue(0);
  for (vtkIdType id : cells)
    ghosts->SetValue(id, vtkDataSetAttributes::HIDDENCELL);
  c->GetCellData()->AddArray(ghosts);
  return c;
}

} // namespace

TEST(RealData, CanCellScalarsEQPS)
{
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName((kData + "/can/can.vtu").c_str());
  // The file's Exodus information keys need VTK::IOExodus, which is not
  // linked: the reader warns once per key. Nothing this test uses.
  vtkObject::GlobalWarningDisplayOff();
  reader->Update();
  vtkObject::GlobalWarningDisplayOn();
  vtkUnstructuredGrid* ug = reader->GetOutput();
  ASSERT_EQ(ug->GetNumberOfCells(), 4800);
  ASSERT_NE(ug->GetCellData()->GetArray("EQPS"), nullptr);
  vtkDataArray* displ = ug->GetPointData()->GetArray("DISPL");
  ASSERT_NE(displ, nullptr);

  // The points are the crushed (deformed) can: it folds over itself, with 51
  // hexahedra whose corners are inverted and walls pressed into each other
  // (self-contact), so one grid covers some points twice and "inside" is not
  // defined there. Points - DISPL is the undeformed can, a valid hexahedral
  // shell; EQPS is shown on it (cell scalars, constant per cell).
  EXPECT_EQ(foldedHexahedra(ug).size(), 51u);
  auto undeformed = slvscenes::undisplaced(ug, "DISPL");
  ASSERT_NE(undeformed, nullptr);
  ASSERT_TRUE(foldedHexahedra(undeformed).empty());
  compareWithReference(undeformed, "EQPS", true, 0.3, 30, 25, true, "can EQPS undeformed");

  // The crushed can as stored: no exact answer where it overlaps itself, but
  // the image is finite and agrees with the reference away from there.
  Render r;
  r.mapper->SelectScalarArray("EQPS");
  r.mapper->SetScalarModeToUseCellFieldData();
  r.mapper->SetInputDataObject(ug);
  double bounds[6];
  r.mapper->GetBounds(bounds);
  frame(r.renderer, bounds, 30, 25);
  double range[2];
  ug->GetCellData()->GetArray("EQPS")->GetRange(range, 0);
  auto prop = dataProperty(range, 0.3, bounds);
  const auto img = r.run(ug, prop, kSize, kSize);
  ASSERT_EQ(img.size(), std::size_t(4 * kSize * kSize));
  EXPECT_TRUE(allFinite(img));
  slvref::Options opt;
  opt.arrayName = "EQPS";
  opt.cellData = true;
  const auto ref = slvref::Render(ug, prop, r.renderer->GetActiveCamera(), kSize, kSize, opt);
  // Where a ray meets no folded cell (the reference, given only the folded
  // cells, draws nothing there) the crushed can is nearly an ordinary grid.
  // Nearly: walls pressed into each other overlap without an inverted
  // corner, which no cheap test finds. Measured: 1 pixel 1.07e-3 off away
  // from the folds (alpha 0.021 against 0.022), the frame's 11 state errors
  // there and on the folds.
  const std::vector<vtkIdType> folded = foldedHexahedra(ug);
  std::vector<vtkIdType> others;
  for (vtkIdType id = 0, f = 0; id < ug->GetNumberOfCells(); ++id)
    if (f < static_cast<vtkIdType>(folded.size()) && folded[f] == id)
      ++f;
    else
      others.push_back(id);
  const auto foldsOnly = slvref::Render(
    withHiddenCells(ug, others), prop, r.renderer->GetActiveCamera(), kSize, kSize, opt);
  int off = 0, offAwayFromFolds = 0, throughFolds = 0;
  double worstAwayFromFolds = 0;
  for (int p = 0; p < kSize * kSize; ++p)
  {
    double d = 0;
    for (int c = 0; c < 4; ++c)
      d = std::max(d, std::abs(img[4 * p + c] - ref[4 * p + c]));
    const bool fold = foldsOnly[4 * p + 3] > 0;
    throughFolds += fold;
    off += d > kTol;
    offAwayFromFolds += d > kTol && !fold;
    if (!fold)
      worstAwayFromFolds = std::max(worstAwayFromFolds, d);
  }
  const Coverage c = coverage(img);
  EXPECT_GT(c.visible, kSize * kSize / 8);
  EXPECT_LT(throughFolds, c.visible / 2) << "most of the can must be checked tightly";
  EXPECT_LE(offAwayFromFolds, c.visible / 100) << "off the reference on rays that meet no fold";
  EXPECT_LT(worstAwayFromFolds, 2 * kTol) << "on rays that meet no folded cell";
  EXPECT_LT(off, c.visible / 10) << "pixels off the reference on the self-overlapping crushed can";
  std::printf("[ can EQPS as stored (self-overlapping) ] %d of %d visible pixels differ by > %g, "
              "%d of them on the %d rays through folded cells, the worst elsewhere %.3g; state "
              "errors %llu\n",
    off, c.visible, kTol, off - offAwayFromFolds, throughFolds, worstAwayFromFolds,
    static_cast<unsigned long long>(r.mapper->GetLastStateErrors()));
}

namespace
{
vtkSmartPointer<vtkUnstructuredGrid> readPost()
{
  vtkNew<vtkUnstructuredGridReader> reader;
  reader->SetFileName((kData + "/post_tets/post.vtk").c_str());
  reader->Update();
  vtkSmartPointer<vtkUnstructuredGrid> ug = reader->GetOutput();
  return ug;
}

/// Tetrahedra with a face on the O-grid seam of post.vtk (y = 0, x > 0).
std::vector<vtkIdType> seamTets(vtkUnstructuredGrid* ug)
{
  std::vector<vtkIdType> out;
  for (vtkIdType c = 0; c < ug->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    ug->GetCellPoints(c, n, ids);
    int onSeam = 0;
    for (vtkIdType k = 0; k < n; ++k)
    {
      double p[3];
      ug->GetPoint(ids[k], p);
      onSeam += p[1] == 0 && p[0] > 0;
    }
    if (onSeam >= 3)
      out.push_back(c);
  }
  return out;
}
} // namespace

// post.vtk is a tetrahedralised O-grid around the post: the 88 points of the
// seam half-plane y = 0, x > 0 are stored twice (equal coordinates and
// values), and the seam quads are split along different diagonals on its two
// sides. So the mesh has a zero-thickness crack where an exit face of one
// tetrahedron and an entry face of another are coplanar and overlap, and the
// piecewise-linear field is two-valued on the crack (the two triangulations
// of a seam quad interpolate its four values differently). A ray crossing the
// crack must go on through the second tetrahedron; which side's value starts
// that segment is arbitrary (the reference keeps the hit it meets first), so
// pixels whose rays cross the seam are held to kTwoValuedTol, all others to
// kTol.
TEST(RealData, PostTetsPressure)
{
  auto ug = readPost();
  ASSERT_EQ(ug->GetNumberOfCells(), 8750);
  ASSERT_EQ(ug->GetNumberOfPoints(), 2288);
  ASSERT_NE(ug->GetPointData()->GetArray("Pressure"), nullptr);
  // The seam pixels: where the tetrahedra with a face on the seam show.
  const std::vector<vtkIdType> seam = seamTets(ug);
  std::vector<vtkIdType> others;
  for (vtkIdType c = 0, k = 0; c < ug->GetNumberOfCells(); ++c)
    if (k < static_cast<vtkIdType>(seam.size()) && seam[k] == c)
      ++k;
    else
      others.push_back(c);
  auto seamOnly = withHiddenCells(ug, others);
  std::vector<char> seamPixels(kSize * kSize, 0);
  {
    Render r;
    r.mapper->SelectScalarArray("Pressure");
    r.mapper->SetScalarModeToUsePointFieldData();
    r.mapper->SetInputDataObject(ug);
    frame(r.renderer, r.mapper->GetBounds(), 30, 35);
    double range[2];
    ug->GetPointData()->GetArray("Pressure")->GetRange(range, 0);
    auto prop = rampProperty(range[0], range[1], 0.5, 1e-3); // anything inside shows
    slvref::Options opt;
    opt.arrayName = "Pressure";
    const auto mask =
      slvref::Render(seamOnly, prop, r.renderer->GetActiveCamera(), kSize, kSize, opt);
    int n = 0;
    for (int p = 0; p < kSize * kSize; ++p)
      n += seamPixels[p] = mask[4 * p + 3] > 0;
    EXPECT_GT(n, 10);
    EXPECT_LT(n, kSize * kSize / 4);
    std::printf("[ post tets ] %d pixels see the seam\n", n);
  }
  compareWithReference(
    ug, "Pressure", false, 0.3, 30, 35, false, "post tets", nullptr, &seamPixels);
}

TEST(RealData, PostTetsPressureAwayFromTheSeam)
{
  // The same mesh with the 280 tetrahedra that have a face on the seam
  // hidden (vtkGhostType HIDDENCELL, for both renderers): no coincident faces
  // are left, so the mesh is a valid, conforming one with a slot cut out.
  auto ug = readPost();
  const std::vector<vtkIdType> seam = seamTets(ug);
  EXPECT_EQ(seam.size(), 280u);
  auto cut = withHiddenCells(ug, seam);
  compareWithReference(cut, "Pressure", false, 0.3, 30, 35, true, "post tets without the seam");
}

TEST(RealData, PostTetsTwoCellsAcrossTheSeam)
{
  // The smallest case of PostTetsPressure: cells 7545 and 8749 of post.vtk as
  // stored (no shared point ids), touching across the seam plane y = 0.
  auto ug = readPost();
  vtkNew<vtkUnstructuredGrid> two;
  two->SetPoints(ug->GetPoints());
  two->GetPointData()->ShallowCopy(ug->GetPointData());
  vtkNew<vtkIdList> ids;
  for (vtkIdType c : { 7545, 8749 })
  {
    ug->GetCellPoints(c, ids);
    two->InsertNextCell(ug->GetCellType(c), ids);
  }
  Render r;
  r.mapper->SelectScalarArray("Pressure");
  r.mapper->SetScalarModeToUsePointFieldData();
  r.mapper->SetInputDataObject(ug); // the whole post's camera and transfer function
  double bounds[6];
  r.mapper->GetBounds(bounds);
  frame(r.renderer, bounds, 30, 35);
  double range[2];
  ug->GetPointData()->GetArray("Pressure")->GetRange(range, 0);
  auto prop = dataProperty(range, 0.3, bounds);
  const auto img = r.run(two, prop, kSize, kSize);
  ASSERT_EQ(img.size(), std::size_t(4 * kSize * kSize));
  slvref::Options opt;
  opt.arrayName = "Pressure";
  const auto ref = slvref::Render(two, prop, r.renderer->GetActiveCamera(), kSize, kSize, opt);
  const int k = 4 * (11 * kSize + 24); // pixel (24, 11): the ray crosses the seam inside both cells
  EXPECT_GT(ref[k + 3], 0.05);
  // The field is two-valued on the crack (see PostTetsPressure).
  EXPECT_LT(maxDiff(img, ref), kTwoValuedTol)
    << "pixel (24, 11) alpha: engine " << img[k + 3] << ", reference " << ref[k + 3];
}

TEST(RealData, SmallUnstructuredGrids)
{
  // tetraMesh: 160 tetrahedra; CylinderLinear: 1522 tetrahedra (pipe flow).
  for (const char* name : { "tetraMesh.vtk", "CylinderLinear.vtk" })
  {
    vtkNew<vtkUnstructuredGridReader> reader;
    reader->SetFileName((std::string(SCANLINE_DATA_DIR) + "/small_ugrids/" + name).c_str());
    reader->Update();
    vtkUnstructuredGrid* ug = reader->GetOutput();
    ASSERT_GT(ug->GetNumberOfCells(), 0) << name;
    const char* array = ug->GetPointData()->GetArray("vel_norm") ? "vel_norm" : "scalars";
    compareWithReference(ug, array, false, 0.3, 30, 20, true, name);
  }
}
