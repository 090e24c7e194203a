#include "vtkScanlineVolumeRepresentation.h"

#include "vtkAlgorithmOutput.h"
#include "vtkBoundingBox.h"
#include "vtkCellData.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkCompositeDataDisplayAttributes.h"
#include "vtkCompositeDataSet.h"
#include "vtkCompositeDataSetRange.h"
#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPVRenderView.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkScanlineBlockSelection.h"
#include "vtkScanlineVolumeMapper.h"
#include "vtkSmartPointer.h"
#include "vtkTransform.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

vtkStandardNewMacro(vtkScanlineVolumeRepresentation);

namespace
{
/// Calls f(dataset) for the input itself or for each dataset leaf of a tree.
template<typename F>
void forEachDataSet(vtkDataObject* obj, F&& f)
{
  if (auto* ds = vtkDataSet::SafeDownCast(obj))
  {
    f(ds);
  }
  else if (auto* cd = vtkCompositeDataSet::SafeDownCast(obj))
  {
    for (vtkDataObject* block : vtk::Range(cd, vtk::CompositeDataSetOptions::SkipEmptyNodes))
    {
      if (auto* leaf = vtkDataSet::SafeDownCast(block))
      {
        f(leaf);
      }
    }
  }
}

const char* associationName(int association)
{
  switch (association)
  {
    case vtkDataObject::FIELD_ASSOCIATION_POINTS:
      return "point";
    case vtkDataObject::FIELD_ASSOCIATION_CELLS:
      return "cell";
    case vtkDataObject::FIELD_ASSOCIATION_POINTS_THEN_CELLS:
      return "point or cell";
    default:
      return "field";
  }
}

/// What the delivered data holds for the selected colour array.
struct ArrayScan
{
  int leaves = 0;                                // dataset leaves with points
  int volumeLeaves = 0;                          // of those, not polygonal data
  int withPointArray = 0;                        // leaves whose point data has it (numeric)
  int withCellArray = 0;                         // leaves whose cell data has it (numeric)
  std::set<std::string> pointArrays, cellArrays; // numeric arrays there are
};

ArrayScan scanArrays(vtkDataObject* data, const std::string& name)
{
  ArrayScan s;
  forEachDataSet(data,
    [&](vtkDataSet* ds)
    {
      if (ds->GetNumberOfPoints() == 0)
      {
        return;
      }
      ++s.leaves;
      s.volumeLeaves += vtkPolyData::SafeDownCast(ds) ? 0 : 1;
      auto scanAttributes = [&](vtkDataSetAttributes* attr, std::set<std::string>& names)
      {
        vtkDataArray* found = nullptr;
        for (int i = 0; i < attr->GetNumberOfArrays(); ++i)
        {
          vtkDataArray* a = attr->GetArray(i); // numeric arrays only
          if (a && a->GetName())
          {
            names.insert(a->GetName());
            if (name == a->GetName())
            {
              found = a;
            }
          }
        }
        return found != nullptr;
      };
      s.withPointArray += scanAttributes(ds->GetPointData(), s.pointArrays) ? 1 : 0;
      s.withCellArray += scanAttributes(ds->GetCellData(), s.cellArrays) ? 1 : 0;
    });
  return s;
}

std::string joinNames(const std::set<std::string>& names)
{
  if (names.empty())
  {
    return "none";
  }
  std::ostringstream os;
  bool first = true;
  for (const auto& n : names)
  {
    os << (first ? "'" : ", '") << n << "'";
    first = false;
  }
  return os.str();
}
} // namespace

//----------------------------------------------------------------------------
vtkScanlineVolumeRepresentation::vtkScanlineVolumeRepresentation()
{
  this->Volume->SetMapper(this->Mapper);
  this->Volume->SetProperty(this->Property);
  // The view gets the bounds from SetGeometryBounds (all-reduced over the
  // ranks); prop bounds would make vtkPVRenderView::Update query the mapper
  // before this process has its data delivered.
  this->Volume->SetUseBounds(false);
  // pvbatch's and pvserver's MPI processes (one process elsewhere: serial).
  this->Mapper->SetController(vtkMultiProcessController::GetGlobalController());
  this->Mapper->SetCompositeDataDisplayAttributes(this->BlockAttributes);
  this->Property->SetScalarOpacityUnitDistance(1.0);
  // vtkVolumeProperty starts with one iso-value, 0; ParaView's with none.
  this->Property->GetIsoSurfaceValues()->SetNumberOfContours(0);
  vtkMath::UninitializeBounds(this->DataBounds);
}

//----------------------------------------------------------------------------
vtkScanlineVolumeRepresentation::~vtkScanlineVolumeRepresentation()
{
  if (vtkRenderer* ren = this->ObservedRenderer)
  {
    ren->RemoveObserver(this->StartObserver);
    ren->RemoveObserver(this->EndObserver);
  }
}

//----------------------------------------------------------------------------
vtkScanlineVolumeMapper* vtkScanlineVolumeRepresentation::GetMapper()
{
  return this->Mapper;
}

//----------------------------------------------------------------------------
int vtkScanlineVolumeRepresentation::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObjectTree");
  // Optional: the client of a client-server session has no input.
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

//----------------------------------------------------------------------------
int vtkScanlineVolumeRepresentation::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkMath::UninitializeBounds(this->DataBounds);
  this->DataSize = 0;

  vtkDataObject* input = inputVector[0]->GetNumberOfInformationObjects() == 1
                           ? vtkDataObject::GetData(inputVector[0], 0)
                           : nullptr;
  if (input)
  {
    // A shallow copy, so the upstream pipeline can move on while the view
    // holds what this representation delivered.
    vtkSmartPointer<vtkDataObject> cache;
    cache.TakeReference(input->NewInstance());
    cache->ShallowCopy(input);
    this->Blocks->Apply(cache); // hidden blocks out, before bounds and the mapper
    this->Cache = cache;

    vtkBoundingBox box;
    forEachDataSet(cache,
      [&](vtkDataSet* ds)
      {
        if (ds->GetNumberOfPoints() > 0)
        {
          box.AddBounds(ds->GetBounds());
        }
      });
    if (box.IsValid())
    {
      box.GetBounds(this->DataBounds);
    }
    this->DataSize = cache->GetActualMemorySize();
    this->TellWhereStockVolumeIsFaster(cache);
  }
  else
  {
    // Client side of client-server: nothing here, the server renders. A bare
    // vtkDataObject is the placeholder the view and the mapper ignore.
    this->Cache = vtkSmartPointer<vtkDataObject>::New();
  }
  this->LastArrayMessageKey.clear();
  return this->Superclass::RequestData(request, inputVector, outputVector);
}

//----------------------------------------------------------------------------
void vtkScanlineVolumeRepresentation::UpdateCropping()
{
  // Both boxes are the mapper's cropping with one sub-volume (the restrict
  // box of thesis 3.1.5). Stock Volume crops to CroppingOrigin + DataBounds
  // * CroppingScale; in parallel its bounds are each process's own, here
  // they are all processes' (shared by the mapper), so the box is the same
  // on every process.
  double lo[3] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  double hi[3] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
  const auto intersect = [&](int i, double a, double b)
  {
    lo[i] = std::max(lo[i], std::min(a, b));
    hi[i] = std::min(hi[i], std::max(a, b));
  };
  if (this->UseRestrictBox)
  {
    for (int i = 0; i < 3; ++i)
    {
      intersect(
        i, this->RestrictBoxPosition[i], this->RestrictBoxPosition[i] + this->RestrictBoxScale[i]);
    }
  }
  const double* bounds = this->DataBounds;
  vtkMultiProcessController* controller = this->Mapper->GetController();
  if (controller && controller->GetNumberOfProcesses() > 1)
  {
    bounds = this->Mapper->GetBounds(); // uninitialized before the first sharing
  }
  const bool haveBounds = vtkMath::AreBoundsInitialized(bounds);
  if (this->UseCropping && haveBounds)
  {
    for (int i = 0; i < 3; ++i)
    {
      intersect(i, this->CroppingOrigin[i] + bounds[2 * i] * this->CroppingScale[i],
        this->CroppingOrigin[i] + bounds[2 * i + 1] * this->CroppingScale[i]);
    }
  }
  if (!this->UseRestrictBox && !(this->UseCropping && haveBounds))
  {
    this->Mapper->CroppingOff();
    return;
  }
  double planes[6];
  for (int i = 0; i < 3; ++i)
  {
    // Boxes that do not meet leave an empty box: nothing is drawn.
    planes[2 * i] = lo[i];
    planes[2 * i + 1] = std::max(lo[i], hi[i]);
  }
  this->Mapper->SetCroppingRegionPlanes(planes);
  this->Mapper->SetCroppingRegionFlagsToSubVolume();
  this->Mapper->CroppingOn();
}

//----------------------------------------------------------------------------
void vtkScanlineVolumeRepresentation::TellWhereStockVolumeIsFaster(vtkDataObject* data)
{
  // Image data is what ParaView's Volume ray casts on the GPU, and a scan-line
  // pass over its voxel faces is the slower way to draw it; said once per
  // representation, only where nothing else (curvilinear, unstructured,
  // overlapping grids: this renderer's reason to exist) is volume-rendered.
  if (this->ToldImageData)
  {
    return;
  }
  vtkIdType images = 0, others = 0;
  forEachDataSet(data,
    [&](vtkDataSet* ds)
    {
      if (ds->GetNumberOfCells() == 0 || vtkPolyData::SafeDownCast(ds))
      {
        return; // empty, or a surface embedded in the volume
      }
      ++(vtkImageData::SafeDownCast(ds) ? images : others);
    });
  if (images > 0 && others == 0)
  {
    this->ToldImageData = true;
    vtkWarningMacro("Scan-line Volume: the input is image data only ("
                    << images
                    << " block(s)). ParaView's 'Volume' representation ray casts image data on "
                       "the GPU and is usually the faster choice for it; Scan-line Volume is made "
                       "for curvilinear, unstructured and overlapping grids. Said once.");
  }
}

//----------------------------------------------------------------------------
int vtkScanlineVolumeRepresentation::ProcessViewRequest(
  vtkInformationRequestKey* request_type, vtkInformation* inInfo, vtkInformation* outInfo)
{
  if (!this->Superclass::ProcessViewRequest(request_type, inInfo, outInfo))
  {
    return 0; // invisible, or not ready
  }

  if (request_type == vtkPVView::REQUEST_UPDATE())
  {
    vtkPVRenderView::SetPiece(inInfo, this, this->Cache, this->DataSize);
    // The volume is rendered where the data is, never shipped to the client.
    vtkPVRenderView::SetDeliverToClientAndRenderingProcesses(inInfo, this,
      /*deliver_to_client=*/false, /*gather_before_delivery=*/false);
    vtkPVRenderView::SetRequiresDistributedRendering(inInfo, this, true);
    // Several ranks: the blocks stay where they are and the mapper renders
    // sort-first over all ranks, exact where blocks on different ranks
    // overlap; no redistribution, no ordered compositing. Its steps are
    // collective, so every rank must render every frame, with data or not:
    // IceT's "render empty images".
    outInfo->Set(vtkPVRenderView::RENDER_EMPTY_IMAGES(), 1);
    // In data coordinates; the view applies the volume's matrix to them.
    vtkPVRenderView::SetGeometryBounds(inInfo, this, this->DataBounds, this->Volume->GetMatrix());
  }
  else if (request_type == vtkPVView::REQUEST_UPDATE_LOD())
  {
    // No separate LOD geometry: interactive renders use a coarser image.
    vtkPVRenderView::SetRequiresDistributedRenderingLOD(inInfo, this, true);
  }
  else if (request_type == vtkPVView::REQUEST_RENDER())
  {
    vtkAlgorithmOutput* producer = vtkPVRenderView::GetPieceProducer(inInfo, this);
    this->Mapper->SetInputConnection(producer);
    vtkDataObject* delivered = nullptr;
    if (producer && producer->GetProducer())
    {
      producer->GetProducer()->Update(producer->GetIndex());
      delivered = producer->GetProducer()->GetOutputDataObject(producer->GetIndex());
    }
    this->Blocks->FillAttributes(delivered, this->BlockAttributes);
    const bool drawable = this->UpdateMapperParameters(inInfo, delivered);
    // In parallel a rank without blocks of its own still renders (the
    // mapper's steps are collective); UpdateMapperParameters then refuses
    // only for reasons every rank shares (no colour array, wrong kind).
    this->Volume->SetVisibility(this->GetVisibility() && drawable ? 1 : 0);
    vtkMultiProcessController* controller = this->Mapper->GetController();
    if (controller && controller->GetNumberOfProcesses() > 1)
    {
      // IceT takes from each rank only the pixels its props' bounds cover,
      // and rank 0 draws every block: the volume's bounds are all ranks'
      // (collective, as this request runs on every rank before the frame).
      this->Volume->SetUseBounds(true);
      if (this->Volume->GetVisibility())
      {
        this->Mapper->SynchronizeParallelBounds();
        this->UpdateCropping(); // of the bounds of all processes' blocks
      }
    }
    this->UpdateRendererObservers();
  }
  return 1;
}

//----------------------------------------------------------------------------
bool vtkScanlineVolumeRepresentation::UpdateMapperParameters(
  vtkInformation* inInfo, vtkDataObject* delivered)
{
  // Interactive render: the view asks for LOD, or the window for an
  // interactive frame rate (vtkPVRenderView::InteractiveRender sets 5,
  // StillRender 0.002).
  bool interactive =
    inInfo->Has(vtkPVRenderView::USE_LOD()) != 0 && inInfo->Get(vtkPVRenderView::USE_LOD()) != 0;
  if (auto* view = vtkPVView::SafeDownCast(this->GetView()))
  {
    if (vtkRenderWindow* win = view->GetRenderWindow())
    {
      interactive = interactive || win->GetDesiredUpdateRate() > 1.0;
    }
  }
  const double distance =
    interactive ? std::max(this->ImageSampleDistance, this->InteractiveImageSampleDistance)
                : this->ImageSampleDistance;
  this->Mapper->SetImageSampleDistance(distance);
  this->LastRenderImageSampleDistance = distance;
  this->LastRenderInteractive = interactive ? 1 : 0;
  // The interactive preview (InteractivePreviewDepth) is decided below, once
  // the array is selected and the mapper can tell whether a tree is in use.
  this->Mapper->SetPreviewDepth(this->PreviewDepth);
  this->LastRenderPreviewDepth = this->Mapper->GetPreviewDepth();

  this->Mapper->SetOverlapPolicy(this->OverlapPolicy);
  this->Mapper->SetPriorityRule(this->PriorityRule);
  this->Mapper->SetEarlyTerminationOpacity(this->EarlyTerminationOpacity);
  this->Mapper->SetNumberOfThreads(this->NumberOfThreads);
  this->Mapper->SetIntegrationMethod(this->IntegrationMethod);
  this->Mapper->SetBlendMode(this->BlendMode);
  this->Mapper->SetSubdivisions(this->Subdivisions);
  this->Mapper->SetPreIntegrationTableSize(this->PreIntegrationTableSize);
  this->Mapper->SetQuadSplit(this->QuadSplit);
  this->Mapper->SetUseKdTree(this->UseKdTree);
  this->Mapper->SetPreviewTolerance(this->PreviewTolerance);
  // A vector renders as the colour map shows it (Magnitude or a component),
  // as ParaView's Volume does; RGB colouring has no volume meaning here.
  vtkColorTransferFunction* lut = this->Property->GetRGBTransferFunction();
  this->Mapper->SetVectorMode(lut->GetVectorMode() == vtkScalarsToColors::MAGNITUDE
                                ? vtkScanlineVolumeMapper::MAGNITUDE
                                : vtkScanlineVolumeMapper::COMPONENT);
  this->Mapper->SetVectorComponent(lut->GetVectorComponent());

  this->UpdateCropping();

  // Gradient opacity: no points is 1 everywhere, which the mapper skips.
  const bool gradientOpacity = this->UseGradientOpacity && this->GradientOpacity->GetSize() > 0;
  this->Property->SetDisableGradientOpacity(gradientOpacity ? 0 : 1);
  if (gradientOpacity)
  {
    this->Property->SetGradientOpacity(this->GradientOpacity);
  }

  // Colour mapping as stock Volume's: dependent components unless the
  // colour map maps each component (the separate opacity array, below,
  // takes precedence in the mapper).
  this->Property->SetIndependentComponents(
    this->MapScalars && !this->MultiComponentsMapping ? 1 : 0);

  // The colour array (ColorArrayName -> SetInputArrayToProcess).
  std::string name;
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkInformation* arrayInfo = this->GetInputArrayInformation(0);
  if (arrayInfo && arrayInfo->Has(vtkDataObject::FIELD_NAME()))
  {
    const char* n = arrayInfo->Get(vtkDataObject::FIELD_NAME());
    name = n ? n : "";
    if (arrayInfo->Has(vtkDataObject::FIELD_ASSOCIATION()))
    {
      association = arrayInfo->Get(vtkDataObject::FIELD_ASSOCIATION());
    }
  }

  // Report each distinct problem once (per data, array and association).
  std::ostringstream keyStream;
  keyStream << name << '|' << association << '|' << static_cast<void*>(delivered) << '|'
            << (delivered ? delivered->GetMTime() : 0) << '|' << this->UseSeparateOpacityArray
            << '|' << this->OpacityArrayName << '|' << this->OpacityArrayAssociation;
  const std::string key = keyStream.str();
  const bool report = key != this->LastArrayMessageKey;
  this->LastArrayMessageKey = key;

  // In parallel a rank may hold no blocks, or none with the array, while
  // others do: only the reasons all ranks share stop the rendering.
  const bool parallel =
    this->Mapper->GetController() && this->Mapper->GetController()->GetNumberOfProcesses() > 1;
  const ArrayScan scan = scanArrays(delivered, name);
  if (scan.leaves == 0 && !parallel)
  {
    // ParaView's placeholder (a bare vtkDataObject) where the data is not,
    // e.g. on the client of a client-server session: silently nothing.
    // Every block hidden in the Multiblock Inspector: an empty view is
    // what was asked for.
    if (report && this->Blocks->GetNumberOfHiddenBlocks() == 0 &&
        (vtkDataSet::SafeDownCast(delivered) || vtkCompositeDataSet::SafeDownCast(delivered)))
    {
      vtkWarningMacro("Scan-line Volume: the input " << delivered->GetClassName()
                                                     << " has no points; nothing is drawn.");
    }
    return false;
  }

  // Polygonal blocks are drawn only as surfaces embedded in a volume; with
  // no volume at all ParaView still offers this representation (it offers
  // every type of a composite representation), so say why nothing shows.
  if (scan.volumeLeaves == 0 && !parallel)
  {
    if (report)
    {
      vtkWarningMacro(
        "Scan-line Volume renders volumes; the input holds only polygonal data ("
        << scan.leaves << (scan.leaves == 1 ? " vtkPolyData block" : " vtkPolyData blocks")
        << "), so nothing is drawn. Show it as Surface, or volume render a dataset with "
           "3D cells.");
    }
    return false;
  }

  if (name.empty())
  {
    if (report)
    {
      vtkWarningMacro("Scan-line Volume: no colour array is selected (solid colour); nothing is "
                      "drawn. Colour by a point or cell array to render the volume.");
    }
    return false;
  }
  if (association != vtkDataObject::FIELD_ASSOCIATION_POINTS &&
      association != vtkDataObject::FIELD_ASSOCIATION_CELLS &&
      association != vtkDataObject::FIELD_ASSOCIATION_POINTS_THEN_CELLS)
  {
    if (report)
    {
      vtkErrorMacro(
        "Scan-line Volume: the colour array '"
        << name << "' is " << associationName(association)
        << " data; only point or cell arrays can be volume rendered. Nothing is drawn.");
    }
    return false;
  }

  bool cells = association == vtkDataObject::FIELD_ASSOCIATION_CELLS;
  if (association == vtkDataObject::FIELD_ASSOCIATION_POINTS_THEN_CELLS)
  {
    cells = scan.withPointArray == 0 && scan.withCellArray > 0;
  }
  {
    const int found = cells ? scan.withCellArray : scan.withPointArray;
    if (found == 0 && !parallel)
    {
      if (report)
      {
        vtkErrorMacro("Scan-line Volume: no block of the input has the "
                      << (cells ? "cell" : "point") << " array '" << name
                      << "'; nothing is drawn. Point arrays: " << joinNames(scan.pointArrays)
                      << "; cell arrays: " << joinNames(scan.cellArrays) << ".");
      }
      return false;
    }
    if (report && found < scan.leaves)
    {
      vtkWarningMacro("Scan-line Volume: " << scan.leaves - found << " of " << scan.leaves
                                           << " blocks lack the " << (cells ? "cell" : "point")
                                           << " array '" << name << "' and are not drawn.");
    }
  }

  // The separate opacity array, of the colour array's association.
  std::string opacityName;
  if (this->UseSeparateOpacityArray && this->OpacityArrayName.empty())
  {
    if (report)
    {
      vtkWarningMacro("Scan-line Volume: Use Separate Opacity Array is on with no opacity array "
                      "chosen; the colour array '"
                      << name << "' gives the opacity.");
    }
  }
  else if (this->UseSeparateOpacityArray)
  {
    const bool opacityCells =
      this->OpacityArrayAssociation == vtkDataObject::FIELD_ASSOCIATION_CELLS;
    const bool opacityPoints =
      this->OpacityArrayAssociation == vtkDataObject::FIELD_ASSOCIATION_POINTS;
    if ((cells && !opacityCells) || (!cells && !opacityPoints))
    {
      if (report)
      {
        vtkErrorMacro(
          "Scan-line Volume: the opacity array '"
          << this->OpacityArrayName << "' is " << associationName(this->OpacityArrayAssociation)
          << " data and the colour array '" << name << "' " << (cells ? "cell" : "point")
          << " data; a separate opacity array must be of the colour array's kind. Nothing "
             "is drawn.");
      }
      return false;
    }
    opacityName = this->OpacityArrayName;
  }
  this->Mapper->SelectOpacityArray(opacityName.c_str());
  this->Mapper->SetOpacityArrayComponent(this->OpacityArrayComponent);

  this->Mapper->SelectScalarArray(name.c_str());
  if (cells)
  {
    this->Mapper->SetScalarModeToUseCellFieldData();
  }
  else
  {
    this->Mapper->SetScalarModeToUsePointFieldData();
  }

  // Interactive preview: the k-d tree's approximation instead of the coarser
  // sample distance, when a tree is in use. GetBounds() brings the mapper's
  // scene (and tree) up to date for this data and array: built once, reused
  // by the render that follows.
  // Not in parallel: the mapper draws no previews there, and each rank's
  // tree could change its own sample distance, not the others'.
  if (interactive && this->InteractivePreviewDepth >= 0 && !parallel)
  {
    this->Mapper->GetBounds();
    if (this->Mapper->GetKdTreeInUse())
    {
      this->Mapper->SetPreviewDepth(this->InteractivePreviewDepth);
      this->Mapper->SetImageSampleDistance(this->ImageSampleDistance);
      this->LastRenderImageSampleDistance = this->ImageSampleDistance;
      this->LastRenderPreviewDepth = this->Mapper->GetPreviewDepth();
    }
  }
  return true;
}

//----------------------------------------------------------------------------
bool vtkScanlineVolumeRepresentation::AddToView(vtkView* view)
{
  auto* rview = vtkPVRenderView::SafeDownCast(view);
  if (!rview)
  {
    return false;
  }
  rview->GetRenderer()->AddVolume(this->Volume);
  const bool added = this->Superclass::AddToView(view);
  this->UpdateRendererObservers();
  return added;
}

//----------------------------------------------------------------------------
bool vtkScanlineVolumeRepresentation::RemoveFromView(vtkView* view)
{
  auto* rview = vtkPVRenderView::SafeDownCast(view);
  if (!rview)
  {
    return false;
  }
  rview->GetRenderer()->RemoveVolume(this->Volume);
  const bool removed = this->Superclass::RemoveFromView(view);
  this->UpdateRendererObservers(); // GetView() is now null: stop observing
  return removed;
}

//----------------------------------------------------------------------------
void vtkScanlineVolumeRepresentation::SetVisibility(bool val)
{
  this->Superclass::SetVisibility(val);
  this->Volume->SetVisibility(val ? 1 : 0);
  this->UpdateRendererObservers();
}

//----------------------------------------------------------------------------
void vtkScanlineVolumeRepresentation::UpdateRendererObservers()
{
  vtkRenderer* wanted = nullptr;
  if (this->GetVisibility())
  {
    if (auto* rview = vtkPVRenderView::SafeDownCast(this->GetView()))
    {
      wanted = rview->GetRenderer();
    }
  }
  if (wanted == this->ObservedRenderer)
  {
    return;
  }
  if (vtkRenderer* old = this->ObservedRenderer)
  {
    old->RemoveObserver(this->StartObserver);
    old->RemoveObserver(this->EndObserver);
    if (this->RestoreDepthPeelingForVolumes) // hidden in the middle of a render
    {
      old->SetUseDepthPeelingForVolumes(true);
    }
  }
  this->RestoreDepthPeelingForVolumes = false;
  this->StartObserver = this->EndObserver = 0;
  this->ObservedRenderer = wanted;
  if (wanted)
  {
    this->StartObserver = wanted->AddObserver(
      vtkCommand::StartEvent, this, &vtkScanlineVolumeRepresentation::OnRendererStart);
    this->EndObserver = wanted->AddObserver(
      vtkCommand::EndEvent, this, &vtkScanlineVolumeRepresentation::OnRendererEnd);
  }
}

//----------------------------------------------------------------------------
void vtkScanlineVolumeRepresentation::OnRendererStart()
{
  vtkRenderer* ren = this->ObservedRenderer;
  if (!ren)
  {
    return;
  }
  // One process draws its volume inside depth peeling (the mapper's depth
  // profiles); a parallel frame cannot, so there it is switched off.
  // Another visible Scan-line Volume representation may have switched it off
  // already; then that one restores it.
  this->RestoreDepthPeelingForVolumes =
    this->Mapper->IsParallel() && ren->GetUseDepthPeelingForVolumes();
  if (this->RestoreDepthPeelingForVolumes)
  {
    ren->SetUseDepthPeelingForVolumes(false);
  }
  this->LastRenderSuspendedDepthPeelingForVolumes = this->RestoreDepthPeelingForVolumes ? 1 : 0;
}

//----------------------------------------------------------------------------
void vtkScanlineVolumeRepresentation::OnRendererEnd()
{
  vtkRenderer* ren = this->ObservedRenderer;
  if (ren && this->RestoreDepthPeelingForVolumes)
  {
    ren->SetUseDepthPeelingForVolumes(true);
  }
  this->RestoreDepthPeelingForVolumes = false;
}

//----------------------------------------------------------------------------
// Block properties: the selection applies in RequestData, hence MarkModified.
void vtkScanlineVolumeRepresentation::AddBlockSelector(const char* selector)
{
  this->Blocks->AddSelector(selector);
  this->MarkModified();
}

void vtkScanlineVolumeRepresentation::RemoveAllBlockSelectors()
{
  this->Blocks->RemoveAllSelectors();
  this->MarkModified();
}

void vtkScanlineVolumeRepresentation::SetBlockColor(
  const char* selector, double r, double g, double b)
{
  this->Blocks->SetColor(selector, r, g, b);
  this->MarkModified();
}

void vtkScanlineVolumeRepresentation::RemoveAllBlockColors()
{
  this->Blocks->RemoveAllColors();
  this->MarkModified();
}

void vtkScanlineVolumeRepresentation::SetBlockOpacity(const char* selector, double opacity)
{
  this->Blocks->SetOpacity(selector, opacity);
  this->MarkModified();
}

void vtkScanlineVolumeRepresentation::RemoveAllBlockOpacities()
{
  this->Blocks->RemoveAllOpacities();
  this->MarkModified();
}

void vtkScanlineVolumeRepresentation::SetActiveAssembly(const char* name)
{
  this->Blocks->SetAssembly(name);
  this->MarkModified();
}

//----------------------------------------------------------------------------
void vtkScanlineVolumeRepresentation::SetLookupTable(vtkScalarsToColors* lut)
{
  auto* ctf = vtkColorTransferFunction::SafeDownCast(lut);
  if (lut && !ctf)
  {
    vtkErrorMacro("Scan-line Volume: the lookup table must be a vtkColorTransferFunction, not "
                  << lut->GetClassName() << "; ignored.");
    return;
  }
  if (ctf)
  {
    this->Property->SetColor(ctf);
  }
  else
  {
    this->Property->SetColor(static_cast<vtkColorTransferFunction*>(nullptr));
  }
}

//----------------------------------------------------------------------------
namespace
{
bool finiteValue(vtkObject* self, const char* name, double v)
{
  if (std::isfinite(v))
    return true;
  vtkErrorWithObjectMacro(
    self, "Scan-line Volume: " << name << " must be finite, not " << v << "; kept as it was.");
  return false;
}
} // namespace

void vtkScanlineVolumeRepresentation::SetNumberOfIsosurfaces(int n)
{
  this->Property->GetIsoSurfaceValues()->SetNumberOfContours(std::max(0, n));
}

void vtkScanlineVolumeRepresentation::SetIsosurfaceValue(int i, double value)
{
  if (i >= 0 && finiteValue(this, "IsosurfaceValues", value))
    this->Property->GetIsoSurfaceValues()->SetValue(i, value);
}

void vtkScanlineVolumeRepresentation::SetSliceFunction(vtkImplicitFunction* function)
{
  this->Property->SetSliceFunction(function);
}

void vtkScanlineVolumeRepresentation::AddGradientOpacityPoint(double magnitude, double factor)
{
  if (!finiteValue(this, "GradientOpacityPoints", magnitude) ||
      !finiteValue(this, "GradientOpacityPoints", factor))
  {
    return;
  }
  this->GradientOpacity->AddPoint(std::clamp(magnitude, 0.0, 1e30), std::clamp(factor, 0.0, 1.0));
  this->Modified();
}

void vtkScanlineVolumeRepresentation::RemoveAllGradientOpacityPoints()
{
  this->GradientOpacity->RemoveAllPoints();
  this->Modified();
}

void vtkScanlineVolumeRepresentation::SelectOpacityArray(
  int, int, int, int fieldAssociation, const char* name)
{
  const std::string n = name ? name : "";
  if (n == this->OpacityArrayName && fieldAssociation == this->OpacityArrayAssociation)
  {
    return;
  }
  this->OpacityArrayName = n;
  this->OpacityArrayAssociation = fieldAssociation;
  this->Modified();
}

void vtkScanlineVolumeRepresentation::SelectOpacityArrayComponent(int component)
{
  const int c = std::clamp(
    component, slv::settings::opacityArrayComponent.lo, slv::settings::opacityArrayComponent.hi);
  if (c != this->OpacityArrayComponent)
  {
    this->OpacityArrayComponent = c;
    this->Modified();
  }
}

void vtkScanlineVolumeRepresentation::SetShade(int shade)
{
  this->Property->SetShade(shade ? 1 : 0);
}

void vtkScanlineVolumeRepresentation::SetAmbient(double v)
{
  if (!finiteValue(this, "Ambient", v))
    return;
  this->Property->SetAmbient(v);
  this->Mapper->GetSurfaceProperty()->SetAmbient(v);
}

void vtkScanlineVolumeRepresentation::SetDiffuse(double v)
{
  if (!finiteValue(this, "Diffuse", v))
    return;
  this->Property->SetDiffuse(v);
  this->Mapper->GetSurfaceProperty()->SetDiffuse(v);
}

void vtkScanlineVolumeRepresentation::SetSpecular(double v)
{
  if (!finiteValue(this, "Specular", v))
    return;
  this->Property->SetSpecular(v);
  this->Mapper->GetSurfaceProperty()->SetSpecular(v);
}

void vtkScanlineVolumeRepresentation::SetSpecularPower(double v)
{
  if (!finiteValue(this, "SpecularPower", v))
    return;
  this->Property->SetSpecularPower(v);
  this->Mapper->GetSurfaceProperty()->SetSpecularPower(v);
}

void vtkScanlineVolumeRepresentation::SetSpecularColor(double r, double g, double b)
{
  if (finiteValue(this, "SpecularColor", r + g + b))
    this->Mapper->GetSurfaceProperty()->SetSpecularColor(r, g, b);
}

void vtkScanlineVolumeRepresentation::SetDiffuseColor(double r, double g, double b)
{
  // Ambient and diffuse colour, as ParaView's solid colour sets both.
  if (!finiteValue(this, "DiffuseColor", r + g + b))
    return;
  this->Mapper->GetSurfaceProperty()->SetDiffuseColor(r, g, b);
  this->Mapper->GetSurfaceProperty()->SetAmbientColor(r, g, b);
}

void vtkScanlineVolumeRepresentation::SetOpacity(double v)
{
  if (finiteValue(this, "Opacity", v))
    this->Mapper->GetSurfaceProperty()->SetOpacity(v);
}

//----------------------------------------------------------------------------
void vtkScanlineVolumeRepresentation::SetScalarOpacity(vtkPiecewiseFunction* pwf)
{
  this->Property->SetScalarOpacity(pwf);
}

//----------------------------------------------------------------------------
void vtkScanlineVolumeRepresentation::SetScalarOpacityUnitDistance(double val)
{
  if (!(val > 0.0) || !std::isfinite(val))
  {
    vtkErrorMacro("Scan-line Volume: ScalarOpacityUnitDistance must be a positive number, not "
                  << val << "; kept " << this->Property->GetScalarOpacityUnitDistance() << ".");
    return;
  }
  this->Property->SetScalarOpacityUnitDistance(val);
}

//----------------------------------------------------------------------------
double vtkScanlineVolumeRepresentation::GetScalarOpacityUnitDistance()
{
  return this->Property->GetScalarOpacityUnitDistance();
}

//----------------------------------------------------------------------------
void vtkScanlineVolumeRepresentation::SetClamped(
  double& member, double val, const slv::Setting<double>& setting)
{
  const char* name = setting.name;
  if (std::isnan(val))
  {
    vtkErrorMacro("Scan-line Volume: " << name << " cannot be NaN; kept " << member << ".");
    return;
  }
  val = setting.clamp(val);
  if (val != member)
  {
    member = val;
    this->Modified();
  }
}

//----------------------------------------------------------------------------
void vtkScanlineVolumeRepresentation::SetClamped3(
  double member[3], const double val[3], const slv::Setting<double>& setting)
{
  const char* name = setting.name;
  if (std::isnan(val[0]) || std::isnan(val[1]) || std::isnan(val[2]))
  {
    vtkErrorMacro("Scan-line Volume: " << name << " cannot be NaN; kept (" << member[0] << ", "
                                       << member[1] << ", " << member[2] << ").");
    return;
  }
  for (int i = 0; i < 3; ++i)
  {
    this->SetClamped(member[i], val[i], setting);
  }
}

//----------------------------------------------------------------------------
void vtkScanlineVolumeRepresentation::SetPosition(double x, double y, double z)
{
  this->Volume->SetPosition(x, y, z);
  this->Modified();
}

void vtkScanlineVolumeRepresentation::SetScale(double x, double y, double z)
{
  this->Volume->SetScale(x, y, z);
  this->Modified();
}

void vtkScanlineVolumeRepresentation::SetOrientation(double x, double y, double z)
{
  this->Volume->SetOrientation(x, y, z);
  this->Modified();
}

void vtkScanlineVolumeRepresentation::SetOrigin(double x, double y, double z)
{
  this->Volume->SetOrigin(x, y, z);
  this->Modified();
}

void vtkScanlineVolumeRepresentation::SetUserTransform(const double matrix[16])
{
  vtkNew<vtkTransform> t;
  t->SetMatrix(matrix);
  this->Volume->SetUserTransform(t);
  this->Modified();
}

//----------------------------------------------------------------------------
void vtkScanlineVolumeRepresentation::SetRestrictBoxPosition(double x, double y, double z)
{
  const double val[3] = { x, y, z };
  this->SetClamped3(this->RestrictBoxPosition, val, slv::settings::restrictBoxPosition);
}

//----------------------------------------------------------------------------
void vtkScanlineVolumeRepresentation::SetRestrictBoxPosition(const double val[3])
{
  this->SetRestrictBoxPosition(val[0], val[1], val[2]);
}

//----------------------------------------------------------------------------
void vtkScanlineVolumeRepresentation::SetRestrictBoxScale(double x, double y, double z)
{
  const double val[3] = { x, y, z };
  this->SetClamped3(this->RestrictBoxScale, val, slv::settings::restrictBoxScale);
}

//----------------------------------------------------------------------------
void vtkScanlineVolumeRepresentation::SetRestrictBoxScale(const double val[3])
{
  this->SetRestrictBoxScale(val[0], val[1], val[2]);
}

//----------------------------------------------------------------------------
void vtkScanlineVolumeRepresentation::SetCroppingOrigin(const double val[3])
{
  this->SetClamped3(this->CroppingOrigin, val, slv::settings::croppingOrigin);
}

//----------------------------------------------------------------------------
void vtkScanlineVolumeRepresentation::SetCroppingScale(const double val[3])
{
  this->SetClamped3(this->CroppingScale, val, slv::settings::croppingScale);
}

//----------------------------------------------------------------------------
void vtkScanlineVolumeRepresentation::SetPreviewTolerance(double val)
{
  this->SetClamped(this->PreviewTolerance, val, slv::settings::previewTolerance);
}

//----------------------------------------------------------------------------
vtkIdType vtkScanlineVolumeRepresentation::GetLastRenderCulledTriangleCount()
{
  return static_cast<vtkIdType>(this->Mapper->GetLastCulledTriangleCount());
}

//----------------------------------------------------------------------------
vtkIdType vtkScanlineVolumeRepresentation::GetLastRenderPreviewBoxCount()
{
  return static_cast<vtkIdType>(this->Mapper->GetLastPreviewBoxCount());
}

//----------------------------------------------------------------------------
double vtkScanlineVolumeRepresentation::GetLastRenderPreviewError()
{
  return this->Mapper->GetLastPreviewError();
}

//----------------------------------------------------------------------------
int vtkScanlineVolumeRepresentation::GetLastRenderKdTreeInUse()
{
  return this->Mapper->GetKdTreeInUse() ? 1 : 0;
}

//----------------------------------------------------------------------------
vtkIdType vtkScanlineVolumeRepresentation::GetLastRenderProcesses()
{
  vtkMultiProcessController* c = this->Mapper->GetController();
  return c ? c->GetNumberOfProcesses() : 1;
}

vtkIdType vtkScanlineVolumeRepresentation::GetLastRenderNumberOfGrids()
{
  return this->Mapper->GetNumberOfGrids();
}

vtkIdType vtkScanlineVolumeRepresentation::GetLastRenderFragmentCount()
{
  return static_cast<vtkIdType>(this->Mapper->GetLastFragmentCount());
}

vtkIdType vtkScanlineVolumeRepresentation::GetLastRenderBytesSent()
{
  return static_cast<vtkIdType>(this->Mapper->GetLastBytesSent());
}

vtkIdType vtkScanlineVolumeRepresentation::GetLastRenderBytesReceived()
{
  return static_cast<vtkIdType>(this->Mapper->GetLastBytesReceived());
}

double vtkScanlineVolumeRepresentation::GetLastRenderDistributeTime()
{
  return this->Mapper->GetLastDistributeTime();
}

double vtkScanlineVolumeRepresentation::GetLastRenderExchangeTime()
{
  return this->Mapper->GetLastExchangeTime();
}

double vtkScanlineVolumeRepresentation::GetLastRenderGatherTime()
{
  return this->Mapper->GetLastGatherTime();
}

double vtkScanlineVolumeRepresentation::GetLastRenderScanTime()
{
  return this->Mapper->GetLastScanTime();
}

vtkIdType vtkScanlineVolumeRepresentation::GetLastRenderTrianglesReused()
{
  return this->Mapper->GetLastTrianglesReused() ? 1 : 0;
}

vtkIdType vtkScanlineVolumeRepresentation::GetLastRenderBytesTotal()
{
  return static_cast<vtkIdType>(this->Mapper->GetLastBytesTotal());
}

double vtkScanlineVolumeRepresentation::GetLastRenderMaxDistributeTime()
{
  return this->Mapper->GetLastMaxPhaseTimes()[0];
}

double vtkScanlineVolumeRepresentation::GetLastRenderMaxExchangeTime()
{
  return this->Mapper->GetLastMaxPhaseTimes()[1];
}

double vtkScanlineVolumeRepresentation::GetLastRenderMaxScanTime()
{
  return this->Mapper->GetLastMaxPhaseTimes()[2];
}

//----------------------------------------------------------------------------
void vtkScanlineVolumeRepresentation::SetEarlyTerminationOpacity(double val)
{
  this->SetClamped(this->EarlyTerminationOpacity, val, slv::settings::earlyTerminationOpacity);
}

//----------------------------------------------------------------------------
void vtkScanlineVolumeRepresentation::SetImageSampleDistance(double val)
{
  this->SetClamped(this->ImageSampleDistance, val, slv::settings::imageSampleDistance);
}

//----------------------------------------------------------------------------
void vtkScanlineVolumeRepresentation::SetInteractiveImageSampleDistance(double val)
{
  this->SetClamped(
    this->InteractiveImageSampleDistance, val, slv::settings::interactiveImageSampleDistance);
}

//----------------------------------------------------------------------------
void vtkScanlineVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OverlapPolicy: " << this->OverlapPolicy << "\n";
  os << indent << "PriorityRule: " << this->PriorityRule << "\n";
  os << indent << "EarlyTerminationOpacity: " << this->EarlyTerminationOpacity << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "IntegrationMethod: " << this->IntegrationMethod << "\n";
  os << indent << "BlendMode: " << this->BlendMode << "\n";
  os << indent << "Subdivisions: " << this->Subdivisions << "\n";
  os << indent << "PreIntegrationTableSize: " << this->PreIntegrationTableSize << "\n";
  os << indent << "QuadSplit: " << this->QuadSplit << "\n";
  os << indent << "ImageSampleDistance: " << this->ImageSampleDistance << "\n";
  os << indent << "InteractiveImageSampleDistance: " << this->InteractiveImageSampleDistance
     << "\n";
  os << indent << "UseRestrictBox: " << this->UseRestrictBox << "\n";
  os << indent << "RestrictBoxPosition: (" << this->RestrictBoxPosition[0] << ", "
     << this->RestrictBoxPosition[1] << ", " << this->RestrictBoxPosition[2] << ")\n";
  os << indent << "RestrictBoxScale: (" << this->RestrictBoxScale[0] << ", "
     << this->RestrictBoxScale[1] << ", " << this->RestrictBoxScale[2] << ")\n";
  os << indent << "UseCropping: " << this->UseCropping << "\n";
  os << indent << "CroppingOrigin: (" << this->CroppingOrigin[0] << ", " << this->CroppingOrigin[1]
     << ", " << this->CroppingOrigin[2] << ")\n";
  os << indent << "CroppingScale: (" << this->CroppingScale[0] << ", " << this->CroppingScale[1]
     << ", " << this->CroppingScale[2] << ")\n";
  os << indent << "UseGradientOpacity: " << this->UseGradientOpacity << " ("
     << this->GradientOpacity->GetSize() << " points)\n";
  os << indent << "MapScalars: " << this->MapScalars << "\n";
  os << indent << "MultiComponentsMapping: " << this->MultiComponentsMapping << "\n";
  os << indent << "UseSeparateOpacityArray: " << this->UseSeparateOpacityArray << "\n";
  os << indent << "OpacityArrayName: " << this->OpacityArrayName << " ("
     << associationName(this->OpacityArrayAssociation) << ")\n";
  os << indent << "OpacityArrayComponent: " << this->OpacityArrayComponent << "\n";
  os << indent << "UseKdTree: " << this->UseKdTree << "\n";
  os << indent << "PreviewDepth: " << this->PreviewDepth << "\n";
  os << indent << "PreviewTolerance: " << this->PreviewTolerance << "\n";
  os << indent << "InteractivePreviewDepth: " << this->InteractivePreviewDepth << "\n";
  os << indent << "LastRenderImageSampleDistance: " << this->LastRenderImageSampleDistance << "\n";
  os << indent << "LastRenderInteractive: " << this->LastRenderInteractive << "\n";
  os << indent << "LastRenderPreviewDepth: " << this->LastRenderPreviewDepth << "\n";
  os << indent << "LastRenderSuspendedDepthPeelingForVolumes: "
     << this->LastRenderSuspendedDepthPeelingForVolumes << "\n";
  os << indent << "DataSize (KiB): " << this->DataSize << "\n";
  os << indent << "Mapper:\n";
  this->Mapper->PrintSelf(os, indent.GetNextIndent());
  os << indent << "Blocks:\n";
  this->Blocks->PrintSelf(os, indent.GetNextIndent());
}
