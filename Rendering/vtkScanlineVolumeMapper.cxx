#include "vtkScanlineVolumeMapperInternals.h"

#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkDataSet.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTimerLog.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include "vtkScanlineFrameSettings.h"

#include "slv/PreviewGrid.h"

#include <algorithm>
#include <cmath>
#include <new>

vtkStandardNewMacro(vtkScanlineVolumeMapper);

vtkScanlineVolumeMapper::vtkScanlineVolumeMapper()
  : Impl(new Internals)
{
  this->SetNumberOfInputPorts(2); // port 1: surfaces to embed (optional)
}

vtkScanlineVolumeMapper::~vtkScanlineVolumeMapper() = default;

int vtkScanlineVolumeMapper::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkMultiBlockDataSet");
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPartitionedDataSetCollection");
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPartitionedDataSet");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  this->Superclass::FillInputPortInformation(port, info);
  info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkMultiBlockDataSet");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPartitionedDataSetCollection");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPartitionedDataSet");
  // ParaView's client side passes an empty vtkDataObject placeholder.
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

void vtkScanlineVolumeMapper::SetSurfaceInputConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkScanlineVolumeMapper::SetSurfaceInputData(vtkDataObject* surfaces)
{
  this->SetInputDataInternal(1, surfaces);
}

void vtkScanlineVolumeMapper::SetSurfaceProperty(vtkProperty* property)
{
  if (this->Impl->SurfaceProperty != property)
  {
    this->Impl->SurfaceProperty = property;
    this->Modified();
  }
}

vtkProperty* vtkScanlineVolumeMapper::GetSurfaceProperty()
{
  if (!this->Impl->SurfaceProperty)
    this->Impl->SurfaceProperty = vtkSmartPointer<vtkProperty>::New();
  return this->Impl->SurfaceProperty;
}

void vtkScanlineVolumeMapper::SetCompositeDataDisplayAttributes(
  vtkCompositeDataDisplayAttributes* attributes)
{
  if (this->Impl->Attributes != attributes)
  {
    this->Impl->Attributes = attributes;
    this->Modified();
  }
}

vtkCompositeDataDisplayAttributes* vtkScanlineVolumeMapper::GetCompositeDataDisplayAttributes()
{
  return this->Impl->Attributes;
}

void vtkScanlineVolumeMapper::SetController(vtkMultiProcessController* controller)
{
  if (this->Impl->SortFirst->GetController() != controller)
  {
    this->Impl->SortFirst->SetController(controller);
    this->Modified();
  }
}

vtkMultiProcessController* vtkScanlineVolumeMapper::GetController()
{
  return this->Impl->SortFirst->GetController();
}

void vtkScanlineVolumeMapper::SynchronizeParallelBounds()
{
  if (!this->IsParallel())
    return;
  Internals& d = *this->Impl;
  this->UpdateScene();
  vtkScanlineSceneBuilder* scene = d.Scene->GetBuilder();
  if (d.SortFirst->ShareGrids(d.Scene->GetGrids(), scene->GetKeys(), scene->GetBounds(), true))
    this->KeepGlobalBounds();
}

void vtkScanlineVolumeMapper::KeepGlobalBounds()
{
  const slv::Box& all = this->Impl->SortFirst->GetGridList().bounds;
  for (int a = 0; a < 3; ++a)
  {
    this->Impl->GlobalBounds[2 * a] = all.empty() ? 0 : all.lo[a];
    this->Impl->GlobalBounds[2 * a + 1] = all.empty() ? -1 : all.hi[a];
  }
}

void vtkScanlineVolumeMapper::SelectOpacityArray(const char* name)
{
  const std::string n = name ? name : "";
  if (n == this->OpacityArrayName)
    return;
  this->OpacityArrayName = n;
  this->Modified();
}

bool vtkScanlineVolumeMapper::IsParallel()
{
  vtkMultiProcessController* c = this->Impl->SortFirst->GetController();
  return c && c->GetNumberOfProcesses() > 1;
}

bool vtkScanlineVolumeMapper::UpdateScene()
{
  if (auto* alg = this->GetInputAlgorithm())
    alg->Update();
  vtkDataObject* surfaces = nullptr;
  if (this->GetNumberOfInputConnections(1) > 0)
  {
    if (auto* alg = this->GetInputAlgorithm(1, 0))
      alg->Update();
    surfaces = this->GetInputDataObject(1, 0);
  }
  vtkScanlineSceneBuilder::Selection sel;
  sel.scalarMode = this->ScalarMode;
  sel.arrayAccessMode = this->ArrayAccessMode;
  sel.arrayId = this->ArrayId;
  sel.arrayName = this->ArrayName ? this->ArrayName : "";
  sel.quadSplit = this->QuadSplit;
  sel.component = this->VectorMode == MAGNITUDE   ? -1
                  : this->VectorMode == COMPONENT ? this->VectorComponent
                                                  : 0;
  Internals& d = *this->Impl;
  sel.dependentComponents = d.DependentComponents;
  sel.opacityArrayName = this->OpacityArrayName;
  sel.opacityComponent = this->OpacityArrayComponent;
  const bool any = d.Scene->Update(this->GetInputDataObject(0, 0), surfaces, sel,
    this->UseKdTree != 0, d.Matrix, this, this->IsParallel());
  if (d.PreviewBuild != d.Scene->GetBuildCount())
  {
    // A new build: the preview's tree is gone, and its warning may apply anew.
    d.Preview.Reset();
    d.PreviewWarned = false;
    d.PreviewBuild = d.Scene->GetBuildCount();
  }
  return any;
}

const slv::KdApproximation* vtkScanlineVolumeMapper::PreviewApproximation(bool parallel)
{
  Internals& d = *this->Impl;
  if (this->PreviewDepth < 0)
    return nullptr;
  if (parallel)
  {
    if (!d.WarnedParallelPreview)
      vtkWarningMacro("PreviewDepth " << this->PreviewDepth
                                      << ": previews are not drawn in parallel rendering; "
                                         "rendering exactly.");
    d.WarnedParallelPreview = true;
    return nullptr;
  }
  if (d.Scene->GetBuilder()->GetColourFields())
  {
    if (!d.PreviewWarned)
      vtkWarningMacro("PreviewDepth "
                      << this->PreviewDepth
                      << ": the k-d tree's preview approximates one field, and the colour here "
                         "comes from a field of its own (dependent components or a separate "
                         "opacity array); rendering exactly.");
    d.PreviewWarned = true;
    return nullptr;
  }
  const vtkScanlineKdTreeArrays::Contents& tree = d.Scene->GetTree();
  const std::string& name = d.Scene->GetBuilder()->GetArrayName();
  const auto& fields = d.Scene->GetBuilder()->GetCellScalars() ? tree.cellFields : tree.pointFields;
  const auto it = fields.find(name);
  // The tree approximates each array's component 0 only.
  const bool component0 = d.Scene->GetBuilder()->GetArrayComponent() == 0;
  if (d.Scene->GetTreeUsable() && it != fields.end() && component0)
    return &it->second;
  if (!d.PreviewWarned)
  {
    vtkWarningMacro("PreviewDepth "
                    << this->PreviewDepth << " needs "
                    << (!d.Scene->GetTreeUsable()
                           ? std::string("a k-d tree on the input (vtkScanlineKdTreeFilter)")
                         : !component0
                           ? "component 0 of '" + name + "' (the k-d tree approximates no other)"
                           : "an approximation of the array '" + name + "' in the k-d tree")
                    << "; rendering exactly.");
    d.PreviewWarned = true;
  }
  return nullptr;
}

void vtkScanlineVolumeMapper::SetQuadSplit(int n)
{
  const int v = slv::settings::snapQuadSplit(n);
  if (v != this->QuadSplit)
  {
    this->QuadSplit = v;
    this->Modified();
  }
}

double* vtkScanlineVolumeMapper::GetBounds()
{
  if (this->IsParallel())
  {
    // No collective step here: GetBounds is called at any time, by any
    // process alone. The bounds come from the last one.
    std::copy(this->Impl->GlobalBounds, this->Impl->GlobalBounds + 6, this->Bounds);
    if (this->Bounds[0] > this->Bounds[1])
      vtkMath::UninitializeBounds(this->Bounds);
    else if (this->Impl->Scene->GetBuilder()->GetTransformed())
    {
      // The shared bounds are in world coordinates: the box around their
      // corners brought back by the inverse matrix.
      double inv[16], lo[3] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
      double hi[3] = { VTK_DOUBLE_MIN, VTK_DOUBLE_MIN, VTK_DOUBLE_MIN };
      vtkMatrix4x4::Invert(this->Impl->Scene->GetBuilder()->GetMatrix(), inv);
      for (int k = 0; k < 8; ++k)
      {
        const double w[4] = { this->Impl->GlobalBounds[(k & 1)],
          this->Impl->GlobalBounds[2 + ((k >> 1) & 1)], this->Impl->GlobalBounds[4 + (k >> 2)], 1 };
        double p[4];
        vtkMatrix4x4::MultiplyPoint(inv, w, p);
        for (int a = 0; a < 3; ++a)
        {
          lo[a] = std::min(lo[a], p[a]);
          hi[a] = std::max(hi[a], p[a]);
        }
      }
      for (int a = 0; a < 3; ++a)
      {
        this->Bounds[2 * a] = lo[a];
        this->Bounds[2 * a + 1] = hi[a];
      }
    }
    return this->Bounds;
  }
  if (!this->UpdateScene())
  {
    vtkMath::UninitializeBounds(this->Bounds);
    return this->Bounds;
  }
  const double* model = this->Impl->Scene->GetBuilder()->GetModelBounds();
  std::copy(model, model + 6, this->Bounds);
  return this->Bounds;
}

bool vtkScanlineVolumeMapper::RenderCore(vtkRenderer* ren, vtkVolume* vol, double viewportW,
  double viewportH, int imageW, int imageH, const double* depthLimit, bool depthProfile)
{
  // The host process (ParaView, pvserver) must survive a frame or scene that
  // does not fit: an allocation that fails anywhere below ends here, the
  // scene is dropped to give its memory back, and nothing is drawn.
  try
  {
    return this->RenderFrame(
      ren, vol, viewportW, viewportH, imageW, imageH, depthLimit, depthProfile);
  }
  catch (const std::bad_alloc&)
  {
    this->Impl->Image = slv::Image{};
    this->Impl->Scene->Release();
    vtkErrorMacro("Out of memory while building or rendering the frame; nothing drawn, and the "
                  "scene's memory was freed. Reduce the image size (ImageSampleDistance) or the "
                  "data (ExtractBlock, a coarser level).");
    return false;
  }
}

bool vtkScanlineVolumeMapper::RenderFrame(vtkRenderer* ren, vtkVolume* vol, double viewportW,
  double viewportH, int imageW, int imageH, const double* depthLimit, bool depthProfile)
{
  Internals& d = *this->Impl;
  const bool parallel = this->IsParallel();
  // In parallel every process takes part in each frame, with or without
  // blocks of its own, and one that cannot render says so in the first
  // collective step (ShareGrids): then all stop there, and none waits.
  const auto fail = [&]()
  {
    if (parallel)
    {
      const double none[6] = { 0, -1, 0, -1, 0, -1 };
      d.SortFirst->ShareGrids({}, {}, none, false);
    }
    return false;
  };

  // Validate, and bring the scene and the transfer tables up to date.
  std::array<double, 16> matrix;
  std::copy(&vol->GetMatrix()->Element[0][0], &vol->GetMatrix()->Element[0][0] + 16, matrix.data());
  if (!vtkScanlineFrameSettings::InvertibleAffine(matrix))
  {
    vtkErrorMacro("The volume's matrix is not an invertible affine transform (a singular, "
                  "projective or non-finite vtkVolume matrix); nothing rendered.");
    return fail();
  }
  d.Matrix = matrix;
  vtkVolumeProperty* prop = vol->GetProperty();
  if (!prop)
  {
    vtkErrorMacro("The volume has no vtkVolumeProperty.");
    return fail();
  }
  d.DependentComponents = prop->GetIndependentComponents() == 0;
  if (!this->UpdateScene() && !parallel)
    return false;
  const bool preIntegrated =
    this->IntegrationMethod == static_cast<int>(slv::IntegrationMethod::PreIntegrated);
  d.Transfer.Update(
    prop, this->TransferFunctionSamples, preIntegrated, this->PreIntegrationTableSize);

  // The frame's settings.
  vtkScanlineSceneBuilder& scene = *d.Scene->GetBuilder();
  slv::RenderSettings rs;
  rs.overlap = static_cast<slv::OverlapPolicy>(this->OverlapPolicy);
  rs.priorityRule = static_cast<slv::PriorityRule>(this->PriorityRule);
  rs.earlyTerminationOpacity = this->EarlyTerminationOpacity;
  rs.threads = this->NumberOfThreads;
  rs.integration = static_cast<slv::IntegrationMethod>(this->IntegrationMethod);
  rs.subdivisions = this->Subdivisions;
  rs.genericKernel = this->ForceGenericKernel != 0;
  rs.depthProfile = depthProfile && !parallel;
  if (!parallel)
  {
    // Progress between scan-line bands, on this thread (VTK's observers);
    // the render window's abort check ends a long frame early. A parallel
    // frame is collective: every process finishes it.
    vtkRenderWindow* win = ren ? ren->GetRenderWindow() : nullptr;
    rs.progress = [this, win](double done)
    {
      this->InvokeEvent(vtkCommand::VolumeMapperRenderProgressEvent, &done);
      return win && win->CheckAbortStatus() != 0;
    };
  }
  std::string error;
  if (!vtkScanlineFrameSettings::FromVolumeMapper(this, scene, rs, error) ||
      (this->BlendMode == SLICE_BLEND && !vtkScanlineFrameSettings::SlicePlane(prop, rs, error)))
  {
    vtkErrorMacro(<< error);
    return fail();
  }
  rs.preIntegration = preIntegrated ? d.Transfer.GetPreIntegration() : nullptr;
  if (d.Scene->GetTreeUsable())
    rs.tree = &d.Scene->GetTree().tree;
  std::string propertyWarning;
  vtkScanlineFrameSettings::FromProperty(prop, rs, propertyWarning);
  if (!propertyWarning.empty() && propertyWarning != d.WarnedProperty)
    vtkWarningMacro(<< propertyWarning);
  d.WarnedProperty = propertyWarning;
  if (vtkScanlineFrameSettings::NeedsGradients(rs))
    d.Scene->UpdateGradients(this);
  const bool surfaces = d.Scene->UpdateSurfaceMaterials(
    this->GetSurfaceProperty(), d.Attributes, this->SurfaceScalarVisibility != 0);
  if (surfaces && this->BlendMode != COMPOSITE_BLEND)
  {
    if (d.WarnedSurfaceBlend != this->BlendMode)
      vtkWarningMacro("Embedded surfaces are drawn under COMPOSITE_BLEND only; blend mode "
                      << this->BlendMode << " leaves them out.");
    d.WarnedSurfaceBlend = this->BlendMode;
  }
  if (rs.shading.enabled || surfaces)
    vtkScanlineFrameSettings::AddLights(ren, rs.lights);
  const slv::KdApproximation* approx = this->PreviewApproximation(parallel);

  // The depth centre: of the whole scene, over every process in parallel,
  // so that all of them transform alike (and as one process would).
  double b[6];
  std::copy(scene.GetBounds(), scene.GetBounds() + 6, b);
  if (parallel)
  {
    if (!d.SortFirst->ShareGrids(d.Scene->GetGrids(), scene.GetKeys(), b, true))
      return false;
    this->KeepGlobalBounds();
    const slv::Box& all = d.SortFirst->GetGridList().bounds;
    if (all.empty())
      return false; // no process has a block: the same answer everywhere
    for (int a = 0; a < 3; ++a)
    {
      b[2 * a] = all.lo[a];
      b[2 * a + 1] = all.hi[a];
    }
  }
  const slv::Vec3 centre{ 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  slv::Camera camera;
  std::string cameraError;
  const bool cameraOk =
    vtkScanlineFrameSettings::Camera(ren, viewportW, viewportH, camera, cameraError);
  const slv::ScreenTransform xf(camera, viewportW, viewportH, imageW, imageH, centre);
  if (!xf.valid())
  {
    if (!cameraOk)
      vtkErrorMacro(<< cameraError);
    else
      vtkErrorMacro("The camera defines no projection (position on the focal point, view-up "
                    "along the view direction, or a non-positive view angle or parallel scale); "
                    "nothing rendered.");
    if (!parallel)
      return false;
    // Every process finds the same: the exchange below then carries nothing.
  }

  // Dispatch: sort-first over the processes, the k-d tree's preview, or
  // the cells.
  slv::RenderStats stats;
  const slv::TransferTable& table = d.Transfer.GetTable();
  if (parallel)
  {
    const std::vector<double> key = vtkScanlineSortFirst::GeometryKey(camera, viewportW, viewportH,
      imageW, imageH, centre, d.Scene->GetBuildCount(), d.Scene->GetGradientBuildCount(), rs,
      d.Scene->GetGrids(), surfaces);
    if (!d.SortFirst->Render(xf, table, rs, key, d.Image, stats, this) || !xf.valid())
      return false;
    std::copy(d.SortFirst->GetLastMaxTimes(), d.SortFirst->GetLastMaxTimes() + 3,
      stats.slowestPhaseSeconds);
  }
  else
  {
    std::vector<const slv::Grid*> grids = d.Scene->GetGrids();
    if (approx)
    {
      // The preview (3.4.3): the tree's cut drawn as boxes instead of the
      // cells; surfaces are drawn as they are.
      slv::PreviewOptions po;
      po.depth = this->PreviewDepth;
      po.tolerance = this->PreviewTolerance;
      po.crop = rs.crop;
      po.cropBox = rs.cropBox;
      std::vector<const slv::Grid*> preview{ &d.Preview.Get(d.Scene->GetTree().tree, *approx, po) };
      for (const slv::Grid* g : grids)
        if (g->surface)
          preview.push_back(g);
      grids = std::move(preview);
      rs.tree = nullptr; // the tree indexes the cells, not the boxes
    }
    else if (this->EmptySpaceSkipping && rs.blend == slv::BlendMode::Composite && !rs.depthProfile)
    {
      // Classified once per scene build and transfer function, not per frame.
      vtkNew<vtkTimerLog> timer;
      timer->StartTimer();
      if (d.EmptySpace.update(grids, static_cast<std::uint64_t>(d.Scene->GetBuildCount()), table,
            this->NumberOfThreads))
      {
        timer->StopTimer();
        d.LastEmptySpaceBuildTime = timer->GetElapsedTime();
      }
      rs.emptySpace = &d.EmptySpace;
    }
    slv::Renderer().render(grids, xf, table, rs, depthLimit, d.Image, stats);
    if (approx)
    {
      stats.previewBoxes = d.Preview.GetInfo().boxes;
      stats.previewError = d.Preview.GetInfo().maxError;
    }
    // The serial frame's phases, in the parallel ones' terms.
    stats.slowestPhaseSeconds[0] = stats.transformSeconds + stats.cullSeconds;
    stats.slowestPhaseSeconds[1] = 0;
    stats.slowestPhaseSeconds[2] = stats.bucketSeconds + stats.scanSeconds;
  }
  d.Stats = std::move(stats);
  if (d.Stats.aborted)
    return false; // no image, and nothing to say: the window asked for it
  if (d.Stats.outOfMemory)
  {
    d.Image = slv::Image{};
    if (d.Stats.memoryNeeded)
      vtkErrorMacro(
        "The frame needs at least "
        << (d.Stats.memoryNeeded >> 20) << " MiB (" << imageW << "x" << imageH << " pixels, "
        << d.Stats.triangles << " triangles) but this process can allocate only "
        << (d.Stats.memoryAvailable >> 20)
        << " MiB more (available memory or its address-space limit); nothing drawn. Reduce the "
           "image size (ImageSampleDistance) or the data.");
    else
      vtkErrorMacro("Out of memory while rendering the frame; nothing drawn.");
    return false;
  }
  if (d.Stats.tooManyTriangles)
  {
    vtkErrorMacro(<< d.Stats.triangles << " triangles exceed the 2^32 - 1 this mapper addresses; "
                  << "nothing rendered.");
    return false;
  }
  return true;
}

void vtkScanlineVolumeMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  int vw = 0, vh = 0, x0 = 0, y0 = 0;
  ren->GetTiledSizeAndOrigin(&vw, &vh, &x0, &y0);
  if (vw <= 0 || vh <= 0)
    return;
  // vtkSetClampMacro lets NaN through.
  const double isd = std::isfinite(this->ImageSampleDistance) ? this->ImageSampleDistance : 1.0;
  const int iw = std::max(1, static_cast<int>(std::lround(vw / isd)));
  const int ih = std::max(1, static_cast<int>(std::lround(vh / isd)));

  // Inside VTK's dual depth peeling the pass says which depths to draw.
  const vtkScanlineDepthPeelingDrawer::Stage stage = this->Impl->Peeling->Prepare(vol, this);
  if (stage != vtkScanlineDepthPeelingDrawer::NotPeeling)
  {
    this->RenderPeelingStage(ren, vol, stage == vtkScanlineDepthPeelingDrawer::OutsideRange);
    return;
  }

  // Opaque geometry already drawn ends the rays at its depth.
  const bool parallel = this->IsParallel();
  std::vector<double> depth;
  if (!parallel || !this->Impl->WarnedParallelDepth)
    depth = vtkScanlineFrameSettings::OpaqueDepth(ren, iw, ih);
  if (parallel && !depth.empty())
  {
    // Only this process's geometry is in its depth buffer: rays cut by it
    // would differ from process to process.
    vtkWarningMacro("Parallel rendering: opaque geometry does not end the rays (each process "
                    "sees only its own); the volume is drawn over it.");
    this->Impl->WarnedParallelDepth = true;
    depth.clear();
  }
  if (!this->RenderCore(ren, vol, vw, vh, iw, ih, depth.empty() ? nullptr : depth.data()))
    return;

  // In parallel process 0 holds the whole image and draws it, writing a
  // depth where the volume shows, so that a depth compositor (ParaView's
  // IceT) keeps it over the other processes' background; they draw nothing.
  if (parallel && this->GetController()->GetLocalProcessId() != 0)
    return;
  const slv::Image& im = this->Impl->Image;
  if (!this->Impl->Display->Draw(ren, im.width, im.height, im.rgba.data(), parallel))
    vtkErrorMacro("Cannot draw the volume image: the render window is not an OpenGL window.");
}

void vtkScanlineVolumeMapper::RenderPeelingStage(
  vtkRenderer* ren, vtkVolume* vol, bool firstOfFrame)
{
  Internals& d = *this->Impl;
  if (this->IsParallel())
  {
    // The sort-first frame has no profiles, and each process would peel its
    // own geometry only.
    if (!d.WarnedParallelPeeling)
      vtkWarningMacro("Parallel rendering: the volume is not drawn inside depth peeling for "
                      "volumes; turn the renderer's UseDepthPeelingForVolumes off.");
    d.WarnedParallelPeeling = true;
    return;
  }
  int vw = 0, vh = 0, x0 = 0, y0 = 0;
  ren->GetTiledSizeAndOrigin(&vw, &vh, &x0, &y0);
  if (vw <= 0 || vh <= 0)
    return;
  std::string error;
  if (!firstOfFrame && !d.PeelingReady && d.Stats.aborted)
    return; // the frame's profile was aborted: its other stages draw nothing
  if (firstOfFrame || !d.PeelingReady)
  {
    // The pass ends the ranges at the opaque geometry: the profile runs
    // through the whole volume.
    d.PeelingReady = false;
    const double isd = std::isfinite(this->ImageSampleDistance) ? this->ImageSampleDistance : 1.0;
    const int iw = std::max(1, static_cast<int>(std::lround(vw / isd)));
    const int ih = std::max(1, static_cast<int>(std::lround(vh / isd)));
    if (!this->RenderCore(ren, vol, vw, vh, iw, ih, nullptr, true))
      return;
    if (!d.Peeling->Upload(ren, d.Image.profile, error))
    {
      vtkErrorMacro("Depth peeling: " << error << "; the volume is not drawn.");
      return;
    }
    d.PeelingReady = true;
  }
  if (!d.Peeling->Draw(ren, vol, this, error))
    vtkErrorMacro("Depth peeling: " << error << "; the volume is not drawn.");
}

bool vtkScanlineVolumeMapper::RenderToImage(
  vtkRenderer* ren, vtkVolume* vol, int width, int height, vtkImageData* out)
{
  if (width <= 0 || height <= 0 || !ren || !vol || !out)
  {
    vtkErrorMacro("RenderToImage needs a renderer, a volume, an output and a positive size.");
    return false;
  }
  if (!this->RenderCore(ren, vol, width, height, width, height, nullptr))
  {
    vtkErrorMacro("RenderToImage: nothing was rendered (see the messages above).");
    return false;
  }
  return this->GetLastImage(out);
}

bool vtkScanlineVolumeMapper::GetLastImage(vtkImageData* out) const
{
  const slv::Image& im = this->Impl->Image;
  if (!out || im.width <= 0 || im.height <= 0)
    return false;
  out->SetDimensions(im.width, im.height, 1);
  vtkNew<vtkFloatArray> rgba;
  rgba->SetName("RGBA");
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(static_cast<vtkIdType>(im.width) * im.height);
  std::copy(im.rgba.begin(), im.rgba.end(), rgba->GetPointer(0));
  out->GetPointData()->SetScalars(rgba);
  return true;
}

void vtkScanlineVolumeMapper::ReleaseGraphicsResources(vtkWindow* win)
{
  this->Impl->Display->ReleaseGraphicsResources(win);
  this->Impl->Peeling->ReleaseGraphicsResources(win);
  this->Impl->PeelingReady = false;
}

void vtkScanlineVolumeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* policies[] = { "Average", "Priority", "Sum" };
  static const char* rules[] = { "FinestCell", "BlockOrder" };
  os << indent << "OverlapPolicy: " << policies[this->OverlapPolicy] << "\n";
  os << indent << "PriorityRule: " << rules[this->PriorityRule] << "\n";
  static const char* vectorModes[] = { "Disabled", "Magnitude", "Component" };
  os << indent << "VectorMode: " << vectorModes[this->VectorMode + 1] << "\n";
  os << indent << "VectorComponent: " << this->VectorComponent << "\n";
  os << indent << "OpacityArrayName: " << this->OpacityArrayName << "\n";
  os << indent << "OpacityArrayComponent: " << this->OpacityArrayComponent << "\n";
  os << indent << "EarlyTerminationOpacity: " << this->EarlyTerminationOpacity << "\n";
  os << indent << "ImageSampleDistance: " << this->ImageSampleDistance << "\n";
  os << indent << "TransferFunctionSamples: " << this->TransferFunctionSamples << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  static const char* methods[] = { "Homogeneous", "PreIntegrated", "Subdivided" };
  os << indent << "IntegrationMethod: " << methods[this->IntegrationMethod] << "\n";
  os << indent << "Subdivisions: " << this->Subdivisions << "\n";
  os << indent << "QuadSplit: " << this->QuadSplit << "\n";
  os << indent << "PreIntegrationTableSize: " << this->PreIntegrationTableSize << "\n";
  os << indent << "PreIntegrationBuildCount: " << this->GetPreIntegrationBuildCount() << "\n";
  os << indent << "UseKdTree: " << this->UseKdTree << "\n";
  os << indent << "EmptySpaceSkipping: " << this->EmptySpaceSkipping << "\n";
  os << indent << "PreviewDepth: " << this->PreviewDepth << "\n";
  os << indent << "PreviewTolerance: " << this->PreviewTolerance << "\n";
  os << indent << "KdTreeInUse: " << this->GetKdTreeInUse() << "\n";
  os << indent << "LastTriangleCount: " << this->GetLastTriangleCount() << "\n";
  os << indent << "LastActiveTriangleCount: " << this->GetLastActiveTriangleCount() << "\n";
  os << indent << "LastFragmentCount: " << this->GetLastFragmentCount() << "\n";
  os << indent << "LastStateErrors: " << this->GetLastStateErrors() << "\n";
  os << indent << "LastKernel: " << this->GetLastKernel() << "\n";
  os << indent << "GradientBuildCount: " << this->GetGradientBuildCount() << "\n";
  os << indent << "ForceGenericKernel: " << (this->ForceGenericKernel ? "on" : "off") << "\n";
  os << indent << "SceneBuildCount: " << this->GetSceneBuildCount() << "\n";
  os << indent << "LastSceneBuildTime: " << this->GetLastSceneBuildTime() << "\n";
  os << indent << "SurfaceScalarVisibility: " << (this->SurfaceScalarVisibility ? "on" : "off")
     << "\n";
  os << indent << "SurfaceProperty: " << this->Impl->SurfaceProperty.GetPointer() << "\n";
  os << indent << "CompositeDataDisplayAttributes: " << this->Impl->Attributes.GetPointer() << "\n";
  os << indent << "Controller: " << this->Impl->SortFirst->GetController() << "\n";
  int rows[2];
  this->GetLastRows(rows);
  os << indent << "LastBytesSent: " << this->GetLastBytesSent() << "\n";
  os << indent << "LastBytesReceived: " << this->GetLastBytesReceived() << "\n";
  os << indent << "LastRows: " << rows[0] << " " << rows[1] << "\n";
}
