// vtkScanlineVolumeMapper's scalars from multi-component arrays (VectorMode,
// VectorComponent) and its ghost cells (vtkGhostType DUPLICATECELL, HIDDEN
// cells and points): each rendered exactly as the equivalent plain input.
#include "ScanlineTestUtil.h"

#include "vtkScanlineKdTreeFilter.h"

#include <vtkAppendFilter.h>
#include <vtkCellData.h>
#include <vtkDataSetAttributes.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkPoints.h>
#include <vtkStructuredGrid.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <gtest/gtest.h>

#include <random>
#include <sstream>

using namespace slvt;

namespace
{
constexpr int kN = 6; ///< cells per axis of the whole domain [-1, 1]^3

/// Fixed pseudo-random vectors per global point (seed 20240611), so that
/// blocks sharing points share their values, plus a smooth part.
struct Field
{
  std::vector<std::array<float, 4>> v;
  Field()
  {
    std::mt19937 rng(20240611);
    std::uniform_real_distribution<float> d(-0.3f, 0.3f);
    v.resize((kN + 1) * (kN + 1) * (kN + 1));
    for (std::size_t p = 0; p < v.size(); ++p)
    {
      const int i = p % (kN + 1), j = (p / (kN + 1)) % (kN + 1), k = p / ((kN + 1) * (kN + 1));
      v[p] = { 0.4f + 0.1f * i + d(rng), -0.3f + 0.05f * j + d(rng), 0.2f * k - 0.5f + d(rng),
        0.7f + d(rng) };
    }
  }
  const std::array<float, 4>& at(int i, int j, int k) const
  {
    return v[i + (kN + 1) * (j + (kN + 1) * k)];
  }
};

/// What the scene builder renders of (x, y, z[, w]) under MAGNITUDE: the
/// root of the sum of squares in double, in component order.
float magnitude(const std::array<float, 4>& c, int n)
{
  double s = 0;
  for (int q = 0; q < n; ++q)
    s += double(c[q]) * double(c[q]);
  return static_cast<float>(std::sqrt(s));
}

enum class Scalars
{
  Vector,    ///< "V", 3 components
  Vector4,   ///< "V", 4 components
  Magnitude, ///< "V", 1 component: |V| of the 3 components
  Magnitude4,
  Z,    ///< "V", 1 component: V's component 2
  First ///< "V", 1 component: V's component 0
};

/// The curvilinear block of global point layers x in [i0, i1] (whole y, z)
/// with point array "V" as `what` says.
vtkSmartPointer<vtkStructuredGrid> block(int i0, int i1, Scalars what)
{
  static const Field field;
  auto sg = vtkSmartPointer<vtkStructuredGrid>::New();
  sg->SetDimensions(i1 - i0 + 1, kN + 1, kN + 1);
  vtkNew<vtkPoints> pts;
  vtkNew<vtkFloatArray> v;
  v->SetName("V");
  const int nc = what == Scalars::Vector ? 3 : what == Scalars::Vector4 ? 4 : 1;
  v->SetNumberOfComponents(nc);
  const double h = 2.0 / kN;
  for (int k = 0; k <= kN; ++k)
    for (int j = 0; j <= kN; ++j)
      for (int i = i0; i <= i1; ++i)
      {
        // A gently curved grid, so that the curvilinear path is exercised.
        const double x = -1 + h * i, y = -1 + h * j, z = -1 + h * k;
        pts->InsertNextPoint(x + 0.05 * y * z, y + 0.04 * x * x, z);
        const std::array<float, 4>& c = field.at(i, j, k);
        switch (what)
        {
          case Scalars::Vector:
          case Scalars::Vector4:
            v->InsertNextTypedTuple(c.data());
            break;
          case Scalars::Magnitude:
            v->InsertNextValue(magnitude(c, 3));
            break;
          case Scalars::Magnitude4:
            v->InsertNextValue(magnitude(c, 4));
            break;
          case Scalars::Z:
            v->InsertNextValue(c[2]);
            break;
          case Scalars::First:
            v->InsertNextValue(c[0]);
            break;
        }
      }
  sg->SetPoints(pts);
  sg->GetPointData()->AddArray(v);
  return sg;
}

/// The same block as an unstructured grid of hexahedra (same point order).
vtkSmartPointer<vtkUnstructuredGrid> unstructured(vtkDataSet* ds)
{
  vtkNew<vtkAppendFilter> append;
  append->AddInputData(ds);
  append->Update();
  auto ug = vtkSmartPointer<vtkUnstructuredGrid>::New();
  ug->ShallowCopy(append->GetOutput());
  return ug;
}

/// Flags the cells of `ds` whose global x layer is outside [own0, own1)
/// (the block starts at layer i0) with `bits`.
void flagCells(vtkDataSet* ds, int i0, int own0, int own1, unsigned char bits)
{
  vtkNew<vtkUnsignedCharArray> g;
  g->SetName(vtkDataSetAttributes::GhostArrayName());
  g->SetNumberOfTuples(ds->GetNumberOfCells());
  const int ni = static_cast<int>(ds->GetNumberOfCells() / (kN * kN));
  for (vtkIdType c = 0; c < ds->GetNumberOfCells(); ++c)
  {
    const int i = i0 + static_cast<int>(c % ni);
    g->SetValue(c, i < own0 || i >= own1 ? bits : 0);
  }
  ds->GetCellData()->AddArray(g);
}

/// Flags the points of `ds` whose global x layer is outside [own0, own1]
/// with `bits`.
void flagPoints(vtkDataSet* ds, int i0, int own0, int own1, unsigned char bits)
{
  vtkNew<vtkUnsignedCharArray> g;
  g->SetName(vtkDataSetAttributes::GhostArrayName());
  g->SetNumberOfTuples(ds->GetNumberOfPoints());
  const int ni = static_cast<int>(ds->GetNumberOfPoints() / ((kN + 1) * (kN + 1)));
  for (vtkIdType p = 0; p < ds->GetNumberOfPoints(); ++p)
  {
    const int i = i0 + static_cast<int>(p % ni);
    g->SetValue(p, i < own0 || i > own1 ? bits : 0);
  }
  ds->GetPointData()->AddArray(g);
}

vtkSmartPointer<vtkMultiBlockDataSet> blocks(vtkDataSet* a, vtkDataSet* b)
{
  auto mb = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  mb->SetBlock(0, a);
  if (b)
    mb->SetBlock(1, b);
  return mb;
}

/// A render of `data`'s point array "V" from a fixed perspective view.
struct VRender : Render
{
  vtkNew<MessageCounter> messages;
  VRender()
  {
    mapper->SelectScalarArray("V");
    mapper->SetScalarModeToUsePointFieldData();
    mapper->AddObserver(vtkCommand::WarningEvent, messages);
    mapper->AddObserver(vtkCommand::ErrorEvent, messages);
    vtkCamera* cam = renderer->GetActiveCamera();
    cam->SetPosition(2.2, 1.6, 3.1);
    cam->SetFocalPoint(0, 0, 0);
    cam->SetViewUp(0, 1, 0);
  }
  std::vector<float> of(vtkDataObject* data, double lo, double hi)
  {
    auto prop = rampProperty(lo, hi, 0.9, 0.4);
    return run(data, prop, 48, 40);
  }
};

double total(const std::vector<float>& img)
{
  double s = 0;
  for (float v : img)
    s += v;
  return s;
}
} // namespace

TEST(vtkScanlineVectors, SettingsFollowTheTable)
{
  vtkNew<vtkScanlineVolumeMapper> m;
  EXPECT_EQ(m->GetVectorMode(), vtkScanlineVolumeMapper::DISABLED);
  EXPECT_EQ(m->GetVectorComponent(), 0);
  m->SetVectorMode(7);
  EXPECT_EQ(m->GetVectorMode(), vtkScanlineVolumeMapper::COMPONENT);
  m->SetVectorMode(-9);
  EXPECT_EQ(m->GetVectorMode(), vtkScanlineVolumeMapper::DISABLED);
  m->SetVectorComponent(-2);
  EXPECT_EQ(m->GetVectorComponent(), 0);
  m->SetVectorComponent(1 << 20);
  EXPECT_EQ(m->GetVectorComponent(), slv::settings::vectorComponent.hi);
  m->SetVectorModeToMagnitude();
  std::ostringstream os;
  m->Print(os);
  EXPECT_NE(os.str().find("VectorMode: Magnitude"), std::string::npos);
  EXPECT_NE(os.str().find("VectorComponent: "), std::string::npos);
}

TEST(vtkScanlineVectors, MagnitudeEqualsTheMagnitudeAsScalars)
{
  for (bool curvilinear : { true, false })
  {
    SCOPED_TRACE(curvilinear ? "curvilinear" : "unstructured");
    vtkSmartPointer<vtkDataSet> vec = block(0, kN, Scalars::Vector);
    vtkSmartPointer<vtkDataSet> mag = block(0, kN, Scalars::Magnitude);
    if (!curvilinear)
    {
      vec = unstructured(vec);
      mag = unstructured(mag);
    }
    VRender a, b, c;
    a.mapper->SetVectorModeToMagnitude();
    const auto& vi = a.of(vec, 0, 1.6);
    const auto& si = b.of(mag, 0, 1.6);
    ASSERT_FALSE(si.empty());
    EXPECT_GT(total(si), 10.0);
    EXPECT_EQ(maxDiff(vi, si), 0.0) << "bit-identical to the magnitude as a scalar array";
    // Component 0, the default, is another image.
    const auto& ci = c.of(vec, 0, 1.6);
    EXPECT_GT(maxDiff(ci, si), 0.05);
    EXPECT_EQ(a.messages->warnings + a.messages->errors, 0) << a.messages->text;
  }
}

TEST(vtkScanlineVectors, ComponentEqualsThatComponentAsScalars)
{
  for (bool curvilinear : { true, false })
  {
    SCOPED_TRACE(curvilinear ? "curvilinear" : "unstructured");
    vtkSmartPointer<vtkDataSet> vec = block(0, kN, Scalars::Vector);
    vtkSmartPointer<vtkDataSet> z = block(0, kN, Scalars::Z);
    vtkSmartPointer<vtkDataSet> x = block(0, kN, Scalars::First);
    if (!curvilinear)
    {
      vec = unstructured(vec);
      z = unstructured(z);
      x = unstructured(x);
    }
    VRender a, b, c, d;
    a.mapper->SetVectorModeToComponent();
    a.mapper->SetVectorComponent(2);
    const auto& vi = a.of(vec, -0.8, 1.2);
    const auto& zi = b.of(z, -0.8, 1.2);
    EXPECT_GT(total(zi), 10.0);
    EXPECT_EQ(maxDiff(vi, zi), 0.0) << "bit-identical to component 2 as a scalar array";
    // DISABLED (the default) renders component 0, as before VectorMode.
    const auto& di = c.of(vec, -0.8, 1.2);
    const auto& xi = d.of(x, -0.8, 1.2);
    EXPECT_EQ(maxDiff(di, xi), 0.0);
    EXPECT_GT(maxDiff(di, zi), 0.05);
  }
}

TEST(vtkScanlineVectors, OtherComponentCountsAndOutOfRangeComponents)
{
  // Four components: the magnitude over all four.
  VRender a, b;
  a.mapper->SetVectorModeToMagnitude();
  EXPECT_EQ(maxDiff(a.of(block(0, kN, Scalars::Vector4), 0, 2),
              b.of(block(0, kN, Scalars::Magnitude4), 0, 2)),
    0.0);
  // Component 5 of a 3-component array: its last, with a warning naming
  // the block.
  VRender c, d;
  c.mapper->SetVectorModeToComponent();
  c.mapper->SetVectorComponent(5);
  EXPECT_EQ(maxDiff(c.of(blocks(block(0, kN, Scalars::Vector), nullptr), -0.8, 1.2),
              d.of(block(0, kN, Scalars::Z), -0.8, 1.2)),
    0.0);
  EXPECT_EQ(c.messages->warnings, 1);
  EXPECT_NE(c.messages->text.find("block 1:"), std::string::npos) << c.messages->text; // flat index
  EXPECT_NE(c.messages->text.find("component 2 rendered"), std::string::npos) << c.messages->text;
  // A one-component array renders as it is in every mode (no absolute
  // value under MAGNITUDE, no clamped component).
  const auto& plain = VRender().of(block(0, kN, Scalars::First), -0.8, 1.2);
  for (int mode : { 0, 1 })
  {
    VRender e;
    e.mapper->SetVectorMode(mode);
    e.mapper->SetVectorComponent(2);
    EXPECT_EQ(maxDiff(e.of(block(0, kN, Scalars::First), -0.8, 1.2), plain), 0.0) << mode;
    EXPECT_EQ(e.messages->warnings, 0) << e.messages->text;
  }
}

TEST(vtkScanlineVectors, ANewModeRebuildsTheScalars)
{
  auto vec = block(0, kN, Scalars::Vector);
  VRender r;
  const std::vector<float> first = r.of(vec, 0, 1.6);
  r.mapper->SetVectorModeToMagnitude();
  const std::vector<float> mag = r.of(vec, 0, 1.6);
  EXPECT_EQ(r.mapper->GetSceneBuildCount(), 2);
  EXPECT_EQ(maxDiff(mag, VRender().of(block(0, kN, Scalars::Magnitude), 0, 1.6)), 0.0);
  EXPECT_GT(maxDiff(first, mag), 0.05);
}

namespace
{
/// Two blocks splitting the domain at global layer kN / 2, each with one
/// layer of its neighbour's cells flagged `bits` (a ghost layer), or none.
vtkSmartPointer<vtkMultiBlockDataSet> split(bool ghosts, unsigned char bits, bool curvilinear)
{
  const int m = kN / 2;
  vtkSmartPointer<vtkDataSet> a = block(0, ghosts ? m + 1 : m, Scalars::First);
  vtkSmartPointer<vtkDataSet> b = block(ghosts ? m - 1 : m, kN, Scalars::First);
  if (!curvilinear)
  {
    a = unstructured(a);
    b = unstructured(b);
  }
  if (ghosts)
  {
    flagCells(a, 0, 0, m, bits);
    flagCells(b, m - 1, m, kN, bits);
  }
  return blocks(a, b);
}
} // namespace

TEST(vtkScanlineGhosts, DuplicateCellsCountOnceUnderSum)
{
  for (bool curvilinear : { true, false })
  {
    SCOPED_TRACE(curvilinear ? "curvilinear" : "unstructured");
    VRender a, b;
    a.mapper->SetOverlapPolicyToSum();
    b.mapper->SetOverlapPolicyToSum();
    const auto& withGhosts =
      a.of(split(true, vtkDataSetAttributes::DUPLICATECELL, curvilinear), -0.8, 1.2);
    const auto& without = b.of(split(false, 0, curvilinear), -0.8, 1.2);
    EXPECT_GT(total(without), 10.0);
    EXPECT_EQ(maxDiff(withGhosts, without), 0.0) << "the ghost layer counted twice";
    EXPECT_EQ(a.mapper->GetLastFragmentCount(), b.mapper->GetLastFragmentCount());
    // Skipping ghosts is normal: nothing to say.
    EXPECT_EQ(a.messages->warnings + a.messages->errors, 0) << a.messages->text;
  }
}

TEST(vtkScanlineGhosts, HiddenCellsAndHiddenPointsAreSkipped)
{
  const int m = kN / 2;
  for (bool curvilinear : { true, false })
  {
    SCOPED_TRACE(curvilinear ? "curvilinear" : "unstructured");
    VRender plain;
    plain.mapper->SetOverlapPolicyToSum();
    const auto& expected = plain.of(split(false, 0, curvilinear), -0.8, 1.2);
    // The extra layers hidden cell by cell.
    VRender cells;
    cells.mapper->SetOverlapPolicyToSum();
    EXPECT_EQ(
      maxDiff(
        cells.of(split(true, vtkDataSetAttributes::HIDDENCELL, curvilinear), -0.8, 1.2), expected),
      0.0);
    // The extra layers' outer points hidden: every cell using one is out,
    // which is exactly the extra layer.
    vtkSmartPointer<vtkDataSet> a = block(0, m + 1, Scalars::First);
    vtkSmartPointer<vtkDataSet> b = block(m - 1, kN, Scalars::First);
    if (!curvilinear)
    {
      a = unstructured(a);
      b = unstructured(b);
    }
    flagPoints(a, 0, 0, m, vtkDataSetAttributes::HIDDENPOINT);
    flagPoints(b, m - 1, m, kN, vtkDataSetAttributes::HIDDENPOINT);
    VRender points;
    points.mapper->SetOverlapPolicyToSum();
    EXPECT_EQ(maxDiff(points.of(blocks(a, b), -0.8, 1.2), expected), 0.0);
    EXPECT_EQ(cells.messages->warnings + points.messages->warnings, 0)
      << cells.messages->text << points.messages->text;
  }
}

TEST(vtkScanlineGhosts, ABlockOfGhostsOnlyIsSkippedSilently)
{
  auto own = block(0, kN, Scalars::First);
  auto ghost = block(0, kN, Scalars::First);
  flagCells(ghost, 0, 0, 0, vtkDataSetAttributes::DUPLICATECELL); // every cell
  VRender a, b;
  a.mapper->SetOverlapPolicyToSum();
  b.mapper->SetOverlapPolicyToSum();
  EXPECT_EQ(maxDiff(a.of(blocks(own, ghost), -0.8, 1.2), b.of(own, -0.8, 1.2)), 0.0);
  EXPECT_EQ(a.mapper->GetNumberOfGrids(), 1);
  EXPECT_EQ(a.messages->warnings + a.messages->errors, 0) << a.messages->text;
}

TEST(vtkScanlineGhosts, TheKdTreeIndexesTheSameCells)
{
  // The filter builds its triangles with the mapper's scene builder: the
  // same cells, so its signatures match and culling keeps the image.
  auto input = split(true, vtkDataSetAttributes::DUPLICATECELL, true);
  vtkNew<vtkScanlineKdTreeFilter> tree;
  tree->SetInputData(input);
  tree->Update();
  VRender withTree, without;
  withTree.mapper->SetOverlapPolicyToSum();
  without.mapper->SetOverlapPolicyToSum();
  withTree.mapper->CroppingOn();
  withTree.mapper->SetCroppingRegionFlagsToSubVolume();
  withTree.mapper->SetCroppingRegionPlanes(-2, 2, -2, 2, -2, 2);
  const auto& ti = withTree.of(tree->GetOutputDataObject(0), -0.8, 1.2);
  EXPECT_TRUE(withTree.mapper->GetKdTreeInUse()) << withTree.messages->text;
  EXPECT_EQ(maxDiff(ti, without.of(split(false, 0, true), -0.8, 1.2)), 0.0);
  EXPECT_EQ(withTree.messages->warnings, 0) << withTree.messages->text;
}
