// vtkScanlineKdTreeFilter and the mapper's use of its tree (thesis 3.4).
#include "ScanlineTestUtil.h"

#include "vtkScanlineKdTreeBuilder.h"
#include "vtkScanlineKdTreeFilter.h"
#include "vtkScanlineOverlapSource.h"

#include <vtkFieldData.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkMultiBlockPLOT3DReader.h>
#include <vtkPassThrough.h>
#include <vtkStructuredGrid.h>
#include <vtkTransform.h>
#include <vtkTransformFilter.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

using namespace slvt;

namespace
{
const std::string kData = SCANLINE_DATA_DIR;

void perspective(vtkCamera* cam, double x, double y, double z, double angle = 35)
{
  cam->SetPosition(x, y, z);
  cam->SetFocalPoint(0, 0, 0);
  cam->SetViewUp(0, 1, 0);
  cam->SetViewAngle(angle);
}

vtkSmartPointer<vtkDataObject> demo(int resolution, bool withTree, int leaf = 64)
{
  vtkNew<vtkScanlineOverlapSource> src;
  src->SetResolution(resolution);
  if (!withTree)
  {
    src->Update();
    return src->GetOutputDataObject(0);
  }
  vtkNew<vtkScanlineKdTreeFilter> kd;
  kd->SetInputConnection(src->GetOutputPort());
  kd->SetLeafThreshold(leaf);
  kd->Update();
  return kd->GetOutputDataObject(0);
}

vtkSmartPointer<vtkDataObject> bluntFin(bool withTree)
{
  vtkNew<vtkMultiBlockPLOT3DReader> r;
  r->SetXYZFileName((kData + "/bluntfin/bluntfinxyz.bin").c_str());
  r->SetQFileName((kData + "/bluntfin/bluntfinq.bin").c_str());
  r->AutoDetectFormatOff();
  r->BinaryFileOn();
  r->MultiGridOff();
  r->HasByteCountOff();
  r->SetIBlanking(0);
  r->SetByteOrderToBigEndian();
  r->DoublePrecisionOff();
  r->SetScalarFunctionNumber(100);
  if (!withTree)
  {
    r->Update();
    return r->GetOutputDataObject(0);
  }
  vtkNew<vtkScanlineKdTreeFilter> kd;
  kd->SetInputConnection(r->GetOutputPort());
  kd->Update();
  return kd->GetOutputDataObject(0);
}

double covered(const std::vector<float>& img)
{
  double c = 0;
  for (std::size_t k = 3; k < img.size(); k += 4)
    c += img[k] > 1e-3;
  return c;
}

double rms(const std::vector<float>& a, const std::vector<float>& b)
{
  double s = 0;
  for (std::size_t k = 0; k < a.size(); ++k)
    s += double(a[k] - b[k]) * (a[k] - b[k]);
  return std::sqrt(s / std::max<std::size_t>(1, a.size()));
}
} // namespace

TEST(vtkScanlineKdTreeFilter, AttachesATreeThatSurvivesCopiesAndLeavesTheInputAlone)
{
  vtkNew<vtkScanlineOverlapSource> src;
  src->SetResolution(9);
  vtkNew<vtkScanlineKdTreeFilter> kd;
  kd->SetInputConnection(src->GetOutputPort());
  kd->SetLeafThreshold(32);
  kd->Update();
  auto* out = vtkMultiBlockDataSet::SafeDownCast(kd->GetOutputDataObject(0));
  ASSERT_NE(out, nullptr) << "same type as the input";
  EXPECT_EQ(out->GetNumberOfBlocks(), 3u);
  EXPECT_TRUE(vtkScanlineKdTreeBuilder::HasTree(out));
  EXPECT_FALSE(vtkScanlineKdTreeBuilder::HasTree(src->GetOutputDataObject(0)))
    << "the input is not modified";
  EXPECT_GT(kd->GetNumberOfNodes(), 10);
  EXPECT_GT(kd->GetNumberOfTriangles(), 1000);
  EXPECT_EQ(kd->GetNumberOfFields(), 2) << "Field (points) and CellField (cells)";

  vtkNew<vtkMultiBlockDataSet> shallow, deep;
  shallow->ShallowCopy(out);
  deep->DeepCopy(out);
  vtkNew<vtkPassThrough> pass;
  pass->SetInputConnection(kd->GetOutputPort());
  pass->Update();
  for (vtkDataObject* d : { static_cast<vtkDataObject*>(shallow), static_cast<vtkDataObject*>(deep),
         pass->GetOutputDataObject(0) })
  {
    EXPECT_TRUE(vtkScanlineKdTreeBuilder::HasTree(d));
    Render r;
    perspective(r.renderer->GetActiveCamera(), 2.2, 1.6, 3.0);
    r.run(d, rampProperty(0, 1.2, 0.8, 0.5), 16, 16);
    EXPECT_TRUE(r.mapper->GetKdTreeInUse());
  }

  // Built once: a camera change renders, but never re-executes the filter.
  const vtkMTimeType t = kd->GetOutputDataObject(0)->GetMTime();
  Render r;
  r.mapper->SetInputConnection(kd->GetOutputPort());
  r.volume->SetProperty(rampProperty(0, 1.2, 0.8, 0.5));
  vtkNew<vtkImageData> img;
  for (double x : { 2.2, -1.0, 0.5 })
  {
    perspective(r.renderer->GetActiveCamera(), x, 1.6, 3.0);
    ASSERT_TRUE(r.mapper->RenderToImage(r.renderer, r.volume, 16, 16, img));
  }
  EXPECT_EQ(kd->GetOutputDataObject(0)->GetMTime(), t);
  EXPECT_EQ(r.mapper->GetSceneBuildCount(), 1);
}

TEST(vtkScanlineKdTreeFilter, CoveringRestrictBoxWithTreeIsBitwiseTheUntreedImage)
{
  auto plain = demo(13, false), treed = demo(13, true);
  auto prop = rampProperty(0, 1.2, 0.8, 0.5);
  vtkTypeUInt64 culled = 0;
  for (double angle : { 35.0, 4.0, 2.0, 1.0 }) // whole scene, and zoomed in (view culling)
  {
    Render a, b;
    perspective(a.renderer->GetActiveCamera(), 2.2, 1.6, 3.0, angle);
    perspective(b.renderer->GetActiveCamera(), 2.2, 1.6, 3.0, angle);
    b.mapper->CroppingOn();
    b.mapper->SetCroppingRegionFlagsToSubVolume();
    b.mapper->SetCroppingRegionPlanes(-5, 5, -5, 5, -5, 5);
    const auto& ia = a.run(plain, prop, 48, 40);
    const auto& ib = b.run(treed, prop, 48, 40);
    ASSERT_FALSE(ia.empty());
    EXPECT_TRUE(b.mapper->GetKdTreeInUse());
    EXPECT_FALSE(a.mapper->GetKdTreeInUse());
    EXPECT_EQ(ia, ib) << "bitwise, view angle " << angle;
    EXPECT_GT(covered(ia), 200);
    EXPECT_GE(b.mapper->GetLastCulledTriangleCount(), culled) << "more zoom, more culled";
    culled = b.mapper->GetLastCulledTriangleCount();
    if (angle == 1.0)
      EXPECT_GT(culled, b.mapper->GetLastTriangleCount() / 2);
  }
}

TEST(vtkScanlineKdTreeFilter, RestrictBoxMatchesTheClippedReference)
{
  // The box's faces cut all three grids, and its edges pass through the
  // slab where grids 0 and 1 overlap (x in [-0.35, 0.35]).
  auto treed = demo(9, true, 32);
  auto prop = rampProperty(0, 1.2, 0.8, 0.5);
  const double box[6] = { -0.2, 0.6, -0.45, 0.5, -0.6, 0.3 };
  vtkNew<vtkCamera> cam;
  perspective(cam, 2.2, 1.6, 3.0);
  for (int policy : { vtkScanlineVolumeMapper::AVERAGE, vtkScanlineVolumeMapper::PRIORITY,
         vtkScanlineVolumeMapper::SUM })
  {
    Render r;
    r.renderer->GetActiveCamera()->DeepCopy(cam);
    r.mapper->SetOverlapPolicy(policy);
    r.mapper->CroppingOn();
    r.mapper->SetCroppingRegionFlagsToSubVolume();
    r.mapper->SetCroppingRegionPlanes(box);
    const auto& img = r.run(treed, prop, 32, 32);
    ASSERT_FALSE(img.empty());
    EXPECT_TRUE(r.mapper->GetKdTreeInUse());
    EXPECT_GT(r.mapper->GetLastCulledTriangleCount(), 0u);
    slvref::Options opt;
    opt.overlap = static_cast<slvref::Overlap>(policy);
    opt.clipBox = box;
    const std::vector<double> ref = slvref::Render(treed, prop, cam, 32, 32, opt);
    EXPECT_LT(maxDiff(img, ref), 1e-3) << "policy " << policy;
    EXPECT_EQ(r.mapper->GetLastStateErrors(), 0u);
    double c = 0, unclipped = 0;
    slvref::Options all = opt;
    all.clipBox = nullptr;
    const std::vector<double> whole = slvref::Render(treed, prop, cam, 32, 32, all);
    for (std::size_t k = 3; k < ref.size(); k += 4)
    {
      c += ref[k] > 1e-3;
      unclipped += std::abs(ref[k] - whole[k]) > 1e-2;
    }
    EXPECT_GT(c, 100) << "the box shows a good part of the volume";
    EXPECT_GT(unclipped, 100) << "and the box does cut it";
  }
}

TEST(vtkScanlineKdTreeFilter, PreviewErrorShrinksWithDepthTowardsTheExactImage)
{
  vtkNew<vtkScanlineOverlapSource> src;
  src->SetModeToSingle();
  src->SetResolution(17);
  vtkNew<vtkScanlineKdTreeFilter> kd;
  kd->SetInputConnection(src->GetOutputPort());
  kd->SetLeafThreshold(64);
  kd->Update();
  auto prop = rampProperty(0, 1.2, 0.8, 0.5);
  Render exact;
  perspective(exact.renderer->GetActiveCamera(), 2.2, 1.6, 3.0);
  const std::vector<float> ref = exact.run(kd->GetOutputDataObject(0), prop, 48, 48);
  ASSERT_FALSE(ref.empty());
  std::vector<double> err;
  vtkTypeUInt64 lastBoxes = 0;
  double lastBound = 1e30, firstBound = 0;
  for (int d = 0; d <= kd->GetTreeDepth(); ++d)
  {
    Render p;
    perspective(p.renderer->GetActiveCamera(), 2.2, 1.6, 3.0);
    p.mapper->SetPreviewDepth(d);
    const auto& img = p.run(kd->GetOutputDataObject(0), prop, 48, 48);
    ASSERT_FALSE(img.empty());
    EXPECT_GE(p.mapper->GetLastPreviewBoxCount(), lastBoxes);
    EXPECT_GT(p.mapper->GetLastPreviewBoxCount(), 0u);
    lastBoxes = p.mapper->GetLastPreviewBoxCount();
    // The preview's error (data against what is drawn) never grows.
    EXPECT_LE(p.mapper->GetLastPreviewError(), lastBound) << "depth " << d;
    lastBound = p.mapper->GetLastPreviewError();
    if (d == 0)
      firstBound = lastBound;
    err.push_back(rms(img, ref));
  }
  EXPECT_LT(lastBound, 0.5 * firstBound) << "deeper, the boxes follow the data";
  // In the image it falls by an order of magnitude overall, though not at
  // every step (measured here: 0.114, 0.119, 0.068, 0.059, 0.060, 0.028, ...).
  EXPECT_GT(err.front(), 10 * err.back());
  // Stated tolerance at full depth on this warped grid: RMS < 0.01 (boxes
  // are axis-aligned, the cells' faces are curved).
  EXPECT_LT(err.back(), 0.01);
}

TEST(vtkScanlineKdTreeFilter, ThreadCountInvarianceWithTheTree)
{
  auto prop = rampProperty(0, 1.2, 0.8, 0.5);
  struct Case
  {
    vtkSmartPointer<vtkDataObject> data;
    vtkSmartPointer<vtkVolumeProperty> prop;
    double eye[3];
  };
  std::vector<Case> cases;
  cases.push_back({ demo(13, true), prop, { 2.2, 1.6, 3.0 } });
  cases.push_back({ bluntFin(true), rampProperty(0.3, 3.5, 0.6, 0.5), { 12, 9, 18 } });
  for (Case& c : cases)
  {
    std::vector<float> first;
    for (int threads : { 1, 2, 3, 0 })
    {
      Render r;
      vtkCamera* cam = r.renderer->GetActiveCamera();
      double b[6];
      r.mapper->SetInputDataObject(c.data);
      r.mapper->GetBounds(b);
      cam->SetFocalPoint(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]));
      cam->SetPosition(c.eye);
      cam->SetViewUp(0, 1, 0);
      r.mapper->SetNumberOfThreads(threads);
      r.mapper->CroppingOn();
      r.mapper->SetCroppingRegionFlagsToSubVolume();
      r.mapper->SetCroppingRegionPlanes(
        b[0], 0.5 * (b[0] + b[1]), b[2], b[3], b[4], 0.7 * b[4] + 0.3 * b[5]);
      const auto& img = r.run(c.data, c.prop, 64, 48);
      ASSERT_FALSE(img.empty());
      EXPECT_TRUE(r.mapper->GetKdTreeInUse());
      if (first.empty())
      {
        first = img;
        EXPECT_GT(covered(img), 100);
      }
      else
        EXPECT_EQ(img, first) << threads << " threads";
    }
  }
}

TEST(vtkScanlineKdTreeFilter, MismatchedOrCorruptTreesAreIgnoredWithAWarning)
{
  auto treed = demo(9, true);
  auto prop = rampProperty(0, 1.2, 0.8, 0.5);
  Render plain;
  perspective(plain.renderer->GetActiveCamera(), 2.2, 1.6, 3.0);
  const std::vector<float> ref = plain.run(demo(9, false), prop, 24, 24);

  // Geometry changed downstream of the filter: field data pass, points move.
  vtkNew<vtkTransform> shift;
  shift->Translate(0.01, 0, 0);
  vtkNew<vtkTransformFilter> tf;
  tf->SetInputData(treed);
  tf->SetTransform(shift);
  tf->Update();
  ASSERT_TRUE(vtkScanlineKdTreeBuilder::HasTree(tf->GetOutputDataObject(0)));
  {
    Render r;
    perspective(r.renderer->GetActiveCamera(), 2.2, 1.6, 3.0);
    vtkNew<MessageCounter> msgs;
    r.mapper->AddObserver(vtkCommand::WarningEvent, msgs);
    r.run(tf->GetOutputDataObject(0), prop, 24, 24);
    EXPECT_FALSE(r.mapper->GetKdTreeInUse());
    EXPECT_EQ(msgs->warnings, 1);
    EXPECT_NE(msgs->text.find("differs from the block"), std::string::npos) << msgs->text;
  }
  // Corrupt arrays: an ID beyond the triangles.
  vtkNew<vtkMultiBlockDataSet> bad;
  bad->DeepCopy(treed);
  auto* ids = bad->GetFieldData()->GetArray("ScanlineKdTree.Ids");
  ASSERT_NE(ids, nullptr);
  ids->SetComponent(0, 0, 4e9);
  {
    Render r;
    perspective(r.renderer->GetActiveCamera(), 2.2, 1.6, 3.0);
    vtkNew<MessageCounter> msgs;
    r.mapper->AddObserver(vtkCommand::WarningEvent, msgs);
    const auto& img = r.run(bad, prop, 24, 24);
    EXPECT_FALSE(r.mapper->GetKdTreeInUse());
    EXPECT_EQ(msgs->warnings, 1);
    EXPECT_NE(msgs->text.find("unusable"), std::string::npos) << msgs->text;
    EXPECT_EQ(img, ref) << "the exact image, without the tree";
    // A preview without a usable tree: the exact image, with one warning.
    r.mapper->SetPreviewDepth(3);
    EXPECT_EQ(r.run(bad, prop, 24, 24), ref);
    r.run(bad, prop, 24, 24);
    EXPECT_EQ(msgs->warnings, 2) << msgs->text;
  }
  // UseKdTree off: the tree is not read.
  {
    Render r;
    perspective(r.renderer->GetActiveCamera(), 2.2, 1.6, 3.0);
    r.mapper->UseKdTreeOff();
    EXPECT_EQ(r.run(treed, prop, 24, 24), ref);
    EXPECT_FALSE(r.mapper->GetKdTreeInUse());
  }
}

TEST(vtkScanlineKdTreeFilter, QuadSplitMustMatchTheMapper)
{
  vtkNew<vtkScanlineOverlapSource> src;
  src->SetResolution(7);
  vtkNew<vtkScanlineKdTreeFilter> kd;
  kd->SetInputConnection(src->GetOutputPort());
  kd->SetQuadSplit(4);
  kd->Update();
  EXPECT_EQ(kd->GetQuadSplit(), 4);
  auto prop = rampProperty(0, 1.2, 0.8, 0.5);
  for (int split : { 4, 2 })
  {
    Render r;
    perspective(r.renderer->GetActiveCamera(), 2.2, 1.6, 3.0);
    r.mapper->SetQuadSplit(split);
    vtkNew<MessageCounter> msgs;
    r.mapper->AddObserver(vtkCommand::WarningEvent, msgs);
    EXPECT_FALSE(r.run(kd->GetOutputDataObject(0), prop, 16, 16).empty());
    EXPECT_EQ(r.mapper->GetKdTreeInUse(), split == 4) << split;
    EXPECT_EQ(msgs->warnings, split == 4 ? 0 : 1) << msgs->text;
  }
}

TEST(vtkScanlineKdTreeFilter, UnsupportedCroppingIsAnErrorNotAWrongImage)
{
  auto treed = demo(5, true);
  auto prop = rampProperty(0, 1.2, 0.8, 0.5);
  Render r;
  perspective(r.renderer->GetActiveCamera(), 2.2, 1.6, 3.0);
  vtkNew<MessageCounter> msgs;
  r.mapper->AddObserver(vtkCommand::ErrorEvent, msgs);
  r.mapper->CroppingOn();
  r.mapper->SetCroppingRegionFlagsToCross();
  EXPECT_TRUE(r.run(treed, prop, 16, 16).empty());
  EXPECT_NE(msgs->text.find("VTK_CROP_SUBVOLUME"), std::string::npos) << msgs->text;
  r.mapper->SetCroppingRegionFlagsToSubVolume();
  r.mapper->SetCroppingRegionPlanes(0.5, -0.5, 0, 1, 0, 1); // min > max
  EXPECT_TRUE(r.run(treed, prop, 16, 16).empty());
  const double nan = std::nan("");
  r.mapper->SetCroppingRegionPlanes(nan, 1, 0, 1, 0, 1);
  EXPECT_TRUE(r.run(treed, prop, 16, 16).empty());
  EXPECT_GE(msgs->errors, 6) << "each refusal says why (and RenderToImage adds its own)";

  // Nothing to index: a warning, and the data pass through unchanged.
  vtkNew<vtkMultiBlockDataSet> empty;
  vtkNew<vtkScanlineKdTreeFilter> kd;
  kd->SetInputData(empty);
  vtkNew<MessageCounter> kdMsgs;
  kd->AddObserver(vtkCommand::WarningEvent, kdMsgs);
  kd->Update();
  EXPECT_FALSE(vtkScanlineKdTreeBuilder::HasTree(kd->GetOutputDataObject(0)));
  EXPECT_EQ(kd->GetNumberOfNodes(), 0);
}
