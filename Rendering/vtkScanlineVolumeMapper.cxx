#include "vtkScanlineVolumeMapper.h"

#include "vtkActor2D.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCompositeDataDisplayAttributes.h"
#include "vtkDataObject.h"
#include "vtkDataObjectTree.h"
#include "vtkDataObjectTreeIterator.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkPropCollection.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTimerLog.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include "vtkScanlineImageDrawer.h"
#include "vtkScanlineKdTreeArrays.h"
#include "vtkScanlineSceneBuilder.h"
#include "vtkScanlineSortFirst.h"

#include "slv/Gradients.h"
#include "slv/PreviewGrid.h"
#include "slv/Renderer.h"
#include "slv/SceneIndex.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

vtkStandardNewMacro(vtkScanlineVolumeMapper);

struct vtkScanlineVolumeMapper::Internals
{
  vtkNew<vtkScanlineSceneBuilder> Scene;
  vtkNew<vtkScanlineImageDrawer> Display;
  vtkNew<vtkScanlineSortFirst> SortFirst; ///< parallel frames (SetController)
  bool WarnedParallelDepth = false, WarnedParallelPreview = false;
  double GlobalBounds[6] = { 0, -1, 0, -1, 0, -1 }; ///< all processes' (parallel)
  // What the scene was built from: the input object, its (deep) modification
  // time, and the array selection. A camera change touches none of these.
  vtkDataObject* BuiltFrom = nullptr;
  vtkDataObject* BuiltSurfacesFrom = nullptr;
  vtkMTimeType BuiltTime = 0;
  vtkScanlineSceneBuilder::Selection BuiltSelection;
  int BuiltUseTree = -1;
  bool Built = false;
  // The volume's matrix (vtkProp3D::GetMatrix, row-major) of the frame.
  // The points are built in world coordinates, so a matrix other than the
  // one the scene was built for (Scene->GetMatrix()) rebuilds the scene.
  std::array<double, 16> Matrix = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  std::vector<const slv::Grid*> GridPointers;
  bool GradientsDone = false; ///< Grid::gradients filled for this build (shading)

  // The attached k-d tree, read and checked once per scene build.
  vtkScanlineKdTreeArrays::Contents Tree;
  bool TreeUsable = false;
  bool PreviewWarned = false;
  // The preview grid of the last preview frame and what it was cut for.
  slv::Grid Preview;
  int PreviewDepth = -2;
  double PreviewTolerance = -1;
  bool PreviewCrop = false;
  slv::Box PreviewBox;
  const slv::KdApproximation* PreviewSource = nullptr;
  slv::PreviewInfo PreviewInfo;

  slv::TransferTable Table;
  vtkVolumeProperty* TableProperty = nullptr;
  vtkMTimeType TableTime = 0;
  int TableSamples = 0;
  // Follows Table: rebuilt with it, or when its size changes.
  std::unique_ptr<slv::PreIntegrationTable> Pre;
  bool PreStale = true;

  slv::Image Image;
  std::vector<double> BandTimes;

  vtkSmartPointer<vtkProperty> SurfaceProperty;
  vtkSmartPointer<vtkCompositeDataDisplayAttributes> Attributes;
  int WarnedSurfaceBlend = -1; ///< the blend mode last warned about
};

namespace
{
/// Modification time of a data object including its leaves.
vtkMTimeType deepMTime(vtkDataObject* obj)
{
  vtkMTimeType t = obj->GetMTime();
  if (auto* tree = vtkDataObjectTree::SafeDownCast(obj))
  {
    vtkSmartPointer<vtkDataObjectTreeIterator> it;
    it.TakeReference(tree->NewTreeIterator());
    it->VisitOnlyLeavesOn();
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
      t = std::max(t, it->GetCurrentDataObject()->GetMTime());
  }
  else if (auto* ds = vtkDataSet::SafeDownCast(obj))
    t = std::max(t, ds->GetMTime());
  return t;
}

/// Samples the property's colour (RGB or gray) and scalar opacity over the
/// union of their ranges; the core table clamps outside it, as VTK does.
slv::TransferTable sampleTransferFunction(vtkVolumeProperty* prop, int n)
{
  vtkPiecewiseFunction* opacity = prop->GetScalarOpacity(0);
  const bool rgbColor = prop->GetColorChannels(0) == 3;
  vtkColorTransferFunction* color = rgbColor ? prop->GetRGBTransferFunction(0) : nullptr;
  vtkPiecewiseFunction* gray = rgbColor ? nullptr : prop->GetGrayTransferFunction(0);
  double range[2];
  opacity->GetRange(range);
  const double* cr = rgbColor ? color->GetRange() : gray->GetRange();
  range[0] = std::min(range[0], cr[0]);
  range[1] = std::max(range[1], cr[1]);
  if (!(range[1] > range[0]))
    range[1] = range[0] + 1;
  std::vector<float> rgb(3 * n), alpha(n);
  if (rgbColor)
    color->GetTable(range[0], range[1], n, rgb.data());
  else
  {
    gray->GetTable(range[0], range[1], n, alpha.data()); // alpha as scratch
    for (int k = 0; k < n; ++k)
      rgb[3 * k] = rgb[3 * k + 1] = rgb[3 * k + 2] = alpha[k];
  }
  opacity->GetTable(range[0], range[1], n, alpha.data());
  return slv::TransferTable::fromSamples(
    range[0], range[1], rgb.data(), alpha.data(), n, prop->GetScalarOpacityUnitDistance(0));
}

/// Has anything that writes depth been drawn before the volume? Without it
/// the depth buffer is not read at all: a scene without opaque geometry
/// pays nothing for that effect.
bool HasOpaqueProps(vtkRenderer* ren)
{
  vtkPropCollection* props = ren->GetViewProps();
  vtkCollectionSimpleIterator it;
  props->InitTraversal(it);
  while (vtkProp* p = props->GetNextProp(it))
    if (p->GetVisibility() && !vtkVolume::SafeDownCast(p) && !vtkActor2D::SafeDownCast(p) &&
        p->HasOpaqueGeometry())
      return true;
  return false;
}

/// Is the volume's matrix an affine map with an inverse, in finite numbers?
/// A projective last row would send points through infinity, and a singular
/// matrix flattens the cells to nothing.
bool invertibleAffine(const std::array<double, 16>& m)
{
  if (!std::all_of(m.begin(), m.end(), [](double v) { return std::isfinite(v); }))
    return false;
  if (m[12] != 0 || m[13] != 0 || m[14] != 0 || m[15] != 1)
    return false;
  const double det = vtkMatrix4x4::Determinant(m.data());
  double scale = 0; // the determinant against the columns' lengths: scale-free
  for (int c = 0; c < 3; ++c)
    scale = std::max(scale, std::abs(m[c]) + std::abs(m[4 + c]) + std::abs(m[8 + c]));
  return std::isfinite(det) && std::abs(det) > 1e-12 * scale * scale * scale;
}

slv::Camera coreCamera(vtkCamera* cam)
{
  slv::Camera c;
  const double* p = cam->GetPosition();
  const double* f = cam->GetFocalPoint();
  const double* u = cam->GetViewUp();
  c.position = { p[0], p[1], p[2] };
  c.focalPoint = { f[0], f[1], f[2] };
  c.viewUp = { u[0], u[1], u[2] };
  c.viewAngle = cam->GetViewAngle();
  c.parallel = cam->GetParallelProjection() != 0;
  c.parallelScale = cam->GetParallelScale();
  // The near clipping plane cuts the volume as it does VTK's other mappers;
  // the eye may be inside the grids (the core's NearClip).
  c.nearClip = cam->GetClippingRange()[0];
  return c;
}
} // namespace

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

int vtkScanlineVolumeMapper::GetNumberOfSurfaces() const
{
  int n = 0;
  for (const slv::Grid* g : this->Impl->GridPointers)
    n += g->surface ? 1 : 0;
  return n;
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
  if (d.SortFirst->ShareGrids(d.GridPointers, d.Scene->GetKeys(), d.Scene->GetBounds(), true))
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

// The last parallel frame's exchange, as vtkScanlineSortFirst keeps it (0
// before any, and after SetController, which starts it afresh).
vtkTypeInt64 vtkScanlineVolumeMapper::GetLastBytesSent() const
{
  return this->Impl->SortFirst->GetLastBytesSent();
}

vtkTypeInt64 vtkScanlineVolumeMapper::GetLastBytesReceived() const
{
  return this->Impl->SortFirst->GetLastBytesReceived();
}

vtkTypeInt64 vtkScanlineVolumeMapper::GetLastBytesTotal() const
{
  return this->Impl->SortFirst->GetLastBytesTotal();
}

double vtkScanlineVolumeMapper::GetLastDistributeTime() const
{
  return this->Impl->SortFirst->GetLastDistributeTime();
}

double vtkScanlineVolumeMapper::GetLastExchangeTime() const
{
  return this->Impl->SortFirst->GetLastExchangeTime();
}

double vtkScanlineVolumeMapper::GetLastGatherTime() const
{
  return this->Impl->SortFirst->GetLastGatherTime();
}

void vtkScanlineVolumeMapper::GetLastRows(int rows[2]) const
{
  rows[0] = this->Impl->SortFirst->GetLastFirstRow();
  rows[1] = this->Impl->SortFirst->GetLastEndRow();
}

vtkTypeBool vtkScanlineVolumeMapper::GetLastTrianglesReused() const
{
  return this->Impl->SortFirst->GetLastReused() ? 1 : 0;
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
  vtkDataObject* input = this->GetInputDataObject(0, 0);
  Internals& d = *this->Impl;
  vtkScanlineSceneBuilder::Selection sel;
  sel.scalarMode = this->ScalarMode;
  sel.arrayAccessMode = this->ArrayAccessMode;
  sel.arrayId = this->ArrayId;
  sel.arrayName = this->ArrayName ? this->ArrayName : "";
  sel.quadSplit = this->QuadSplit;
  const vtkMTimeType t = std::max(input ? deepMTime(input) : 0, surfaces ? deepMTime(surfaces) : 0);
  if (d.Built && d.BuiltFrom == input && d.BuiltSurfacesFrom == surfaces && d.BuiltTime == t &&
      d.BuiltSelection == sel && d.BuiltUseTree == this->UseKdTree &&
      std::equal(d.Matrix.begin(), d.Matrix.end(), d.Scene->GetMatrix()))
    return !d.GridPointers.empty();
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  d.Scene->Build(input, sel, this, surfaces, d.Matrix.data());
  d.BuiltFrom = input;
  d.BuiltSurfacesFrom = surfaces;
  d.BuiltTime = t;
  d.BuiltSelection = sel;
  d.BuiltUseTree = this->UseKdTree;
  d.Built = true;
  d.GradientsDone = false;
  ++this->SceneBuildCount;
  d.GridPointers.clear();
  for (const slv::Grid& g : d.Scene->GetGrids())
    d.GridPointers.push_back(&g);
  this->UpdateTree(input);
  timer->StopTimer();
  this->LastSceneBuildTime = timer->GetElapsedTime();
  // Said once per build, not per frame. ParaView's client-side placeholder
  // (a bare vtkDataObject) is silently empty.
  if (d.GridPointers.empty() &&
      (vtkDataSet::SafeDownCast(input) || vtkDataObjectTree::SafeDownCast(input)))
    vtkWarningMacro("Nothing to render: the input " << input->GetClassName()
                                                    << " has no block with renderable cells.");
  return !d.GridPointers.empty();
}

void vtkScanlineVolumeMapper::UpdateTree(vtkDataObject* input)
{
  Internals& d = *this->Impl;
  d.TreeUsable = false;
  d.PreviewWarned = false;
  d.PreviewSource = nullptr;
  d.PreviewDepth = -2;
  d.Tree = {};
  vtkFieldData* fd = input ? input->GetFieldData() : nullptr;
  if (!this->UseKdTree || !vtkScanlineKdTreeArrays::Present(fd) || d.GridPointers.empty())
    return;
  if (d.Scene->GetTransformed())
  {
    // Its boxes are in the data's own coordinates, the grids in world ones.
    vtkWarningMacro("The volume has a transform (its matrix is not the identity): the k-d tree "
                    "attached to the input is not used (no restrict-box culling, no previews); "
                    "rendering exactly without it.");
    return;
  }
  std::string why;
  if (!vtkScanlineKdTreeArrays::Read(fd, d.Tree, why))
  {
    vtkWarningMacro(
      "The k-d tree attached to the input is unusable (" << why << "); rendering without it.");
    d.Tree = {};
    return;
  }
  // The tree indexes the first input's grids, which come first; surfaces
  // of the second input after them are never culled.
  const std::size_t indexed = d.Scene->GetNumberOfInputGrids();
  if (d.Tree.signatures.size() != indexed)
  {
    vtkWarningMacro(
      "The k-d tree attached to the input indexes "
      << d.Tree.signatures.size() << " blocks, but " << indexed
      << " are rendered (blocks without the array are skipped); rendering without it.");
    d.Tree = {};
    return;
  }
  for (std::size_t g = 0; g < indexed; ++g)
    if (slv::gridSignature(*d.GridPointers[g]) != d.Tree.signatures[g])
    {
      vtkWarningMacro(<< d.GridPointers[g]->name
                      << " differs from the block the attached k-d tree was built for (other "
                         "geometry, or NaN/Inf in the chosen array left other cells out); "
                         "rendering without the tree.");
      d.Tree = {};
      return;
    }
  d.TreeUsable = true;
}

void vtkScanlineVolumeMapper::SetQuadSplit(int n)
{
  const int v = n < 3 ? 2 : 4;
  if (v != this->QuadSplit)
  {
    this->QuadSplit = v;
    this->Modified();
  }
}

double vtkScanlineVolumeMapper::GetPreIntegrationTableError() const
{
  return this->Impl->Pre ? this->Impl->Pre->statedError() : 0.0;
}

bool vtkScanlineVolumeMapper::GetKdTreeInUse() const
{
  return this->Impl->TreeUsable;
}

int vtkScanlineVolumeMapper::GetNumberOfGrids() const
{
  return static_cast<int>(this->Impl->GridPointers.size());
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
    else if (this->Impl->Scene->GetTransformed())
    {
      // The shared bounds are in world coordinates: the box around their
      // corners brought back by the inverse matrix.
      double inv[16], lo[3] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
      double hi[3] = { VTK_DOUBLE_MIN, VTK_DOUBLE_MIN, VTK_DOUBLE_MIN };
      vtkMatrix4x4::Invert(this->Impl->Scene->GetMatrix(), inv);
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
  std::copy(
    this->Impl->Scene->GetModelBounds(), this->Impl->Scene->GetModelBounds() + 6, this->Bounds);
  return this->Bounds;
}

bool vtkScanlineVolumeMapper::RenderCore(vtkRenderer* ren, vtkVolume* vol, double viewportW,
  double viewportH, int imageW, int imageH, const double* depthLimit)
{
  Internals& d = *this->Impl;
  const bool parallel = this->IsParallel();
  std::array<double, 16> matrix;
  std::copy(&vol->GetMatrix()->Element[0][0], &vol->GetMatrix()->Element[0][0] + 16, matrix.data());
  const bool matrixOk = invertibleAffine(matrix);
  if (matrixOk)
    d.Matrix = matrix;
  else
    vtkErrorMacro("The volume's matrix is not an invertible affine transform (a singular, "
                  "projective or non-finite vtkVolume matrix); nothing rendered.");
  const bool haveScene = matrixOk && this->UpdateScene();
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
  if (!matrixOk)
    return fail();
  if (!haveScene && !parallel)
    return false;
  vtkVolumeProperty* prop = vol->GetProperty();
  if (!prop)
  {
    vtkErrorMacro("The volume has no vtkVolumeProperty.");
    return fail();
  }
  // The sampled transfer function follows the property, not the camera.
  if (d.TableProperty != prop || d.TableTime != prop->GetMTime() ||
      d.TableSamples != this->TransferFunctionSamples)
  {
    slv::TransferTable fresh = sampleTransferFunction(prop, this->TransferFunctionSamples);
    // A property's MTime also moves when nothing we sample changed (vtkVolume
    // and other mappers touch it while rendering): the pre-integration table
    // is stale only when the samples themselves differ.
    const auto same = [](const slv::TransferTable::Entry& a, const slv::TransferTable::Entry& b)
    { return a.r == b.r && a.g == b.g && a.b == b.b && a.sigma == b.sigma; };
    d.PreStale =
      d.PreStale || fresh.lo != d.Table.lo || fresh.hi != d.Table.hi ||
      fresh.entries.size() != d.Table.entries.size() ||
      !std::equal(fresh.entries.begin(), fresh.entries.end(), d.Table.entries.begin(), same);
    d.Table = std::move(fresh);
    d.TableProperty = prop;
    d.TableTime = prop->GetMTime();
    d.TableSamples = this->TransferFunctionSamples;
  }
  if (this->IntegrationMethod == PRE_INTEGRATED &&
      (d.PreStale || !d.Pre || d.Pre->size() != this->PreIntegrationTableSize))
  {
    vtkNew<vtkTimerLog> timer;
    timer->StartTimer();
    d.Pre = std::make_unique<slv::PreIntegrationTable>(d.Table, this->PreIntegrationTableSize);
    timer->StopTimer();
    this->LastPreIntegrationBuildTime = timer->GetElapsedTime();
    ++this->PreIntegrationBuildCount;
    d.PreStale = false;
  }

  slv::RenderSettings rs;
  rs.overlap = static_cast<slv::OverlapPolicy>(this->OverlapPolicy);
  rs.priorityRule = static_cast<slv::PriorityRule>(this->PriorityRule);
  rs.earlyTerminationOpacity = this->EarlyTerminationOpacity;
  rs.threads = this->NumberOfThreads;
  rs.integration = static_cast<slv::IntegrationMethod>(this->IntegrationMethod);
  rs.subdivisions = this->Subdivisions;
  rs.preIntegration = this->IntegrationMethod == PRE_INTEGRATED ? d.Pre.get() : nullptr;
  if (this->Cropping)
  {
    if (this->CroppingRegionFlags != VTK_CROP_SUBVOLUME)
    {
      vtkErrorMacro("CroppingRegionFlags " << this->CroppingRegionFlags
                                           << " are not supported: only VTK_CROP_SUBVOLUME (one "
                                              "restrict box); nothing rendered.");
      return fail();
    }
    rs.crop = true;
    rs.cropBox = slv::Box::fromBounds(this->CroppingRegionPlanes);
    for (double v : this->CroppingRegionPlanes)
      if (!std::isfinite(v))
        rs.cropBox = slv::Box{};
    if (rs.cropBox.empty())
    {
      vtkErrorMacro("CroppingRegionPlanes ("
                    << this->CroppingRegionPlanes[0] << ", " << this->CroppingRegionPlanes[1]
                    << ", ...) are not "
                    << "a box (min > max or not finite); nothing rendered.");
      return fail();
    }
    if (d.Scene->GetTransformed())
    {
      // The cropping planes are in the data's coordinates, the grids in the
      // world's: the box becomes six world planes, exact for any affine map.
      for (int a = 0; a < 3; ++a)
      {
        slv::Vec3 n{ 0, 0, 0 };
        (a == 0 ? n.x : a == 1 ? n.y : n.z) = 1;
        const slv::Box& c = rs.cropBox;
        rs.clipPlanes.push_back(
          { d.Scene->ToWorld({ c.lo[0], c.lo[1], c.lo[2] }), d.Scene->NormalToWorld(n) });
        rs.clipPlanes.push_back(
          { d.Scene->ToWorld({ c.hi[0], c.hi[1], c.hi[2] }), d.Scene->NormalToWorld(-1.0 * n) });
      }
      rs.crop = false;
    }
  }
  if (d.TreeUsable)
    rs.tree = &d.Tree.tree;
  if (this->BlendMode < COMPOSITE_BLEND || this->BlendMode > ADDITIVE_BLEND)
  {
    vtkErrorMacro("BlendMode " << this->BlendMode
                               << " is not supported (composite, maximum, minimum, average "
                                  "intensity and additive are); nothing rendered.");
    return fail();
  }
  rs.blend = static_cast<slv::BlendMode>(this->BlendMode);
  if (!prop->GetDisableGradientOpacity(0))
  {
    // VTK's default function is 1 everywhere: then the core finds it
    // inactive and nothing is computed.
    vtkPiecewiseFunction* go = prop->GetGradientOpacity(0);
    double range[2];
    go->GetRange(range);
    rs.gradientOpacity.lo = range[0];
    rs.gradientOpacity.hi = range[1] > range[0] ? range[1] : range[0] + 1;
    rs.gradientOpacity.factors.resize(256);
    go->GetTable(
      rs.gradientOpacity.lo, rs.gradientOpacity.hi, 256, rs.gradientOpacity.factors.data());
  }
  const bool gradientOpacity = std::any_of(rs.gradientOpacity.factors.begin(),
    rs.gradientOpacity.factors.end(), [](float f) { return f != 1.0f; });
  if (prop->GetShade(0) || gradientOpacity)
    this->UpdateGradients();
  if (prop->GetShade(0))
  {
    rs.shading.enabled = true;
    rs.shading.ambient = prop->GetAmbient(0);
    rs.shading.diffuse = prop->GetDiffuse(0);
    rs.shading.specular = prop->GetSpecular(0);
    rs.shading.specularPower = prop->GetSpecularPower(0);
  }
  const bool surfaces = this->SetUpSurfaces();
  if (surfaces && this->BlendMode != COMPOSITE_BLEND)
  {
    if (d.WarnedSurfaceBlend != this->BlendMode)
      vtkWarningMacro("Embedded surfaces are drawn under COMPOSITE_BLEND only; blend mode "
                      << this->BlendMode << " leaves them out.");
    d.WarnedSurfaceBlend = this->BlendMode;
  }
  if (prop->GetShade(0) || surfaces)
    this->SetUpLights(ren, rs.lights);
  rs.genericKernel = this->ForceGenericKernel != 0;
  rs.averageRange[0] = this->AverageIPScalarRange[0];
  rs.averageRange[1] = this->AverageIPScalarRange[1];
  if (this->ClippingPlanes)
  {
    const int count = this->ClippingPlanes->GetNumberOfItems();
    for (int i = 0; i < count; ++i)
    {
      vtkPlane* plane = this->ClippingPlanes->GetItem(i);
      const double* o = plane ? plane->GetOrigin() : nullptr;
      const double* nrm = plane ? plane->GetNormal() : nullptr;
      const bool usable = plane && std::isfinite(o[0] + o[1] + o[2]) &&
                          std::isfinite(nrm[0] + nrm[1] + nrm[2]) &&
                          nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2] > 0;
      if (!usable)
      {
        vtkErrorMacro("Clipping plane " << i
                                        << " has no finite origin and non-zero normal; nothing "
                                           "rendered.");
        return fail();
      }
      rs.clipPlanes.push_back({ { o[0], o[1], o[2] }, { nrm[0], nrm[1], nrm[2] } });
    }
  }

  // The preview (3.4.3): the tree's cut drawn as boxes, instead of the cells.
  const slv::KdApproximation* approx = nullptr;
  if (this->PreviewDepth >= 0 && parallel)
  {
    if (!d.WarnedParallelPreview)
      vtkWarningMacro("PreviewDepth " << this->PreviewDepth
                                      << ": previews are not drawn in parallel rendering; "
                                         "rendering exactly.");
    d.WarnedParallelPreview = true;
  }
  else if (this->PreviewDepth >= 0)
  {
    const std::string& name = d.Scene->GetArrayName();
    const auto& fields = d.Scene->GetCellScalars() ? d.Tree.cellFields : d.Tree.pointFields;
    const auto it = fields.find(name);
    if (d.TreeUsable && it != fields.end())
      approx = &it->second;
    else if (!d.PreviewWarned)
    {
      vtkWarningMacro("PreviewDepth " << this->PreviewDepth << " needs "
                                      << (d.TreeUsable ? "an approximation of the array '" + name +
                                                           "' in the k-d tree"
                                                       : std::string("a k-d tree on the input "
                                                                     "(vtkScanlineKdTreeFilter)"))
                                      << "; rendering exactly.");
      d.PreviewWarned = true;
    }
  }
  // The depth centre: of the whole scene, over every process in parallel,
  // so that all of them transform alike (and as one process would).
  double b[6];
  std::copy(d.Scene->GetBounds(), d.Scene->GetBounds() + 6, b);
  if (parallel)
  {
    if (!d.SortFirst->ShareGrids(d.GridPointers, d.Scene->GetKeys(), b, true))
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
  const slv::ScreenTransform xf(
    coreCamera(ren->GetActiveCamera()), viewportW, viewportH, imageW, imageH, centre);
  if (!xf.valid())
  {
    vtkErrorMacro("The camera defines no projection (position on the focal point, view-up along "
                  "the view direction, or a non-positive view angle or parallel scale); nothing "
                  "rendered.");
    if (!parallel)
      return false;
    // Every process finds the same: the exchange below then carries nothing.
  }
  slv::RenderStats stats;
  if (parallel)
  {
    // What the triangles sent depend on (vtkScanlineSortFirst::Render): not
    // the transfer function, the blend arithmetic or the thread count.
    const slv::Camera cam = coreCamera(ren->GetActiveCamera());
    std::vector<double> key = { cam.position.x, cam.position.y, cam.position.z, cam.focalPoint.x,
      cam.focalPoint.y, cam.focalPoint.z, cam.viewUp.x, cam.viewUp.y, cam.viewUp.z, cam.viewAngle,
      double(cam.parallel), cam.parallelScale, cam.nearClip, viewportW, viewportH, double(imageW),
      double(imageH), centre.x, centre.y, centre.z, double(this->SceneBuildCount),
      double(this->GradientBuildCount), double(rs.shading.enabled), rs.shading.ambient,
      rs.shading.diffuse, rs.shading.specular, double(gradientOpacity), double(rs.blend),
      double(rs.overlap == slv::OverlapPolicy::Priority &&
             rs.priorityRule == slv::PriorityRule::FinestCell),
      double(rs.crop), double(rs.tree != nullptr), double(surfaces) };
    for (double v : rs.cropBox.lo)
      key.push_back(rs.crop ? v : 0);
    for (double v : rs.cropBox.hi)
      key.push_back(rs.crop ? v : 0);
    if (surfaces)
    {
      // Surfaces are lit per vertex before they are sent.
      for (const slv::Light& l : rs.lights)
        key.insert(key.end(),
          { l.direction.x, l.direction.y, l.direction.z, l.colour.x, l.colour.y, l.colour.z });
      for (const slv::Grid* g : d.GridPointers)
        if (g->surface)
        {
          const slv::SurfaceMaterial& m = g->surface->material;
          key.insert(
            key.end(), { m.colour.r, m.colour.g, m.colour.b, m.colour.a, double(m.pointColours),
                         m.opacity, m.ambient, m.diffuse, m.specular, m.specularPower,
                         m.specularColour.x, m.specularColour.y, m.specularColour.z });
        }
    }
    const bool rendered = d.SortFirst->Render(xf, d.Table, rs, key, d.Image, stats, this);
    std::copy(
      d.SortFirst->GetLastMaxTimes(), d.SortFirst->GetLastMaxTimes() + 3, this->LastMaxPhaseTimes);
    this->LastPreviewBoxCount = 0;
    this->LastPreviewError = 0;
    if (!rendered || !xf.valid())
      return false;
  }
  else if (approx)
  {
    if (d.PreviewSource != approx || d.PreviewDepth != this->PreviewDepth ||
        d.PreviewTolerance != this->PreviewTolerance || d.PreviewCrop != rs.crop ||
        (rs.crop && !(d.PreviewBox.contains(rs.cropBox) && rs.cropBox.contains(d.PreviewBox))))
    {
      slv::PreviewOptions po;
      po.depth = this->PreviewDepth;
      po.tolerance = this->PreviewTolerance;
      po.crop = rs.crop;
      po.cropBox = rs.cropBox;
      d.Preview = slv::buildPreviewGrid(d.Tree.tree, *approx, po, &d.PreviewInfo);
      d.PreviewSource = approx;
      d.PreviewDepth = this->PreviewDepth;
      d.PreviewTolerance = this->PreviewTolerance;
      d.PreviewCrop = rs.crop;
      d.PreviewBox = rs.cropBox;
    }
    rs.tree = nullptr; // the tree indexes the cells, not the boxes
    std::vector<const slv::Grid*> preview{ &d.Preview };
    for (const slv::Grid* g : d.GridPointers)
      if (g->surface) // surfaces are drawn as they are
        preview.push_back(g);
    slv::Renderer().render(preview, xf, d.Table, rs, depthLimit, d.Image, stats);
    this->LastPreviewBoxCount = d.PreviewInfo.boxes;
    this->LastPreviewError = d.PreviewInfo.maxError;
  }
  else
  {
    slv::Renderer().render(d.GridPointers, xf, d.Table, rs, depthLimit, d.Image, stats);
    this->LastPreviewBoxCount = 0;
    this->LastPreviewError = 0;
  }
  if (!parallel)
  {
    // The serial frame's phases, in the parallel ones' terms.
    this->LastMaxPhaseTimes[0] = stats.transformSeconds + stats.cullSeconds;
    this->LastMaxPhaseTimes[1] = 0;
    this->LastMaxPhaseTimes[2] = stats.bucketSeconds + stats.scanSeconds;
  }
  this->LastBucketSerialTime = stats.bucketSerialSeconds;
  d.BandTimes = stats.bandSeconds;
  this->LastCulledTriangleCount = stats.culledTriangles;
  this->LastCullTime = stats.cullSeconds;
  this->LastTriangleCount = stats.triangles;
  this->LastActiveTriangleCount = stats.activeTriangles;
  this->LastFragmentCount = stats.fragments;
  this->LastNearClippedCount = stats.nearClippedTriangles;
  this->LastStateErrors = stats.stateErrors;
  this->LastKernel = stats.kernel;
  this->LastTransformTime = stats.transformSeconds;
  this->LastBucketTime = stats.bucketSeconds;
  this->LastScanTime = stats.scanSeconds;
  if (stats.tooManyTriangles)
  {
    vtkErrorMacro(<< stats.triangles << " triangles exceed the 2^32 - 1 this mapper addresses; "
                  << "nothing rendered.");
    return false;
  }
  return true;
}

void vtkScanlineVolumeMapper::UpdateGradients()
{
  Internals& d = *this->Impl;
  if (d.GradientsDone)
    return;
  // Once per scene build (dataset and array), never per frame.
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  for (slv::Grid& g : d.Scene->GetGrids())
  {
    g.gradients = slv::pointGradients(g);
    if (g.cellScalars)
      vtkWarningMacro(<< g.name
                      << ": shading and gradient opacity need point scalars; its cells (cell "
                         "scalars, constant in each cell) are left as they are.");
  }
  timer->StopTimer();
  this->LastGradientTime = timer->GetElapsedTime();
  ++this->GradientBuildCount;
  d.GradientsDone = true;
}

bool vtkScanlineVolumeMapper::SetUpSurfaces()
{
  Internals& d = *this->Impl;
  vtkProperty* p = this->GetSurfaceProperty();
  vtkCompositeDataDisplayAttributes* attrs = d.Attributes;
  const std::vector<vtkDataObject*>& sources = d.Scene->GetSources();
  bool any = false;
  std::vector<slv::Grid>& grids = d.Scene->GetGrids();
  for (std::size_t g = 0; g < grids.size(); ++g)
  {
    if (!grids[g].surface)
      continue;
    slv::SurfaceMaterial& m = grids[g].surface->material;
    // The diffuse colour serves the ambient term too (vtkProperty::SetColor
    // and ParaView's solid colour set both alike).
    const double* c = p->GetDiffuseColor();
    const double* sc = p->GetSpecularColor();
    m.colour = { c[0], c[1], c[2], 1.0 };
    m.opacity = p->GetOpacity();
    m.ambient = p->GetAmbient();
    m.diffuse = p->GetDiffuse();
    m.specular = p->GetSpecular();
    m.specularPower = p->GetSpecularPower();
    m.specularColour = { sc[0], sc[1], sc[2] };
    m.pointColours = this->SurfaceScalarVisibility != 0;
    vtkDataObject* block = sources[g];
    if (attrs && block)
    {
      if (attrs->HasBlockColor(block))
      {
        const vtkColor3d bc = attrs->GetBlockColor(block);
        m.colour = { bc[0], bc[1], bc[2], 1.0 };
      }
      if (attrs->HasBlockOpacity(block))
        m.opacity = attrs->GetBlockOpacity(block);
      if (attrs->HasBlockVisibility(block) && !attrs->GetBlockVisibility(block))
        m.opacity = 0;
    }
    if (!std::isfinite(m.opacity))
      m.opacity = 0;
    any = any || grids[g].surface->visible();
  }
  return any;
}

void vtkScanlineVolumeMapper::SetUpLights(vtkRenderer* ren, std::vector<slv::Light>& lights)
{
  // The renderer's lights, as directions towards them; before the first
  // render there are none yet: a headlight, as VTK creates by default.
  vtkCamera* cam = ren->GetActiveCamera();
  const auto direction = [](const double* from, const double* to)
  {
    slv::Vec3 v{ from[0] - to[0], from[1] - to[1], from[2] - to[2] };
    const double n = std::sqrt(slv::dot(v, v));
    return n > 0 ? (1.0 / n) * v : slv::Vec3{ 0, 0, 1 };
  };
  vtkLightCollection* all = ren->GetLights();
  vtkCollectionSimpleIterator it;
  all->InitTraversal(it);
  while (vtkLight* l = all->GetNextLight(it))
  {
    if (!l->GetSwitch() || !(l->GetIntensity() > 0))
      continue;
    slv::Light out;
    if (l->LightTypeIsHeadlight())
      out.direction = direction(cam->GetPosition(), cam->GetFocalPoint());
    else
    {
      double p[3], f[3];
      l->GetTransformedPosition(p);
      l->GetTransformedFocalPoint(f);
      out.direction = direction(p, f);
    }
    const double* c = l->GetDiffuseColor();
    const double k = l->GetIntensity();
    out.colour = { k * c[0], k * c[1], k * c[2] };
    lights.push_back(out);
  }
  if (all->GetNumberOfItems() == 0)
    lights.push_back({ direction(cam->GetPosition(), cam->GetFocalPoint()), { 1, 1, 1 } });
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

  // Opaque geometry already drawn: its depth ends the rays (converted to view
  // depth with the camera's clipping range, sampled at each ray's pixel).
  std::vector<double> depth;
  vtkRenderWindow* win = ren->GetRenderWindow();
  const bool parallel = this->IsParallel();
  if (win && (!parallel || !this->Impl->WarnedParallelDepth) && HasOpaqueProps(ren))
  {
    std::vector<float> zbuf(static_cast<std::size_t>(vw) * vh, 1.0f);
    if (win->GetZbufferData(x0, y0, x0 + vw - 1, y0 + vh - 1, zbuf.data()) &&
        std::any_of(zbuf.begin(), zbuf.end(), [](float z) { return z < 1.0f; }))
    {
      vtkCamera* cam = ren->GetActiveCamera();
      double range[2];
      cam->GetClippingRange(range);
      const double n = range[0], f = range[1];
      const bool parallel = cam->GetParallelProjection() != 0;
      depth.assign(static_cast<std::size_t>(iw) * ih, std::numeric_limits<double>::infinity());
      for (int j = 0; j < ih; ++j)
        for (int i = 0; i < iw; ++i)
        {
          const int px = std::min(vw - 1, static_cast<int>((i + 0.5) * vw / iw));
          const int py = std::min(vh - 1, static_cast<int>((j + 0.5) * vh / ih));
          const double zb = zbuf[static_cast<std::size_t>(py) * vw + px];
          if (zb >= 1.0)
            continue;
          depth[static_cast<std::size_t>(j) * iw + i] =
            parallel ? n + zb * (f - n) : 2 * n * f / ((f + n) - (2 * zb - 1) * (f - n));
        }
    }
  }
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

void vtkScanlineVolumeMapper::GetLastBandTimes(vtkDoubleArray* out) const
{
  if (!out)
    return;
  const std::vector<double>& t = this->Impl->BandTimes;
  out->SetNumberOfComponents(1);
  out->SetNumberOfTuples(static_cast<vtkIdType>(t.size()));
  std::copy(t.begin(), t.end(), out->GetPointer(0));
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
}

void vtkScanlineVolumeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* policies[] = { "Average", "Priority", "Sum" };
  static const char* rules[] = { "FinestCell", "BlockOrder" };
  os << indent << "OverlapPolicy: " << policies[this->OverlapPolicy] << "\n";
  os << indent << "PriorityRule: " << rules[this->PriorityRule] << "\n";
  os << indent << "EarlyTerminationOpacity: " << this->EarlyTerminationOpacity << "\n";
  os << indent << "ImageSampleDistance: " << this->ImageSampleDistance << "\n";
  os << indent << "TransferFunctionSamples: " << this->TransferFunctionSamples << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  static const char* methods[] = { "Homogeneous", "PreIntegrated", "Subdivided" };
  os << indent << "IntegrationMethod: " << methods[this->IntegrationMethod] << "\n";
  os << indent << "Subdivisions: " << this->Subdivisions << "\n";
  os << indent << "QuadSplit: " << this->QuadSplit << "\n";
  os << indent << "PreIntegrationTableSize: " << this->PreIntegrationTableSize << "\n";
  os << indent << "PreIntegrationBuildCount: " << this->PreIntegrationBuildCount << "\n";
  os << indent << "UseKdTree: " << this->UseKdTree << "\n";
  os << indent << "PreviewDepth: " << this->PreviewDepth << "\n";
  os << indent << "PreviewTolerance: " << this->PreviewTolerance << "\n";
  os << indent << "KdTreeInUse: " << this->GetKdTreeInUse() << "\n";
  os << indent << "LastTriangleCount: " << this->LastTriangleCount << "\n";
  os << indent << "LastActiveTriangleCount: " << this->LastActiveTriangleCount << "\n";
  os << indent << "LastFragmentCount: " << this->LastFragmentCount << "\n";
  os << indent << "LastStateErrors: " << this->LastStateErrors << "\n";
  os << indent << "LastKernel: " << this->LastKernel << "\n";
  os << indent << "GradientBuildCount: " << this->GradientBuildCount << "\n";
  os << indent << "ForceGenericKernel: " << (this->ForceGenericKernel ? "on" : "off") << "\n";
  os << indent << "SceneBuildCount: " << this->SceneBuildCount << "\n";
  os << indent << "LastSceneBuildTime: " << this->LastSceneBuildTime << "\n";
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
