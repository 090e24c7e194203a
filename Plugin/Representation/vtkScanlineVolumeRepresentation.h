/**
 * @class   vtkScanlineVolumeRepresentation
 * @brief   ParaView's "Scan-line Volume" representation: vtkScanlineVolumeMapper
 *          on a plain vtkVolume, for multiblock, partitioned and single
 *          datasets whose blocks may intersect.
 *
 * A vtkPVDataRepresentation rather than a vtkVolumeRepresentation, because
 * ParaView's vtkPVLODVolume skips a volume mapper whose input is not a single
 * dataset with scalars. The volume renders where the data is (in
 * client-server mode on the server). Colour and opacity come from ParaView's
 * transfer functions; ColorArrayName selects the scalars. Interactive renders
 * use a coarser image sample distance, or the k-d tree's preview; the
 * restrict box is the mapper's cropping. While the representation is
 * visible, the view's depth peeling for volumes is suspended around each of
 * its renders, as the mapper composites its whole image in one pass.
 *
 * Every setting's default and range are in slv/Settings.h, which the
 * representation's XML is generated from too. The design is
 * docs/Representation.md.
 */
#ifndef vtkScanlineVolumeRepresentation_h
#define vtkScanlineVolumeRepresentation_h

#include "ScanlineVolumeRepresentationModule.h" // For export macro
#include "vtkNew.h"                             // For vtkNew
#include "vtkPVDataRepresentation.h"
#include "vtkSmartPointer.h" // For vtkSmartPointer
#include "vtkWeakPointer.h"  // For vtkWeakPointer

#include "slv/Settings.h" // For each setting's range and default

#include <string> // For std::string

class vtkColorTransferFunction;
class vtkCompositeDataDisplayAttributes;
class vtkImplicitFunction;
class vtkScanlineBlockSelection;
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
  vtkSetClampMacro(
    NumberOfThreads, int, slv::settings::numberOfThreads.lo, slv::settings::numberOfThreads.hi);
  vtkGetMacro(NumberOfThreads, int);
  vtkSetClampMacro(
    OverlapPolicy, int, slv::settings::overlapPolicy.lo, slv::settings::overlapPolicy.hi);
  vtkGetMacro(OverlapPolicy, int);
  vtkSetClampMacro(
    PriorityRule, int, slv::settings::priorityRule.lo, slv::settings::priorityRule.hi);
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
  vtkSetClampMacro(IntegrationMethod, int, slv::settings::integrationMethod.lo,
    slv::settings::integrationMethod.hi);
  vtkGetMacro(IntegrationMethod, int);
  vtkSetClampMacro(
    Subdivisions, int, slv::settings::subdivisions.lo, slv::settings::subdivisions.hi);
  vtkGetMacro(Subdivisions, int);
  vtkSetClampMacro(PreIntegrationTableSize, int, slv::settings::preIntegrationTableSize.lo,
    slv::settings::preIntegrationTableSize.hi);
  vtkGetMacro(PreIntegrationTableSize, int);
  ///@}

  ///@{
  /**
   * How samples along a ray combine (vtkVolumeMapper's blend modes):
   * 0 Composite (default), 1 Maximum intensity, 2 Minimum intensity,
   * 3 Average intensity, 4 Additive, 5 Isosurface, 6 Slice; clamped to
   * 0..6.
   */
  vtkSetClampMacro(BlendMode, int, slv::settings::blendMode.lo, slv::settings::blendMode.hi);
  vtkGetMacro(BlendMode, int);
  ///@}

  ///@{
  /**
   * The iso-values BlendMode Isosurface draws (the volume property's
   * IsoSurfaceValues; ParaView's IsosurfaceValues): none until set, as
   * ParaView's Volume. A value that is not finite is refused with an error.
   */
  void SetNumberOfIsosurfaces(int n);
  void SetIsosurfaceValue(int i, double value);
  ///@}

  /**
   * The plane BlendMode Slice samples (the volume property's SliceFunction;
   * ParaView's SliceFunction, a Plane). None until set: then Slice draws
   * nothing, with an error.
   */
  void SetSliceFunction(vtkImplicitFunction* function);

  ///@{
  /**
   * Gradient opacity (the volume property's GradientOpacity): with
   * UseGradientOpacity on (default off), each sample's opacity is scaled by
   * a piecewise-linear function of the field's gradient magnitude, given as
   * points (magnitude, factor) added in order of magnitude; none means 1
   * everywhere. Magnitudes are clamped to 0..1e30 and factors to 0..1; a
   * point that is not finite is refused with an error.
   */
  vtkSetClampMacro(UseGradientOpacity, int, slv::settings::useGradientOpacity.lo,
    slv::settings::useGradientOpacity.hi);
  vtkGetMacro(UseGradientOpacity, int);
  void AddGradientOpacityPoint(double magnitude, double factor);
  void RemoveAllGradientOpacityPoints();
  ///@}

  ///@{
  /**
   * Colour mapping, as ParaView's Volume has it under the same names (and
   * shared from it): MapScalars (default 1) and MultiComponentsMapping
   * (default 0) set the volume property's IndependentComponents, off when
   * MapScalars is off or MultiComponentsMapping on, so that 2- and
   * 4-component arrays are dependent components: colour by component 0
   * through the colour map, or directly as RGB, and opacity by the last
   * component (see vtkScanlineVolumeMapper). UseSeparateOpacityArray
   * (default 0) takes the opacity from OpacityArrayName (SelectOpacityArray,
   * ParaView's five-element array selection; it must be of the colour
   * array's association), component OpacityComponent (default 0; a
   * component at or beyond the array's count is its magnitude, as ParaView
   * lists Magnitude after the components), and the colour from the colour
   * array as the colour map shows it.
   */
  vtkSetClampMacro(MapScalars, int, slv::settings::mapScalars.lo, slv::settings::mapScalars.hi);
  vtkGetMacro(MapScalars, int);
  vtkSetClampMacro(MultiComponentsMapping, int, slv::settings::multiComponentsMapping.lo,
    slv::settings::multiComponentsMapping.hi);
  vtkGetMacro(MultiComponentsMapping, int);
  vtkSetClampMacro(UseSeparateOpacityArray, int, slv::settings::useSeparateOpacityArray.lo,
    slv::settings::useSeparateOpacityArray.hi);
  vtkGetMacro(UseSeparateOpacityArray, int);
  void SelectOpacityArray(int, int, int, int fieldAssociation, const char* name);
  void SelectOpacityArrayComponent(int component);
  ///@}

  ///@{
  /**
   * Triangles per quadrilateral face (see vtkScanlineVolumeMapper): 2
   * (default) or 4; below 3 means 2, above means 4.
   */
  void SetQuadSplit(int n)
  {
    const int v = slv::settings::snapQuadSplit(n);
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
  vtkSetClampMacro(
    UseRestrictBox, int, slv::settings::useRestrictBox.lo, slv::settings::useRestrictBox.hi);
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
   * ParaView Volume's cropping: with UseCropping on (default off), only the
   * box CroppingOrigin + DataBounds * CroppingScale per axis is rendered,
   * DataBounds being the bounds of all blocks (of every process in
   * parallel), as stock Volume's formula with its box widget. CroppingOrigin
   * defaults to (0, 0, 0) and CroppingScale to (1, 1, 1): the whole data.
   * Components are clamped to -1e30..1e30, NaN is refused with an error.
   * With the restrict box on too, their intersection is rendered.
   */
  vtkSetClampMacro(UseCropping, int, slv::settings::useCropping.lo, slv::settings::useCropping.hi);
  vtkGetMacro(UseCropping, int);
  void SetCroppingOrigin(const double val[3]);
  vtkGetVector3Macro(CroppingOrigin, double);
  void SetCroppingScale(const double val[3]);
  vtkGetVector3Macro(CroppingScale, double);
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
  vtkSetClampMacro(UseKdTree, int, slv::settings::useKdTree.lo, slv::settings::useKdTree.hi);
  vtkGetMacro(UseKdTree, int);
  vtkBooleanMacro(UseKdTree, int);
  vtkSetClampMacro(
    PreviewDepth, int, slv::settings::previewDepth.lo, slv::settings::previewDepth.hi);
  vtkGetMacro(PreviewDepth, int);
  void SetPreviewTolerance(double val);
  vtkGetMacro(PreviewTolerance, double);
  vtkSetClampMacro(InteractivePreviewDepth, int, slv::settings::interactivePreviewDepth.lo,
    slv::settings::interactivePreviewDepth.hi);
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

  ///@{
  /**
   * The Multiblock Inspector's block visibility, colour and opacity, shared
   * with ParaView's Surface representation under the same names
   * (BlockSelectors, BlockColors, BlockOpacities, Assembly). Hidden blocks
   * and blocks of opacity 0 are not drawn and take no part in overlaps;
   * colour and other opacities apply to embedded surface blocks (see
   * vtkScanlineBlockSelection). Default: every block shown, "Hierarchy".
   */
  void AddBlockSelector(const char* selector);
  void RemoveAllBlockSelectors();
  void SetBlockColor(const char* selector, double r, double g, double b);
  void RemoveAllBlockColors();
  void SetBlockOpacity(const char* selector, double opacity);
  void RemoveAllBlockOpacities();
  void SetActiveAssembly(const char* name);
  ///@}

  /**
   * 1 if this representation switched the renderer's depth peeling for
   * volumes off for the last render of its view on this process (it was on,
   * this representation visible and rendering in parallel, where the mapper
   * takes no part in depth peeling), else 0.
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
  /// The mapper's cropping box: the restrict box, ParaView's cropping of
  /// the data bounds (all processes', once the mapper has shared them), or
  /// both intersected.
  void UpdateCropping();

  int OverlapPolicy = slv::settings::overlapPolicy.byDefault;
  int PriorityRule = slv::settings::priorityRule.byDefault;
  double EarlyTerminationOpacity = slv::settings::earlyTerminationOpacity.byDefault;
  int NumberOfThreads = slv::settings::numberOfThreads.byDefault;
  int IntegrationMethod = slv::settings::integrationMethod.byDefault;
  int BlendMode = slv::settings::blendMode.byDefault;
  int Subdivisions = slv::settings::subdivisions.byDefault;
  int PreIntegrationTableSize = slv::settings::preIntegrationTableSize.byDefault;
  int QuadSplit = slv::settings::quadSplit.byDefault;
  double ImageSampleDistance = slv::settings::imageSampleDistance.byDefault;
  double InteractiveImageSampleDistance = slv::settings::interactiveImageSampleDistance.byDefault;
  int UseRestrictBox = slv::settings::useRestrictBox.byDefault;
  double RestrictBoxPosition[3] = { slv::settings::restrictBoxPosition.byDefault,
    slv::settings::restrictBoxPosition.byDefault, slv::settings::restrictBoxPosition.byDefault };
  double RestrictBoxScale[3] = { slv::settings::restrictBoxScale.byDefault,
    slv::settings::restrictBoxScale.byDefault, slv::settings::restrictBoxScale.byDefault };
  int UseCropping = slv::settings::useCropping.byDefault;
  int UseGradientOpacity = slv::settings::useGradientOpacity.byDefault;
  vtkNew<vtkPiecewiseFunction> GradientOpacity;
  int MapScalars = slv::settings::mapScalars.byDefault;
  int MultiComponentsMapping = slv::settings::multiComponentsMapping.byDefault;
  int UseSeparateOpacityArray = slv::settings::useSeparateOpacityArray.byDefault;
  std::string OpacityArrayName;
  int OpacityArrayAssociation = -1;
  int OpacityArrayComponent = slv::settings::opacityArrayComponent.byDefault;
  double CroppingOrigin[3] = { slv::settings::croppingOrigin.byDefault,
    slv::settings::croppingOrigin.byDefault, slv::settings::croppingOrigin.byDefault };
  double CroppingScale[3] = { slv::settings::croppingScale.byDefault,
    slv::settings::croppingScale.byDefault, slv::settings::croppingScale.byDefault };
  int UseKdTree = slv::settings::useKdTree.byDefault;
  int PreviewDepth = slv::settings::previewDepth.byDefault;
  double PreviewTolerance = slv::settings::previewTolerance.byDefault;
  int InteractivePreviewDepth = slv::settings::interactivePreviewDepth.byDefault;
  double LastRenderImageSampleDistance = 0.0;
  int LastRenderInteractive = 0;
  int LastRenderPreviewDepth = -1;
  int LastRenderSuspendedDepthPeelingForVolumes = 0;

  vtkNew<vtkScanlineVolumeMapper> Mapper;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkScanlineBlockSelection> Blocks;
  vtkNew<vtkCompositeDataDisplayAttributes> BlockAttributes;

  vtkSmartPointer<vtkDataObject> Cache;
  double DataBounds[6];
  vtkTypeUInt64 DataSize = 0; // KiB

private:
  vtkScanlineVolumeRepresentation(const vtkScanlineVolumeRepresentation&) = delete;
  void operator=(const vtkScanlineVolumeRepresentation&) = delete;

  /// `val` clamped to the setting's range into `member`; NaN is refused
  /// with an error naming the setting.
  void SetClamped(double& member, double val, const slv::Setting<double>& setting);
  /// SetClamped for three components; a NaN among them refuses all three.
  void SetClamped3(double member[3], const double val[3], const slv::Setting<double>& setting);

  // Depth peeling for volumes, switched off around each parallel render of
  // the renderer this representation is visible in.
  void UpdateRendererObservers();
  void OnRendererStart();
  void OnRendererEnd();
  vtkWeakPointer<vtkRenderer> ObservedRenderer;
  unsigned long StartObserver = 0;
  unsigned long EndObserver = 0;
  bool RestoreDepthPeelingForVolumes = false;

  // One message per distinct problem, not one per frame.
  std::string LastArrayMessageKey;
  /// Warns, once, when `data` volume-renders image data only, which
  /// ParaView's Volume draws faster.
  void TellWhereStockVolumeIsFaster(vtkDataObject* data);
  bool ToldImageData = false;
};

#endif
