// vtkScanlineVolumeMapper with the volume property's IndependentComponents
// off: 4-component arrays colour directly (RGB) and 2-component arrays
// colour by component 0, the last component giving the opacity, as in VTK's
// other volume mappers. Against the closed form of a slab whose colour is
// linear along the ray, and against plain one-component renders where the
// two must agree.
#include "ScanlineTestUtil.h"

#include <vtkCellData.h>
#include <vtkDataSetTriangleFilter.h>
#include <vtkFloatArray.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

using namespace slvt;

namespace
{
constexpr int kN = 6; ///< points per axis of the box [-0.5, 0.5]^3

/// Front-to-back composite of a colour running linearly from c0 to c1 over
/// length L of constant extinction sigma.
double linearColourIntegral(double c0, double c1, double sigma, double L)
{
  const double k = (c1 - c0) / L;
  const double a = -std::expm1(-sigma * L);
  return c0 * a + k * (a / sigma - L * std::exp(-sigma * L));
}

/// The box with an array "c" of `components` components from f(x, y, z, k).
template<class Array>
vtkSmartPointer<vtkImageData> boxWith(
  int components, const std::function<double(double, double, double, int)>& f)
{
  const double lo[3] = { -0.5, -0.5, -0.5 }, hi[3] = { 0.5, 0.5, 0.5 };
  auto im = box(lo, hi, kN);
  vtkNew<Array> a;
  a->SetName("c");
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(im->GetNumberOfPoints());
  double p[3];
  for (vtkIdType i = 0; i < im->GetNumberOfPoints(); ++i)
  {
    im->GetPoint(i, p);
    for (int k = 0; k < components; ++k)
      a->SetComponent(i, k, f(p[0], p[1], p[2], k));
  }
  im->GetPointData()->AddArray(a);
  return im;
}

struct DRender : Render
{
  vtkNew<MessageCounter> messages;
  DRender()
  {
    mapper->SelectScalarArray("c");
    mapper->SetScalarModeToUsePointFieldData();
    mapper->SetIntegrationMethod(vtkScanlineVolumeMapper::PRE_INTEGRATED);
    mapper->AddObserver(vtkCommand::WarningEvent, messages);
    mapper->AddObserver(vtkCommand::ErrorEvent, messages);
    const double dir[3] = { 0, 0, -1 }, up[3] = { 0, 1, 0 }, focal[3] = { 0, 0, 0 };
    orthoCamera(renderer->GetActiveCamera(), dir, up, 1.0, focal);
  }
};

/// Worst difference from the closed form where the colour is (r, g, b(z))
/// with b linear from bFront at z = 0.5 to bBack at -0.5, over an n x n
/// image inside the box's square.
double slabError(const std::vector<float>& img, int n, double r, double g, double bFront,
  double bBack, double sigma, int& inside)
{
  double worst = 0;
  inside = 0;
  const double a = -std::expm1(-sigma);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
    {
      const double x = -1 + 2.0 * (i + 0.5) / n, y = -1 + 2.0 * (j + 0.5) / n;
      if (std::abs(x) > 0.48 || std::abs(y) > 0.48)
        continue;
      ++inside;
      const double want[4] = { r * a, g * a, linearColourIntegral(bFront, bBack, sigma, 1), a };
      for (int c = 0; c < 4; ++c)
        worst = std::max(worst, std::abs(img[4 * (j * n + i) + c] - want[c]));
    }
  return worst;
}
} // namespace

TEST(vtkScanlineDependentComponents, RgbaBytesColourDirectly)
{
  // RGB bytes (204, 0, 255 (z + 0.5)), exact on the grid points: blue is
  // linear along every ray. Alpha byte 128 through an opacity function of
  // 0.5 on 0..255. The colour function (green) must not show.
  auto im = boxWith<vtkUnsignedCharArray>(4,
    [](double, double, double z, int k) {
      return k == 0 ? 204.0 : k == 1 ? 0.0 : k == 2 ? std::round(255 * (z + 0.5)) : 128.0;
    });
  auto prop = constantProperty(0.5, 0, 255);
  vtkNew<vtkColorTransferFunction> green;
  green->AddRGBPoint(0, 0, 1, 0);
  green->AddRGBPoint(255, 0, 1, 0);
  prop->SetColor(green);
  prop->SetIndependentComponents(0);
  DRender r;
  const std::vector<float>& img = r.run(im, prop, 30, 30);
  ASSERT_EQ(img.size(), 30u * 30u * 4u);
  int inside = 0;
  EXPECT_LT(slabError(img, 30, 0.8, 0, 1, 0, -std::log(0.5), inside), 2e-5);
  EXPECT_GT(inside, 150);
  EXPECT_EQ(r.messages->warnings + r.messages->errors, 0) << r.messages->text;

  // The same box as tetrahedra (the unstructured path).
  vtkNew<vtkDataSetTriangleFilter> tets;
  tets->SetInputData(im);
  tets->Update();
  DRender t;
  const std::vector<float>& timg = t.run(tets->GetOutputDataObject(0), prop, 30, 30);
  EXPECT_LT(slabError(timg, 30, 0.8, 0, 1, 0, -std::log(0.5), inside), 2e-5);

  // Independent components again: the same array's magnitude through the
  // colour function is green, a rebuilt scene.
  prop->SetIndependentComponents(1);
  const std::vector<float>& green2 = r.run(im, prop, 30, 30);
  EXPECT_EQ(green2[4 * (15 * 30 + 15) + 0], 0.0f);
  EXPECT_GT(green2[4 * (15 * 30 + 15) + 1], 0.1f);
}

TEST(vtkScanlineDependentComponents, FloatRgbaIsTakenOnZeroToOneAndClamped)
{
  auto im = boxWith<vtkFloatArray>(4,
    [](double, double, double z, int k) {
      return k == 0 ? 1.7 : k == 1 ? 0.25 : k == 2 ? (0.5 - z) : 0.3;
    });
  auto prop = constantProperty(0.6, 0, 1);
  prop->SetIndependentComponents(0);
  DRender r;
  const std::vector<float>& img = r.run(im, prop, 30, 30);
  int inside = 0;
  // Red 1.7 clamps to 1; blue runs from 0 at the front to 1 at the back.
  EXPECT_LT(slabError(img, 30, 1.0, 0.25, 0, 1, -std::log(0.4), inside), 2e-5);
  EXPECT_GT(inside, 150);
}

TEST(vtkScanlineDependentComponents, TwoComponentsColourByTheFirstAndOpacityByTheSecond)
{
  // Both components the same field s: the plain image of s.
  const auto s = [](double x, double y, double z) { return 0.5 + 0.3 * x - 0.2 * y + 0.4 * z; };
  auto both =
    boxWith<vtkFloatArray>(2, [&](double x, double y, double z, int) { return s(x, y, z); });
  auto plain =
    boxWith<vtkFloatArray>(1, [&](double x, double y, double z, int) { return s(x, y, z); });
  auto prop = rampProperty(0, 1, 0.9, 0.5);
  DRender a, b;
  vtkCamera* cam = a.renderer->GetActiveCamera();
  cam->SetParallelProjection(0);
  cam->SetPosition(1.3, 0.8, 2.5);
  b.renderer->GetActiveCamera()->DeepCopy(cam);
  const std::vector<float> want = b.run(plain, prop, 40, 40);
  prop->SetIndependentComponents(0);
  const std::vector<float> got = a.run(both, prop, 40, 40);
  ASSERT_EQ(got.size(), want.size());
  EXPECT_LT(maxDiff(got, want), 2e-6);

  // The opacity follows component 1 alone: with component 0 changed the
  // alpha channel is bit for bit the same, the colour is not.
  auto other = boxWith<vtkFloatArray>(
    2, [&](double x, double y, double z, int k) { return k == 0 ? 1 - s(x, y, z) : s(x, y, z); });
  DRender c;
  c.renderer->GetActiveCamera()->DeepCopy(cam);
  const std::vector<float> changed = c.run(other, prop, 40, 40);
  ASSERT_EQ(changed.size(), got.size());
  double colourDiff = 0;
  for (std::size_t k = 0; k < got.size(); ++k)
  {
    if (k % 4 == 3)
      ASSERT_EQ(changed[k], got[k]) << k;
    else
      colourDiff = std::max(colourDiff, double(std::abs(changed[k] - got[k])));
  }
  EXPECT_GT(colourDiff, 0.05);
}

TEST(vtkScanlineDependentComponents, OtherComponentCountsRenderAsIndependentWithAWarning)
{
  auto im = boxWith<vtkFloatArray>(
    3, [](double, double, double z, int k) { return k == 2 ? z + 0.5 : 0.1; });
  auto prop = rampProperty(0, 1, 0.9, 0.5);
  DRender a, b;
  a.mapper->SetVectorModeToComponent();
  a.mapper->SetVectorComponent(2);
  b.mapper->SetVectorModeToComponent();
  b.mapper->SetVectorComponent(2);
  const std::vector<float> want = b.run(im, prop, 24, 24);
  prop->SetIndependentComponents(0);
  const std::vector<float> got = a.run(im, prop, 24, 24);
  EXPECT_EQ(maxDiff(got, want), 0.0);
  EXPECT_EQ(a.messages->warnings, 1) << a.messages->text;
  EXPECT_NE(a.messages->text.find("need 2 or 4"), std::string::npos) << a.messages->text;
}

TEST(vtkScanlineDependentComponents, CellArraysColourPerCell)
{
  const double lo[3] = { -0.5, -0.5, -0.5 }, hi[3] = { 0.5, 0.5, 0.5 };
  auto im = box(lo, hi, 3);
  vtkNew<vtkUnsignedCharArray> a;
  a->SetName("c");
  a->SetNumberOfComponents(4);
  for (vtkIdType c = 0; c < im->GetNumberOfCells(); ++c)
    a->InsertNextTuple4(51, 102, 153, 255);
  im->GetCellData()->AddArray(a);
  auto prop = constantProperty(0.5, 0, 255);
  prop->SetIndependentComponents(0);
  DRender r;
  r.mapper->SetScalarModeToUseCellFieldData();
  const std::vector<float>& img = r.run(im, prop, 20, 20);
  ASSERT_EQ(img.size(), 20u * 20u * 4u);
  const float* px = &img[4 * (10 * 20 + 10)];
  EXPECT_NEAR(px[0], 0.2 * 0.5, 1e-6);
  EXPECT_NEAR(px[1], 0.4 * 0.5, 1e-6);
  EXPECT_NEAR(px[2], 0.6 * 0.5, 1e-6);
  EXPECT_NEAR(px[3], 0.5, 1e-6);
}

TEST(vtkScanlineSeparateOpacity, TheOpacityArrayGivesTheOpacityAndTheScalarsTheColour)
{
  const auto s = [](double x, double y, double z) { return 0.5 + 0.3 * x - 0.2 * y + 0.4 * z; };
  const auto t = [](double x, double y, double z) { return 0.5 - 0.35 * x + 0.3 * z; };
  auto im =
    boxWith<vtkFloatArray>(1, [&](double x, double y, double z, int) { return s(x, y, z); });
  // "o": 3 components, t in component 1; "m": t as the magnitude of (0.6 t, 0.8 t).
  vtkNew<vtkFloatArray> o, m;
  o->SetName("o");
  o->SetNumberOfComponents(3);
  m->SetName("m");
  m->SetNumberOfComponents(2);
  double p[3];
  for (vtkIdType i = 0; i < im->GetNumberOfPoints(); ++i)
  {
    im->GetPoint(i, p);
    const double v = t(p[0], p[1], p[2]);
    o->InsertNextTuple3(9, v, -9);
    m->InsertNextTuple2(0.6 * v, 0.8 * v);
  }
  im->GetPointData()->AddArray(o);
  im->GetPointData()->AddArray(m);
  auto same =
    boxWith<vtkFloatArray>(1, [&](double x, double y, double z, int) { return s(x, y, z); });
  auto prop = rampProperty(0, 1, 0.9, 0.5);

  // The opacity array equal to the scalars: the plain image.
  DRender plain, a;
  a.mapper->SelectOpacityArray("c");
  const std::vector<float> want = plain.run(same, prop, 40, 40);
  const std::vector<float> got = a.run(im, prop, 40, 40);
  EXPECT_LT(maxDiff(got, want), 2e-6);

  // Component 1 of "o" and the magnitude of "m" are the same field t: the
  // same image, whose alpha is that of t's own render and whose colour is s's.
  DRender b, c;
  b.mapper->SelectOpacityArray("o");
  b.mapper->SetOpacityArrayComponent(1);
  c.mapper->SelectOpacityArray("m");
  c.mapper->SetOpacityArrayComponent(-1);
  const std::vector<float> byComponent = b.run(im, prop, 40, 40);
  const std::vector<float> byMagnitude = c.run(im, prop, 40, 40);
  EXPECT_LT(maxDiff(byComponent, byMagnitude), 1e-6);
  auto tField =
    boxWith<vtkFloatArray>(1, [&](double x, double y, double z, int) { return t(x, y, z); });
  DRender d;
  const std::vector<float> tAlone = d.run(tField, prop, 40, 40);
  ASSERT_EQ(tAlone.size(), byComponent.size());
  double alphaDiff = 0, colourDiff = 0;
  for (std::size_t k = 0; k < tAlone.size(); ++k)
    (k % 4 == 3 ? alphaDiff : colourDiff) =
      std::max(k % 4 == 3 ? alphaDiff : colourDiff, double(std::abs(tAlone[k] - byComponent[k])));
  EXPECT_LT(alphaDiff, 1e-6);
  EXPECT_GT(colourDiff, 0.02) << "the colour is the scalars', not the opacity array's";
  EXPECT_EQ(b.messages->warnings + b.messages->errors, 0) << b.messages->text;

  // No such array, or one of another association: an error naming the
  // block and the array, nothing drawn.
  DRender e;
  e.mapper->SelectOpacityArray("nope");
  e.run(im, prop, 16, 16);
  EXPECT_GE(e.messages->errors, 1);
  EXPECT_NE(e.messages->text.find("no point array 'nope' for the opacity"), std::string::npos)
    << e.messages->text;
}

TEST(vtkScanlineSeparateOpacity, SettingsClampAndPrint)
{
  vtkNew<vtkScanlineVolumeMapper> m;
  EXPECT_STREQ(m->GetOpacityArrayName(), "");
  EXPECT_EQ(m->GetOpacityArrayComponent(), slv::settings::opacityArrayComponent.byDefault);
  m->SetOpacityArrayComponent(-7);
  EXPECT_EQ(m->GetOpacityArrayComponent(), -1);
  m->SetOpacityArrayComponent(5000);
  EXPECT_EQ(m->GetOpacityArrayComponent(), 1023);
  const vtkMTimeType before = m->GetMTime();
  m->SelectOpacityArray(nullptr);
  EXPECT_EQ(m->GetMTime(), before) << "no change, no Modified";
  m->SelectOpacityArray("o");
  EXPECT_GT(m->GetMTime(), before);
  std::ostringstream os;
  m->Print(os);
  EXPECT_NE(os.str().find("OpacityArrayName: o"), std::string::npos);
}
