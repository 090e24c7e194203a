/**
 * @class   vtkScanlineVolumeMapper
 * @brief   CPU scan-line volume mapper for intersecting curvilinear and
 *          unstructured grids (Tarantino 1996, ch. 3).
 *
 * Renders a vtkDataSet, vtkMultiBlockDataSet or
 * vtkPartitionedDataSetCollection whose blocks (vtkStructuredGrid,
 * vtkUnstructuredGrid, vtkImageData, vtkRectilinearGrid) may overlap,
 * without merging or subdividing cells; vtkPolyData blocks and the optional
 * second input are surfaces embedded in the volume (thesis 3.1.7). Cell
 * faces become triangles in Y-buckets, with an active list per scan-line
 * and per pixel; each ray tracks every grid's inside/outside state and
 * composites front to back, integrating each interval by IntegrationMethod
 * (pre-integrated by default). Where grids overlap, OverlapPolicy combines
 * their values.
 *
 * It honours vtkVolumeMapper's blend modes (composite, maximum, minimum,
 * average intensity, additive, isosurface: the volume property's
 * IsoSurfaceValues, each surface of the colour and opacity the transfer
 * functions give its value, lit when Shade is on, front to back; slice: the
 * field where each ray meets the volume property's SliceFunction, a vtkPlane
 * in world coordinates, one sample of its colour and opacity), cropping (VTK_CROP_SUBVOLUME: the
 * restrict box, thesis 3.1.5), clipping planes, the vtkVolume's matrix, the volume property's
 * colour, scalar opacity (unit distance), shading and gradient opacity, opaque geometry drawn
 * before it, and the camera's near plane. With the renderer's UseDepthPeeling and
 * UseDepthPeelingForVolumes, translucent geometry and the volume mix in depth order: each frame
 * renders every ray's depth profile once (slv::DepthProfile, with the generic kernel) and VTK's
 * dual depth peeling composites it between the peeled surfaces' depths; under the blend modes
 * other than Composite a ray's colour sits where the ray meets the volume. A parallel frame
 * (SetController) draws no volume inside depth peeling, with a warning. Multi-component scalars
 * render component 0, their magnitude or a chosen component (VectorMode); with the volume
 * property's IndependentComponents off, 2- and 4-component arrays are dependent components as in
 * VTK's other volume mappers: opacity from the last component, colour from component 0 through the
 * colour function (2) or directly from components 0..2 as RGB (4; integer types on 0..255, floating
 * point on 0..1, clamped). Blanked points and cells (vtkGhostType HIDDEN, PLOT3D IBlank) are
 * outside their grid, and duplicate ghost cells (vtkGhostType DUPLICATECELL) are left out. An
 * attached k-d tree (vtkScanlineKdTreeFilter) culls and gives previews (thesis 3.4); SetController
 * renders one image sort-first over several processes. Bad blocks are skipped with a warning naming
 * the block; settings that cannot be rendered are an error and nothing is drawn.
 *
 * Each setting's default and range are in slv/Settings.h, the one table
 * every layer reads. The design, section by section of the thesis, is
 * docs/Mapper.md.
 */
#ifndef vtkScanlineVolumeMapper_h
#define vtkScanlineVolumeMapper_h

#include "ScanlineVolumeRenderingModule.h" // For export macro
#include "vtkVolumeMapper.h"

#include "slv/Settings.h" // For each setting's range and default

#include <memory> // For std::unique_ptr
#include <string> // For std::string
#include <vector> // For std::vector

class vtkAlgorithmOutput;
class vtkCompositeDataDisplayAttributes;
class vtkDataObject;
class vtkDoubleArray;
class vtkImageData;
class vtkMultiProcessController;
class vtkProperty;
class vtkRenderer;
class vtkVolume;
class vtkVolumeProperty;
class vtkWindow;

namespace slv
{
class KdApproximation;
}

class SCANLINEVOLUMERENDERING_EXPORT vtkScanlineVolumeMapper : public vtkVolumeMapper
{
public:
  static vtkScanlineVolumeMapper* New();
  vtkTypeMacro(vtkScanlineVolumeMapper, vtkVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum OverlapPolicies
  {
    AVERAGE = 0,
    PRIORITY = 1,
    SUM = 2
  };
  enum PriorityRules
  {
    FINEST_CELL = 0,
    BLOCK_ORDER = 1
  };
  enum IntegrationMethods
  {
    HOMOGENEOUS = 0,
    PRE_INTEGRATED = 1,
    SUBDIVIDED = 2
  };
  enum VectorModeType
  {
    DISABLED = -1,
    MAGNITUDE = 0,
    COMPONENT = 1
  };

  ///@{
  /**
   * How values combine where grids overlap. AVERAGE (default): mean of the
   * covering grids' own interpolated fields. PRIORITY: the covering grid with
   * the highest priority (see PriorityRule) wins. SUM: separate media whose
   * extinction and emission add. Range 0..2.
   */
  vtkSetClampMacro(
    OverlapPolicy, int, slv::settings::overlapPolicy.lo, slv::settings::overlapPolicy.hi);
  vtkGetMacro(OverlapPolicy, int);
  void SetOverlapPolicyToAverage() { this->SetOverlapPolicy(AVERAGE); }
  void SetOverlapPolicyToPriority() { this->SetOverlapPolicy(PRIORITY); }
  void SetOverlapPolicyToSum() { this->SetOverlapPolicy(SUM); }
  ///@}

  ///@{
  /**
   * Priority under OverlapPolicy PRIORITY. FINEST_CELL (default): the grid
   * whose local cell is smallest wins. BLOCK_ORDER: the first block wins.
   * Range 0..1.
   */
  vtkSetClampMacro(
    PriorityRule, int, slv::settings::priorityRule.lo, slv::settings::priorityRule.hi);
  vtkGetMacro(PriorityRule, int);
  ///@}

  ///@{
  /**
   * A ray stops compositing once its opacity reaches this value (early ray
   * termination). Default 0.99, range 0..1; 1 composites every segment.
   */
  vtkSetClampMacro(EarlyTerminationOpacity, double, slv::settings::earlyTerminationOpacity.lo,
    slv::settings::earlyTerminationOpacity.hi);
  vtkGetMacro(EarlyTerminationOpacity, double);
  ///@}

  ///@{
  /**
   * What a multi-component scalar array renders, as vtkSmartVolumeMapper's
   * settings of the same names: DISABLED (-1, default) component 0,
   * MAGNITUDE (0) the magnitude over all its components, COMPONENT (1)
   * component VectorComponent. Range -1..1. One-component arrays render as
   * they are in every mode. The transfer functions apply to the rendered
   * value, so their range should be its range (ParaView's colour map
   * rescales to it). ParaView's representation sets both from the colour
   * map each frame. Dependent components (IndependentComponents off, see
   * above) take precedence for 2- and 4-component arrays.
   */
  vtkSetClampMacro(VectorMode, int, slv::settings::vectorMode.lo, slv::settings::vectorMode.hi);
  vtkGetMacro(VectorMode, int);
  void SetVectorModeToDisabled() { this->SetVectorMode(DISABLED); }
  void SetVectorModeToMagnitude() { this->SetVectorMode(MAGNITUDE); }
  void SetVectorModeToComponent() { this->SetVectorMode(COMPONENT); }
  ///@}

  ///@{
  /**
   * The component rendered under VectorMode COMPONENT. Default 0, range
   * 0..1023; a block whose array has fewer components renders its last
   * one, with a warning naming the block.
   */
  vtkSetClampMacro(
    VectorComponent, int, slv::settings::vectorComponent.lo, slv::settings::vectorComponent.hi);
  vtkGetMacro(VectorComponent, int);
  ///@}

  ///@{
  /**
   * A separate opacity array (ParaView's Use Separate Opacity Array): when
   * one is named, the opacity, the gradients (shading, gradient opacity)
   * and the blend modes follow it, and the colour follows the scalars (their
   * VectorMode value) through the colour function. It is looked up with
   * the scalars' association (point or cell data); a block without it, or
   * with it of another length, is skipped with an error naming the block.
   * OpacityArrayComponent picks its component: default 0, range -1..1023,
   * -1 or a component at or beyond the array's count its magnitude. Default:
   * no opacity array (nullptr or ""). The k-d tree's preview is not drawn
   * with one (it approximates one field).
   */
  void SelectOpacityArray(const char* name);
  const char* GetOpacityArrayName() const { return this->OpacityArrayName.c_str(); }
  vtkSetClampMacro(OpacityArrayComponent, int, slv::settings::opacityArrayComponent.lo,
    slv::settings::opacityArrayComponent.hi);
  vtkGetMacro(OpacityArrayComponent, int);
  ///@}

  ///@{
  /**
   * Render at 1/ImageSampleDistance of the viewport resolution in each
   * direction and upsample. Default 1, range 1..32.
   */
  vtkSetClampMacro(ImageSampleDistance, double, slv::settings::imageSampleDistance.lo,
    slv::settings::imageSampleDistance.hi);
  vtkGetMacro(ImageSampleDistance, double);
  ///@}

  ///@{
  /**
   * Threads that share the queue of scan-line bands (OpenMP). 0 (default)
   * uses all OpenMP offers; range 0..1024. Without OpenMP, 1. The image is
   * bitwise identical for any value.
   */
  vtkSetClampMacro(
    NumberOfThreads, int, slv::settings::numberOfThreads.lo, slv::settings::numberOfThreads.hi);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /**
   * Size of the sampled transfer-function table. Default 4096, range 2..65536.
   */
  vtkSetClampMacro(TransferFunctionSamples, int, slv::settings::transferFunctionSamples.lo,
    slv::settings::transferFunctionSamples.hi);
  vtkGetMacro(TransferFunctionSamples, int);
  ///@}

  ///@{
  /**
   * How each depth interval between two crossings is integrated.
   * HOMOGENEOUS (0): the thesis's 3.1.6, the mean of the two end values
   * through the transfer function, integrated exponentially; the cheapest.
   * PRE_INTEGRATED (1, default): exact for the scalar varying linearly along
   * the interval and the sampled transfer function (piecewise linear), up
   * to the error of a PreIntegrationTableSize^2 table; under OverlapPolicy
   * SUM it falls back to SUBDIVIDED. SUBDIVIDED (2): Subdivisions
   * homogeneous sub-steps, for convergence studies. Range 0..2. The
   * accuracy-vs-time report in Testing/Benchmarks measures what each costs
   * and gains against the ground truth, which is why the default is
   * pre-integration.
   */
  vtkSetClampMacro(IntegrationMethod, int, slv::settings::integrationMethod.lo,
    slv::settings::integrationMethod.hi);
  vtkGetMacro(IntegrationMethod, int);
  ///@}

  ///@{
  /**
   * Triangles per quadrilateral cell face: 2 (default; split on the
   * shorter diagonal, chosen from the corners' coordinates so that the two
   * copies of a face a grid meets twice, such as a C-grid's cut, split
   * alike) or 4 (around a
   * centre point carrying the mean of the corners, so the image no longer
   * depends on the diagonal: thesis Figure 4.10). Other values: below 3
   * means 2, above means 4. A k-d tree built with the other split is not
   * used (its signatures differ).
   */
  void SetQuadSplit(int n);
  vtkGetMacro(QuadSplit, int);
  ///@}

  ///@{
  /**
   * Sub-steps per interval under SUBDIVIDED. Default 8, range 1..1024.
   */
  vtkSetClampMacro(
    Subdivisions, int, slv::settings::subdivisions.lo, slv::settings::subdivisions.hi);
  vtkGetMacro(Subdivisions, int);
  ///@}

  ///@{
  /**
   * Side of the pre-integration table (entries per axis). Default 256
   * (256 KiB; largest lookup error 4.7e-4 of the segment's emission),
   * range 16..1024 (1024: 4 MiB, and a build of seconds:
   * GetLastPreIntegrationBuildTime). It is built again when the sampled
   * transfer function or the size changes.
   */
  vtkSetClampMacro(PreIntegrationTableSize, int, slv::settings::preIntegrationTableSize.lo,
    slv::settings::preIntegrationTableSize.hi);
  vtkGetMacro(PreIntegrationTableSize, int);
  ///@}

  ///@{
  /**
   * How many times the pre-integration table was (re)built, the seconds the
   * last build took, and its stated error (for tests and reports).
   */
  int GetPreIntegrationBuildCount() const;
  double GetLastPreIntegrationBuildTime() const;
  double GetPreIntegrationTableError() const;
  ///@}

  ///@{
  /**
   * Use the k-d tree attached to the input (vtkScanlineKdTreeFilter), if
   * any, for culling and previews. Default on.
   */
  vtkSetClampMacro(UseKdTree, int, slv::settings::useKdTree.lo, slv::settings::useKdTree.hi);
  vtkGetMacro(UseKdTree, int);
  vtkBooleanMacro(UseKdTree, int);
  ///@}

  ///@{
  /**
   * Exact empty-space skipping (slv::EmptySpace): under COMPOSITE_BLEND,
   * leave out the faces between cells where the scalar opacity is zero over
   * the cell's whole range and no other block reaches. The image is the
   * same bit for bit; a transfer function that shows a feature then costs
   * in proportion to the cells it shows. The cells are classified once per
   * dataset and transfer function. 0 or 1, default 1 (on); off only for
   * benchmarks and tests. Parallel (sort-first) frames do not skip yet.
   */
  vtkSetClampMacro(EmptySpaceSkipping, int, slv::settings::emptySpaceSkipping.lo,
    slv::settings::emptySpaceSkipping.hi);
  vtkGetMacro(EmptySpaceSkipping, int);
  vtkBooleanMacro(EmptySpaceSkipping, int);
  ///@}

  ///@{
  /**
   * Empty-space statistics: the triangles the last frame left out, the
   * cells found empty and the volume cells classified by the last
   * classification, how many classifications there were (a camera change
   * makes none) and the seconds the last one took.
   */
  vtkTypeUInt64 GetLastEmptySpaceTriangleCount() const;
  vtkTypeUInt64 GetEmptyCellCount() const;
  vtkTypeUInt64 GetTransparentCellCount() const; ///< empty or not alone (slv::EmptySpace)
  vtkTypeUInt64 GetClassifiedCellCount() const;
  int GetEmptySpaceBuildCount() const;
  double GetLastEmptySpaceBuildTime() const;
  ///@}

  ///@{
  /**
   * -1 (default): render the cells exactly. 0..64: draw the k-d tree's
   * approximation instead (thesis 3.4.3): the nodes at this depth (or
   * leaves above it) inside the restrict box, each a box with trilinear
   * corner values. Needs an attached tree that approximated the chosen
   * array; otherwise the exact image is drawn, with a warning.
   */
  vtkSetClampMacro(
    PreviewDepth, int, slv::settings::previewDepth.lo, slv::settings::previewDepth.hi);
  vtkGetMacro(PreviewDepth, int);
  ///@}

  ///@{
  /**
   * With PreviewDepth >= 0, a node whose error term (largest deviation of
   * the data from its approximation) is at most this is drawn whole rather
   * than refined. Default 0 (depth alone decides), range 0..1e30.
   */
  vtkSetClampMacro(PreviewTolerance, double, slv::settings::previewTolerance.lo,
    slv::settings::previewTolerance.hi);
  vtkGetMacro(PreviewTolerance, double);
  ///@}

  ///@{
  /**
   * The second input, port 1 (optional): surfaces to embed in the volume,
   * a vtkPolyData or a vtkMultiBlockDataSet / vtkPartitionedDataSetCollection
   * of them. vtkPolyData blocks of the first input are surfaces too.
   */
  void SetSurfaceInputConnection(vtkAlgorithmOutput* output);
  void SetSurfaceInputData(vtkDataObject* surfaces);
  ///@}

  ///@{
  /**
   * How embedded surfaces reflect light: DiffuseColor (where a block has no
   * colour scalars; it serves the ambient term too, AmbientColor is not
   * used), Opacity, Ambient, Diffuse, Specular, SpecularColor and
   * SpecularPower, with vtkProperty's defaults (white, opacity 1, ambient 0,
   * diffuse 1, specular 0). Never null: GetSurfaceProperty creates one.
   */
  void SetSurfaceProperty(vtkProperty* property);
  vtkProperty* GetSurfaceProperty();
  ///@}

  ///@{
  /**
   * Per-block colour, opacity and visibility of surface blocks (keyed by
   * the block objects, as vtkCompositePolyDataMapper2 takes them). Default
   * null: every block as SurfaceProperty says.
   */
  void SetCompositeDataDisplayAttributes(vtkCompositeDataDisplayAttributes* attributes);
  vtkCompositeDataDisplayAttributes* GetCompositeDataDisplayAttributes();
  ///@}

  ///@{
  /**
   * Colour surface points by their unsigned char RGB or RGBA point scalars
   * when a block has them. Default on; off uses SurfaceProperty's Color.
   */
  vtkSetClampMacro(SurfaceScalarVisibility, vtkTypeBool, slv::settings::surfaceScalarVisibility.lo,
    slv::settings::surfaceScalarVisibility.hi);
  vtkGetMacro(SurfaceScalarVisibility, vtkTypeBool);
  vtkBooleanMacro(SurfaceScalarVisibility, vtkTypeBool);
  ///@}

  /**
   * How many of the grids of the last build are embedded surfaces.
   */
  int GetNumberOfSurfaces() const;

  /**
   * Render the volume into the renderer's viewport (called by vtkVolume).
   */
  void Render(vtkRenderer* ren, vtkVolume* vol) override;

  /**
   * Compute the volume image for the renderer's camera at width x height
   * pixels without drawing it and without opaque geometry. The result is
   * premultiplied RGBA float (4 components, point data "RGBA") in `out`.
   * Returns false (with an error) if nothing could be rendered.
   */
  bool RenderToImage(vtkRenderer* ren, vtkVolume* vol, int width, int height, vtkImageData* out);

  /**
   * The premultiplied RGBA float image of the last render, at render
   * resolution. Returns false if there was none.
   */
  bool GetLastImage(vtkImageData* out) const;

  ///@{
  /**
   * Statistics of the last render: triangle IDs, triangles that entered a
   * Y-bucket, fragments (pixel-face crossings), faces cut at the camera's
   * near clipping plane, inside/outside contradictions (0 on valid meshes),
   * the per-pixel kernel that ran ("minimal, perspective, pre-integrated",
   * "generic", ...: only the effects the scene uses), and the seconds spent
   * transforming vertices, building Y-buckets and scanning.
   */
  vtkTypeUInt64 GetLastTriangleCount() const;
  vtkTypeUInt64 GetLastActiveTriangleCount() const;
  vtkTypeUInt64 GetLastFragmentCount() const;
  vtkTypeUInt64 GetLastNearClippedCount() const;
  vtkTypeUInt64 GetLastStateErrors() const;
  const char* GetLastKernel() const;
  double GetLastTransformTime() const;
  double GetLastBucketTime() const;
  double GetLastScanTime() const;
  ///@}

  ///@{
  /**
   * Run the generic kernel, which checks every effect at run time, even
   * where a kernel specialised for the scene's effects applies. The image is
   * the same; only benchmarks and tests need this. Default off.
   */
  vtkSetMacro(ForceGenericKernel, vtkTypeBool);
  vtkGetMacro(ForceGenericKernel, vtkTypeBool);
  vtkBooleanMacro(ForceGenericKernel, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Volume shading (vtkVolumeProperty::SetShade, with its Ambient, Diffuse,
   * Specular and SpecularPower, against the renderer's lights) and gradient
   * opacity (its gradient opacity function, unless disabled; VTK's default,
   * 1 everywhere, costs nothing) need per-point gradients, computed once per
   * dataset and array, the first time a frame needs them. How many times
   * that happened, and the seconds it took the last time.
   */
  int GetGradientBuildCount() const;
  double GetLastGradientTime() const;
  ///@}

  ///@{
  /**
   * For benchmarks of the parallel design (thesis 3.2): the seconds of the
   * last Y-bucket build that no thread shares, and each scan-line band's
   * seconds (one value per band of 8 lines, filled into `out`).
   */
  double GetLastBucketSerialTime() const;
  void GetLastBandTimes(vtkDoubleArray* out) const;
  ///@}

  /**
   * Whether the last frame was aborted: between scan-line bands the mapper
   * invokes vtkCommand::VolumeMapperRenderProgressEvent (call data: a
   * double, the fraction of bands done) and asks the render window's
   * CheckAbortStatus(); when it says abort, the bands left are skipped and
   * nothing is drawn (no half image; GetLastImage has none). A parallel
   * frame reports and aborts nothing.
   */
  bool GetLastFrameAborted() const;

  ///@{
  /**
   * k-d tree statistics of the last render: triangles the traversal skipped,
   * the traversal's seconds, boxes drawn by a preview (0 for an exact
   * render), the preview's error (the largest error term of its boxes: how
   * far the data deviate from what is drawn; it never grows with depth),
   * and whether a tree was used at all.
   */
  vtkTypeUInt64 GetLastCulledTriangleCount() const;
  double GetLastCullTime() const;
  vtkTypeUInt64 GetLastPreviewBoxCount() const;
  double GetLastPreviewError() const;
  bool GetKdTreeInUse() const;
  ///@}

  ///@{
  /**
   * How many times the triangle data were built (for tests: a camera change
   * must not rebuild them), and the seconds the last build took (the blocks
   * adapted to the core and the attached k-d tree read; what a benchmark
   * counts as preprocessing, with LastPreIntegrationBuildTime).
   */
  int GetSceneBuildCount() const;
  double GetLastSceneBuildTime() const;
  ///@}

  /**
   * Number of grids (blocks) the last build produced (this process's own).
   */
  int GetNumberOfGrids() const;

  ///@{
  /**
   * The processes that render one image together (see the class
   * description). Default: none (nullptr), this process renders alone, as
   * with a controller of one process. All processes must have the same
   * settings, camera and transfer functions, and all must render each frame.
   */
  void SetController(vtkMultiProcessController* controller);
  vtkMultiProcessController* GetController();
  ///@}

  /**
   * A controller of more than one process is set. Parallel frames take no
   * part in depth peeling for volumes (see the class description).
   */
  bool IsParallel();

  /**
   * Parallel only (collective: every process calls it, before the frame):
   * shares the processes' grids, so that GetBounds returns the bounds of
   * all their blocks. In parallel GetBounds returns those from the last
   * frame or call, and uninitialized bounds before the first. A depth
   * compositor that crops each process's image to its props' bounds
   * (ParaView's IceT) needs them, as process 0 draws every block.
   * Does nothing in serial.
   */
  void SynchronizeParallelBounds();

  ///@{
  /**
   * The last parallel frame (zero in serial): the bytes of triangles this
   * process sent to the others and received from them, the seconds spent
   * preparing them (transform, culling, packing), exchanging them and
   * gathering the rows on process 0, and this process's rows [first, end).
   * The fragment and triangle counts (GetLastFragmentCount, ...) are then
   * the whole image's, summed over the processes.
   */
  vtkTypeInt64 GetLastBytesSent() const;
  vtkTypeInt64 GetLastBytesReceived() const;
  double GetLastDistributeTime() const;
  double GetLastExchangeTime() const;
  double GetLastGatherTime() const;
  void GetLastRows(int rows[2]) const;
  ///@}

  /**
   * Parallel: 1 when the last frame exchanged nothing, because nothing the
   * screen-space triangles depend on had changed on any process (camera,
   * viewport, data, array, culling, shading or surface lighting): e.g. a
   * transfer function edit. Each process then rendered its rows again from
   * the triangles it kept. 0 in serial.
   */
  vtkTypeBool GetLastTrianglesReused() const;

  ///@{
  /**
   * Parallel: the bytes all processes sent in the last frame, and the
   * largest seconds any process spent preparing its triangles, exchanging
   * them, and scanning its rows (Y-buckets, scan-lines, compositing). In
   * serial: 0 bytes, and the frame's transform and culling, 0, and its
   * Y-buckets and scan.
   */
  vtkTypeInt64 GetLastBytesTotal() const;
  const double* GetLastMaxPhaseTimes() const VTK_SIZEHINT(3);
  ///@}

  double* GetBounds() override;
  using vtkVolumeMapper::GetBounds;

  void ReleaseGraphicsResources(vtkWindow*) override;

protected:
  vtkScanlineVolumeMapper();
  ~vtkScanlineVolumeMapper() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;

  int OverlapPolicy = slv::settings::overlapPolicy.byDefault;
  int PriorityRule = slv::settings::priorityRule.byDefault;
  int VectorMode = slv::settings::vectorMode.byDefault;
  int VectorComponent = slv::settings::vectorComponent.byDefault;
  std::string OpacityArrayName;
  int OpacityArrayComponent = slv::settings::opacityArrayComponent.byDefault;
  double EarlyTerminationOpacity = slv::settings::earlyTerminationOpacity.byDefault;
  double ImageSampleDistance = slv::settings::imageSampleDistance.byDefault;
  int TransferFunctionSamples = slv::settings::transferFunctionSamples.byDefault;
  int NumberOfThreads = slv::settings::numberOfThreads.byDefault;
  int UseKdTree = slv::settings::useKdTree.byDefault;
  int EmptySpaceSkipping = slv::settings::emptySpaceSkipping.byDefault;
  int IntegrationMethod = slv::settings::integrationMethod.byDefault;
  int Subdivisions = slv::settings::subdivisions.byDefault;
  int QuadSplit = slv::settings::quadSplit.byDefault;
  int PreIntegrationTableSize = slv::settings::preIntegrationTableSize.byDefault;
  int PreviewDepth = slv::settings::previewDepth.byDefault;
  double PreviewTolerance = slv::settings::previewTolerance.byDefault;
  vtkTypeBool SurfaceScalarVisibility = slv::settings::surfaceScalarVisibility.byDefault;
  vtkTypeBool ForceGenericKernel = 0;

private:
  vtkScanlineVolumeMapper(const vtkScanlineVolumeMapper&) = delete;
  void operator=(const vtkScanlineVolumeMapper&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Impl;

  /// One frame: validate, update the scene, build the settings, dispatch
  /// (serial, preview or parallel) and keep the statistics.
  bool RenderCore(vtkRenderer* ren, vtkVolume* vol, double viewportW, double viewportH, int imageW,
    int imageH, const double* depthLimit, bool depthProfile = false);
  /// RenderCore's work, which may throw std::bad_alloc.
  bool RenderFrame(vtkRenderer* ren, vtkVolume* vol, double viewportW, double viewportH, int imageW,
    int imageH, const double* depthLimit, bool depthProfile = false);
  /// One draw inside VTK's dual depth peeling: the frame's first renders
  /// the depth profile, every one draws the pass's stage of it.
  void RenderPeelingStage(vtkRenderer* ren, vtkVolume* vol, bool firstOfFrame);
  bool UpdateScene();
  /// The k-d tree preview's approximation for this frame, or null (exact).
  const slv::KdApproximation* PreviewApproximation(bool parallel);
  /// GetBounds' answer in parallel, from the last ShareGrids.
  void KeepGlobalBounds();
};

#endif
