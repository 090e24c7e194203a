/**
 * @class   vtkScanlineVolumeRepresentation
 * @brief   ParaView's "Scan-line Volume" representation: vtkScanlineVolumeMapper
 *          on a plain vtkVolume, for multiblock, partitioned and single
 *          datasets whose blocks may intersect.
 *
 * vtkScanlineVolumeRepresentation is a vtkPVDataRepresentation (not a
 * vtkVolumeRepresentation): ParaView's vtkPVLODVolume skips any volume mapper
 * whose input is not a single dataset with scalars, unless it is a
 * vtkMultiBlockVolumeMapper, so this class renders through its own vtkVolume.
 *
 * Data movement: the input is shallow-copied in RequestData, handed to the
 * view with vtkPVRenderView::SetPiece() and taken back from
 * vtkPVRenderView::GetPieceProducer() in REQUEST_RENDER. The volume is always
 * rendered where the data is (SetRequiresDistributedRendering): in
 * client-server mode the server renders and the client's mapper gets the
 * empty placeholder, which it ignores. The data bounds go to
 * vtkPVRenderView::SetGeometryBounds() so Reset Camera and the clipping range
 * see the volume.
 *
 * Colour and opacity come from ParaView's transfer functions: LookupTable
 * (a vtkColorTransferFunction, e.g. PVLookupTable), ScalarOpacityFunction and
 * ScalarOpacityUnitDistance fill the volume's vtkVolumeProperty; ColorArrayName
 * (SetInputArrayToProcess) selects the mapper's scalars (point or cell data).
 * A colour array that no block has gives one error naming the array and the
 * arrays there are; no colour array (solid colour) draws nothing, with one
 * warning.
 *
 * Sampling: ImageSampleDistance (1..32, default 1) applies to still renders;
 * InteractiveImageSampleDistance (1..32, default 4) to interactive ones, i.e.
 * renders where the view requests LOD (vtkPVRenderView::USE_LOD() in
 * REQUEST_RENDER, the LOD threshold being met) or whose render window asks for
 * an interactive update rate (vtkPVRenderView::InteractiveRender() sets 5 Hz,
 * StillRender() 0.002 Hz). The larger of the two distances is used while
 * interacting, so 1 disables the coarser interactive images. With
 * InteractivePreviewDepth >= 0 and a k-d tree in use, interactive renders
 * draw the tree's preview at ImageSampleDistance instead.
 *
 * k-d tree and restrict box (thesis 3.4, 3.1.5): with UseRestrictBox on,
 * only the parts of rays inside the axis-aligned box [RestrictBoxPosition,
 * RestrictBoxPosition + RestrictBoxScale] (per axis the smaller to the
 * larger end, so negative scales work) are composited (the mapper's
 * cropping, VTK_CROP_SUBVOLUME). PreviewDepth >= 0 draws the k-d tree's
 * approximation (the fast preview of 3.4.3) instead of the cells, and
 * InteractivePreviewDepth >= 0 draws it at that depth during interactive
 * renders instead of the coarser InteractiveImageSampleDistance. Culling
 * (subtrees outside the restrict box or the view are skipped) and the
 * preview need the tree that vtkScanlineKdTreeFilter ("Scan-line K-d Tree")
 * attaches, directly upstream; without one the exact image is drawn
 * (PreviewDepth with a warning from the mapper) and interactive renders use
 * InteractiveImageSampleDistance. UseKdTree 0 ignores an attached tree.
 *
 * Depth peeling: with DepthPeelingForVolumes on (ParaView's default),
 * VTK renders volumes inside the dual depth peeling passes, calling the
 * mapper once per peel; this mapper composites its full image each call. So,
 * while this representation is visible in a view, the view's renderer has
 * UseDepthPeelingForVolumes switched off for the duration of each of its
 * renders (StartEvent) and switched back right after (EndEvent): the view's
 * own setting is never lost, and other frames are untouched.
 *
 * The vtkVolume's position, orientation and scale are not exposed: the
 * mapper draws in world coordinates and ignores the prop matrix.
 */
#ifndef vtkScanlineVolumeRepresentation_h
#define vtkScanlineVolumeRepresentation_h

#include "ScanlineVolumeRepresentationModule.h" // For export macro
#include "vtkNew.h"                             // For vtkNew
#include "vtkPVDataRepresentation.h"
#include "vtkSmartPointer.h" // For vtkSmartPointer
#include "vtkWeakPointer.h"  // For vtkWeakPointer

#include <string> // For std::string

class vtkColorTransferFunction;
class vtkPiecewiseFunction;
class vtkRenderer;
class vtkScalarsToColors;
class vtkScanlineVolumeMapper;
class vtkVolume;
class vtkVolumeProperty;

class SCANLINEVOLUMEREPRESENTATION_EXPORT vtkScanlineVolumeRepresentation
  : public vtkPVDataRepresentation
{
public:
  static vtkScanlineVolumeRepresentation* New();
  vtkTypeMacro(vtkScanlineVolumeRepresentation, vtkPVDataRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  int ProcessViewRequest(vtkInformationRequestKey* request_type, vtkInformation* inInfo,
    vtkInformation* outInfo) override;

  void SetVisibility(bool val) override;

  ///@{
  /**
   * Lighting, shared with ParaView's Surface (multiblock input) or Volume
   * representation under the same names. Shade (0/1, default 0) turns on
   * the volume's gradient shading (vtkVolumeProperty::SetShade). Ambient,
   * Diffuse, Specular and SpecularPower go to the volume's property (for
   * Shade) and to the mapper's SurfaceProperty (embedded surfaces: polydata
   * blocks); SpecularColor, DiffuseColor (the colour of surfaces without
   * colour scalars) and Opacity to the SurfaceProperty only. Non-finite
   * values are refused with an error; the mapper clamps the rest as VTK's
   * vtkProperty does.
   */
  void SetShade(int shade);
  void SetAmbient(double v);
  void SetDiffuse(double v);
  void SetSpecular(double v);
  void SetSpecularPower(double v);
  void SetSpecularColor(double r, double g, double b);
  void SetDiffuseColor(double r, double g, double b);
  void SetOpacity(double v);
  ///@}

  ///@{
  /**
   * The volume's placement, shared with ParaView's Surface or Volume
   * representation under the same names (the Display panel's Translation,
   * Scale, Orientation, Origin and User Transform): forwarded to the
   * vtkVolume as vtkProp3D's position, scale, orientation (degrees), origin
   * and user matrix (16 values, row-major). Defaults: the identity. The
   * mapper builds its points through the resulting matrix (any invertible
   * affine map; others are an error), and the view's bounds follow it.
   */
  void SetPosition(double x, double y, double z);
  void SetScale(double x, double y, double z);
  void SetOrientation(double x, double y, double z);
  void SetOrigin(double x, double y, double z);
  void SetUserTransform(const double matrix[16]);
  ///@}

  ///@{
  /**
   * Transfer functions, forwarded to the volume's vtkVolumeProperty.
   * SetLookupTable accepts any vtkColorTransferFunction (ParaView's
   * PVLookupTable); nullptr (solid colouring) leaves VTK's default.
   */
  void SetLookupTable(vtkScalarsToColors* lut);
  void SetScalarOpacity(vtkPiecewiseFunction* pwf);
  void SetScalarOpacityUnitDistance(double val);
  double GetScalarOpacityUnitDistance();
  ///@}

  ///@{
  /**
   * Mapper settings (see vtkScanlineVolumeMapper): OverlapPolicy 0..2
   * (Average, Priority, Sum; default 0), PriorityRule 0..1 (FinestCell,
   * BlockOrder; default 0), EarlyTerminationOpacity 0..1 (default 0.99),
   * NumberOfThreads 0..1024 (0 = all, default 0).
   * Out-of-range values are clamped, NaN is refused with an error.
   */
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  vtkSetClampMacro(OverlapPolicy, int, 0, 2);
  vtkGetMacro(OverlapPolicy, int);
  vtkSetClampMacro(PriorityRule, int, 0, 1);
  vtkGetMacro(PriorityRule, int);
  void SetEarlyTerminationOpacity(double val);
  vtkGetMacro(EarlyTerminationOpacity, double);
  ///@}

  ///@{
  /**
   * Integration (see vtkScanlineVolumeMapper): IntegrationMethod 0..2
   * (Homogeneous, Pre-integrated, Subdivided; default 1), Subdivisions
   * 1..1024 (default 8), PreIntegrationTableSize 16..1024 (default 256).
   * Out-of-range values are clamped.
   */
  vtkSetClampMacro(IntegrationMethod, int, 0, 2);
  vtkGetMacro(IntegrationMethod, int);
  vtkSetClampMacro(Subdivisions, int, 1, 1024);
  vtkGetMacro(Subdivisions, int);
  vtkSetClampMacro(PreIntegrationTableSize, int, 16, 1024);
  vtkGetMacro(PreIntegrationTableSize, int);
  ///@}

  ///@{
  /**
   * How samples along a ray combine (vtkVolumeMapper's blend modes):
   * 0 Composite (default), 1 Maximum intensity, 2 Minimum intensity,
   * 3 Average intensity, 4 Additive; clamped to 0..4.
   */
  vtkSetClampMacro(BlendMode, int, 0, 4);
  vtkGetMacro(BlendMode, int);
  ///@}

  ///@{
  /**
   * Triangles per quadrilateral face (see vtkScanlineVolumeMapper): 2
   * (default) or 4; below 3 means 2, above means 4.
   */
  void SetQuadSplit(int n)
  {
    const int v = n < 3 ? 2 : 4;
    if (v != this->QuadSplit)
    {
      this->QuadSplit = v;
      this->Modified();
    }
  }
  vtkGetMacro(QuadSplit, int);
  ///@}

  ///@{
  /**
   * Image sample distance of still renders (default 1) and interactive
   * renders (default 4), each clamped to 1..32; NaN is refused with an error.
   * Interactive renders use max(ImageSampleDistance,
   * InteractiveImageSampleDistance).
   */
  void SetImageSampleDistance(double val);
  vtkGetMacro(ImageSampleDistance, double);
  void SetInteractiveImageSampleDistance(double val);
  vtkGetMacro(InteractiveImageSampleDistance, double);
  ///@}

  ///@{
  /**
   * Restrict box (thesis 3.1.5): with UseRestrictBox on (default off), only
   * the box [RestrictBoxPosition, RestrictBoxPosition + RestrictBoxScale]
   * (data coordinates; per axis from the smaller to the larger end, so a
   * negative scale extends below the position) is rendered.
   * RestrictBoxPosition defaults to (0, 0, 0), RestrictBoxScale to (1, 1, 1):
   * ParaView's box widget places the unit box by position and scale.
   * Components are clamped to -1e30..1e30; a NaN component is refused with
   * an error (all three kept).
   */
  vtkSetClampMacro(UseRestrictBox, int, 0, 1);
  vtkGetMacro(UseRestrictBox, int);
  vtkBooleanMacro(UseRestrictBox, int);
  void SetRestrictBoxPosition(double x, double y, double z);
  void SetRestrictBoxPosition(const double val[3]);
  vtkGetVector3Macro(RestrictBoxPosition, double);
  void SetRestrictBoxScale(double x, double y, double z);
  void SetRestrictBoxScale(const double val[3]);
  vtkGetVector3Macro(RestrictBoxScale, double);
  ///@}

  ///@{
  /**
   * k-d tree settings (see vtkScanlineVolumeMapper; the tree comes from
   * vtkScanlineKdTreeFilter upstream). UseKdTree 0..1 (default 1): use an
   * attached tree for culling and previews. PreviewDepth -1..64 (default
   * -1, exact): draw the tree's approximation at this depth in still renders.
   * PreviewTolerance (default 0, range 0..1e30; NaN refused with an error): a
   * node whose error term is at most this is drawn whole. InteractivePreviewDepth
   * -1..64 (default -1): when >= 0 and a tree is in use, interactive renders
   * draw the preview at this depth at ImageSampleDistance instead of using
   * InteractiveImageSampleDistance. Integers outside their range are clamped.
   */
  vtkSetClampMacro(UseKdTree, int, 0, 1);
  vtkGetMacro(UseKdTree, int);
  vtkBooleanMacro(UseKdTree, int);
  vtkSetClampMacro(PreviewDepth, int, -1, 64);
  vtkGetMacro(PreviewDepth, int);
  void SetPreviewTolerance(double val);
  vtkGetMacro(PreviewTolerance, double);
  vtkSetClampMacro(InteractivePreviewDepth, int, -1, 64);
  vtkGetMacro(InteractivePreviewDepth, int);
  ///@}

  ///@{
  /**
   * What the last REQUEST_RENDER on this process chose: the image sample
   * distance given to the mapper, whether it was an interactive render, and
   * the preview depth given to the mapper (-1: exact). 0 (-1 for the depth)
   * before the first render.
   */
  vtkGetMacro(LastRenderImageSampleDistance, double);
  vtkGetMacro(LastRenderInteractive, int);
  vtkGetMacro(LastRenderPreviewDepth, int);
  ///@}

  ///@{
  /**
   * k-d tree statistics of the mapper's last render on this process:
   * triangles culled by the tree, boxes drawn by a preview (0 for an exact
   * render), the preview's error term, and 1 if a k-d tree was in use.
   */
  vtkIdType GetLastRenderCulledTriangleCount();
  vtkIdType GetLastRenderPreviewBoxCount();
  double GetLastRenderPreviewError();
  int GetLastRenderKdTreeInUse();
  ///@}

  ///@{
  /**
   * The mapper's last render on this process: the processes it ran on (1 in
   * serial), the grids this process held, the whole image's fragments, and
   * in parallel the bytes of triangles sent to and received from the other
   * processes and the seconds spent preparing, exchanging and gathering
   * (see vtkScanlineVolumeMapper::SetController), and 1 when no triangles
   * had to be exchanged (GetLastTrianglesReused); the scan seconds.
   */
  vtkIdType GetLastRenderProcesses();
  vtkIdType GetLastRenderNumberOfGrids();
  vtkIdType GetLastRenderFragmentCount();
  vtkIdType GetLastRenderBytesSent();
  vtkIdType GetLastRenderBytesReceived();
  double GetLastRenderDistributeTime();
  double GetLastRenderExchangeTime();
  double GetLastRenderGatherTime();
  double GetLastRenderScanTime();
  vtkIdType GetLastRenderTrianglesReused();
  /// Parallel: all processes' bytes sent; the slowest process's phases.
  vtkIdType GetLastRenderBytesTotal();
  double GetLastRenderMaxDistributeTime();
  double GetLastRenderMaxExchangeTime();
  double GetLastRenderMaxScanTime();
  ///@}

  /**
   * 1 if this representation switched the renderer's depth peeling for
   * volumes off for the last render of its view on this process (it was on
   * and this representation visible), else 0.
   */
  vtkGetMacro(LastRenderSuspendedDepthPeelingForVolumes, int);

  /**
   * The mapper (for tests and statistics).
   */
  vtkScanlineVolumeMapper* GetMapper();

protected:
  vtkScanlineVolumeRepresentation();
  ~vtkScanlineVolumeRepresentation() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  bool AddToView(vtkView* view) override;
  bool RemoveFromView(vtkView* view) override;

  /**
   * Pushes the array selection, the transfer-function settings and the
   * sample distance for this render to the mapper. Returns false when there
   * is nothing to draw (no colour array, or none the data has).
   */
  bool UpdateMapperParameters(vtkInformation* inInfo, vtkDataObject* delivered);

  int OverlapPolicy = 0;
  int PriorityRule = 0;
  double EarlyTerminationOpacity = 0.99;
  int NumberOfThreads = 0;
  int IntegrationMethod = 1; // PRE_INTEGRATED, the mapper's default
  int BlendMode = 0;         // vtkVolumeMapper::COMPOSITE_BLEND
  int Subdivisions = 8;
  int PreIntegrationTableSize = 256;
  int QuadSplit = 2;
  double ImageSampleDistance = 1.0;
  double InteractiveImageSampleDistance = 4.0;
  int UseRestrictBox = 0;
  double RestrictBoxPosition[3] = { 0.0, 0.0, 0.0 };
  double RestrictBoxScale[3] = { 1.0, 1.0, 1.0 };
  int UseKdTree = 1;
  int PreviewDepth = -1;
  double PreviewTolerance = 0.0;
  int InteractivePreviewDepth = -1;
  double LastRenderImageSampleDistance = 0.0;
  int LastRenderInteractive = 0;
  int LastRenderPreviewDepth = -1;
  int LastRenderSuspendedDepthPeelingForVolumes = 0;

  vtkNew<vtkScanlineVolumeMapper> Mapper;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkVolumeProperty> Property;

  vtkSmartPointer<vtkDataObject> Cache;
  double DataBounds[6];
  vtkTypeUInt64 DataSize = 0; // KiB

private:
  vtkScanlineVolumeRepresentation(const vtkScanlineVolumeRepresentation&) = delete;
  void operator=(const vtkScanlineVolumeRepresentation&) = delete;

  /// Clamp `val` to [lo, hi] into `member`; NaN is refused with an error.
  void SetClamped(double& member, double val, double lo, double hi, const char* name);
  /// SetClamped for three components; a NaN among them refuses all three.
  void SetClamped3(double member[3], const double val[3], double lo, double hi, const char* name);

  // Depth peeling for volumes, switched off around each render of the
  // renderer this representation is visible in.
  void UpdateRendererObservers();
  void OnRendererStart();
  void OnRendererEnd();
  vtkWeakPointer<vtkRenderer> ObservedRenderer;
  unsigned long StartObserver = 0;
  unsigned long EndObserver = 0;
  bool RestoreDepthPeelingForVolumes = false;

  // One message per distinct problem, not one per frame.
  std::string LastArrayMessageKey;
};

#endif
