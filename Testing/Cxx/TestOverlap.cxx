// Intersecting grids: the overlap policies against closed-form answers.
#include "ScanlineTestUtil.h"

#include "vtkScanlineOverlapSource.h"

#include <vtkMultiBlockDataSet.h>

#include <gtest/gtest.h>

using namespace slvt;

namespace
{
vtkSmartPointer<vtkMultiBlockDataSet> blocks(std::initializer_list<vtkDataObject*> parts)
{
  auto mb = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  unsigned k = 0;
  for (vtkDataObject* p : parts)
    mb->SetBlock(k++, p);
  return mb;
}

void tiltedOrtho(vtkCamera* cam)
{
  const double dir[3] = { -0.4, -0.3, -1 }, up[3] = { 0, 1, 0 }, c[3] = { 0, 0, 0 };
  orthoCamera(cam, dir, up, 1.2, c);
}
} // namespace

TEST(Overlap, TwoConstantBoxesEqualTheirUnionUnderAverageAndPriority)
{
  const double ulo[3] = { -0.8, -0.5, -0.5 }, uhi[3] = { 0.8, 0.5, 0.5 };
  const double alo[3] = { -0.8, -0.5, -0.5 }, ahi[3] = { 0.3, 0.5, 0.5 };
  const double blo[3] = { -0.3, -0.5, -0.5 }, bhi[3] = { 0.8, 0.5, 0.5 };
  auto uni = box(ulo, uhi, 2);
  auto a = box(alo, ahi, 4);
  auto b = box(blo, bhi, 3);
  auto both = blocks({ a, b });
  auto prop = constantProperty(0.7);
  for (int policy : { vtkScanlineVolumeMapper::AVERAGE, vtkScanlineVolumeMapper::PRIORITY })
    for (int rule : { vtkScanlineVolumeMapper::FINEST_CELL, vtkScanlineVolumeMapper::BLOCK_ORDER })
    {
      Render r1, r2;
      tiltedOrtho(r1.renderer->GetActiveCamera());
      tiltedOrtho(r2.renderer->GetActiveCamera());
      r2.mapper->SetOverlapPolicy(policy);
      r2.mapper->SetPriorityRule(rule);
      const auto& i1 = r1.run(uni, prop, 48, 48);
      const auto& i2 = r2.run(both, prop, 48, 48);
      // A merge-based renderer would count the overlap twice: alpha there
      // would differ by O(0.3). We require agreement to float precision.
      EXPECT_LT(maxDiff(i1, i2), 1e-5) << "policy " << policy << " rule " << rule;
      EXPECT_EQ(r2.mapper->GetLastStateErrors(), 0u);
      EXPECT_EQ(r2.mapper->GetNumberOfGrids(), 2);
    }
}

TEST(Overlap, SumAddsExtinction)
{
  const double alo[3] = { -0.5, -0.5, -0.5 }, ahi[3] = { 0.5, 0.5, 0.5 };
  const double blo[3] = { -0.5, -0.5, -0.2 }, bhi[3] = { 0.5, 0.5, 0.5 };
  auto both = blocks({ box(alo, ahi, 2), box(blo, bhi, 3) });
  auto prop = constantProperty(0.3);
  Render r;
  const double dir[3] = { 0, 0, -1 }, up[3] = { 0, 1, 0 }, c[3] = { 0, 0, 0 };
  orthoCamera(r.renderer->GetActiveCamera(), dir, up, 1.0, c);
  r.mapper->SetOverlapPolicyToSum();
  const auto& img = r.run(both, prop, 32, 32);
  const double tau = -std::log(0.7);
  // Path 1.0 through A plus 0.7 through B.
  EXPECT_NEAR(img[4 * (16 * 32 + 16) + 3], 1 - std::exp(-tau * 1.7), 1e-5);
  // Average of the same two constant media is just A.
  Render r2;
  orthoCamera(r2.renderer->GetActiveCamera(), dir, up, 1.0, c);
  const auto& img2 = r2.run(both, prop, 32, 32);
  EXPECT_NEAR(img2[4 * (16 * 32 + 16) + 3], 1 - std::exp(-tau * 1.0), 1e-5);
}

TEST(Overlap, ThreeCurvilinearGridsMatchOneGridOfTheSameField)
{
  vtkNew<vtkScanlineOverlapSource> overlap;
  overlap->SetResolution(33);
  overlap->Update();
  vtkNew<vtkScanlineOverlapSource> single;
  single->SetMode(vtkScanlineOverlapSource::SINGLE);
  single->SetResolution(49);
  single->Update();
  double range[2] = { 0, 1 };
  auto prop = rampProperty(range[0], range[1] + 0.5, 0.8, 0.5);
  for (int policy : { vtkScanlineVolumeMapper::AVERAGE, vtkScanlineVolumeMapper::PRIORITY })
  {
    Render r1, r2;
    for (Render* r : { &r1, &r2 })
    {
      vtkCamera* cam = r->renderer->GetActiveCamera();
      cam->SetPosition(2.5, 1.8, 3.2);
      cam->SetFocalPoint(0, 0, 0);
      cam->SetViewUp(0, 1, 0);
      cam->SetViewAngle(40);
    }
    r1.mapper->SetOverlapPolicy(policy);
    const auto& a = r1.run(overlap->GetOutput(), prop, 48, 48);
    const auto& b = r2.run(single->GetOutput(), prop, 48, 48);
    ASSERT_FALSE(a.empty());
    // Both sample one smooth field with piecewise-linear interpolants of
    // spacing ~0.06 (overlapping grids) and 0.04 (single grid): the images
    // differ by the interpolation error of the two discretisations, O(h^2)
    // times the field's curvature, measured here at under 1e-2 per channel.
    std::vector<double> bd(b.begin(), b.end());
    EXPECT_LT(maxDiff(a, bd), 2e-2) << "policy " << policy;
    EXPECT_LT(rmsDiff(a, bd), 3e-3) << "policy " << policy;
    EXPECT_EQ(r1.mapper->GetLastStateErrors(), 0u);
  }
}

TEST(Overlap, FortyOverlappingGridsHaveNoGridLimit)
{
  // The thesis tracked inside/outside in a 32-bit word; 40 overlapping boxes
  // of one constant field must still render as their union.
  auto mb = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  std::vector<vtkSmartPointer<vtkImageData>> parts;
  for (int k = 0; k < 40; ++k)
  {
    const double lo[3] = { -0.8 + 0.02 * k, -0.5, -0.5 }, hi[3] = { -0.3 + 0.02 * k, 0.5, 0.5 };
    parts.push_back(box(lo, hi, 2 + k % 3));
    mb->SetBlock(k, parts.back());
  }
  const double ulo[3] = { -0.8, -0.5, -0.5 }, uhi[3] = { 0.48, 0.5, 0.5 };
  auto uni = box(ulo, uhi, 2);
  auto prop = constantProperty(0.7);
  for (int policy : { vtkScanlineVolumeMapper::AVERAGE, vtkScanlineVolumeMapper::PRIORITY })
  {
    Render r1, r2;
    tiltedOrtho(r1.renderer->GetActiveCamera());
    tiltedOrtho(r2.renderer->GetActiveCamera());
    r2.mapper->SetOverlapPolicy(policy);
    const auto& i1 = r1.run(uni, prop, 40, 40);
    const auto& i2 = r2.run(mb, prop, 40, 40);
    EXPECT_EQ(r2.mapper->GetNumberOfGrids(), 40);
    EXPECT_LT(maxDiff(i1, i2), 1e-5) << "policy " << policy;
    EXPECT_EQ(r2.mapper->GetLastStateErrors(), 0u);
  }
}
