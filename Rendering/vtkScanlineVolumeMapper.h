/**
 * @class   vtkScanlineVolumeMapper
 * @brief   CPU scan-line volume mapper for intersecting curvilinear and
 *          unstructured grids (Tarantino 1996, ch. 3).
 *
 * vtkScanlineVolumeMapper renders a vtkDataSet, a vtkMultiBlockDataSet or a
 * vtkPartitionedDataSetCollection whose blocks (vtkStructuredGrid,
 * vtkUnstructuredGrid, vtkImageData, vtkRectilinearGrid) may overlap, without
 * merging or subdividing cells. Cell faces become triangles that are scan
 * converted with Y-buckets, a per-scan-line active list and a per-pixel
 * active list kept in depth order by insertion sort; each ray tracks whether
 * it is inside or outside every grid and composites front to back with
 * exponential homogeneous integration.
 *
 * Where several grids cover a depth interval the value is combined by
 * OverlapPolicy. Opaque geometry rendered before the volume ends each ray at
 * its depth exactly. The camera's near clipping plane cuts the volume, as in
 * VTK's other volume mappers, and the camera may be inside one or several
 * grids: the cut cells are capped on the plane with their interpolated field.
 * The triangle data are rebuilt only when the input or the selected array
 * changes, never for a camera change.
 *
 * Blend modes (vtkVolumeMapper::SetBlendMode): COMPOSITE_BLEND (default),
 * MAXIMUM_INTENSITY_BLEND and MINIMUM_INTENSITY_BLEND (the extremum of every
 * covering grid's field, through the transfer function), and the grey
 * AVERAGE_INTENSITY_BLEND (honouring AverageIPScalarRange) and ADDITIVE_BLEND
 * (the integral of s * opacity(s) per scalar opacity unit distance); the
 * other modes are refused with an error. Clipping planes
 * (vtkAbstractMapper::AddClippingPlane, in world coordinates) keep the side
 * their normal points to; like the cropping box they cut each ray exactly,
 * partial intervals included. Each frame runs the kernel built for exactly
 * the effects its scene uses (GetLastKernel): a plain emission-absorption
 * scene of grids that cannot overlap checks nothing else per fragment, and
 * the depth buffer is read only when opaque props are in the renderer.
 *
 * The vtkVolume's matrix (position, orientation, scale, user matrix or
 * transform; ParaView's Translation, Scale and Orientation) places the data
 * in the world. Any invertible affine matrix works: the points are built in
 * world coordinates, so lengths along the rays, and with them opacities
 * per ScalarOpacityUnitDistance, gradients and cell sizes, are world
 * quantities, as for VTK's other volume mappers. A singular, projective or
 * non-finite matrix is an error and nothing is drawn. A new matrix rebuilds
 * the triangles (a camera change does not). Under a matrix that is not the
 * identity the cropping box stays in data coordinates (it becomes six world
 * planes) and an attached k-d tree is not used, with a warning.
 *
 * Scalars are chosen with the usual vtkAbstractVolumeMapper API
 * (SelectScalarArray, SetScalarMode); point and cell scalars both work.
 * Colours and opacities come from the vtkVolumeProperty of the vtkVolume
 * (component 0, scalar opacity unit distance honoured).
 *
 * Blanked points and cells are outside their grid: vtkGhostType HIDDEN
 * points and cells, and points of a PLOT3D "IBlank" array with values <= 0
 * (0 is a hole, negative a fringe point owned by another grid;
 * vtkMultiBlockPLOT3DReader itself hides only 0).
 *
 * Blocks with bad content are skipped or repaired with a warning naming the
 * block: empty blocks, missing or non-numeric arrays, NaN/Inf points or
 * scalars (the cells touching them are left out), degenerate cells and
 * unsupported cell types (polyhedra, quadratic cells).
 *
 * Restrict box (thesis 3.1.5): vtkVolumeMapper's cropping. With Cropping on
 * and CroppingRegionFlags VTK_CROP_SUBVOLUME (the only flags supported; others
 * are an error and nothing is drawn), only the parts of rays inside the box
 * CroppingRegionPlanes (xmin, xmax, ymin, ymax, zmin, zmax, data
 * coordinates) are composited, partial segments at its faces included.
 *
 * Embedded surfaces (thesis 3.1.7): vtkPolyData blocks of the input, and
 * the optional second input (SetSurfaceInputConnection: vtkPolyData or a
 * multiblock of them), are drawn inside the volume. Their points are lit
 * with the Phong model (SurfaceProperty's Ambient, Diffuse, Specular,
 * SpecularColor and SpecularPower) against the renderer's lights, once per
 * point and frame, and the colours are interpolated over the triangles like
 * the scalars (Gouraud). A point's colour is its unsigned char RGB(A)
 * scalars when the block has them and SurfaceScalarVisibility is on, else
 * SurfaceProperty's Color; SurfaceProperty's Opacity multiplies it.
 * CompositeDataDisplayAttributes, when set, override a block's colour,
 * opacity and visibility, as for vtkCompositePolyDataMapper2. Translucent
 * surfaces are composited in depth order among the volume segments, and an
 * opaque one ends the ray. A fully transparent or hidden surface changes
 * nothing. Surfaces are drawn under COMPOSITE_BLEND only (other blend modes
 * leave them out, with a warning).
 * k-d tree (thesis 3.4): when the input carries the tree that
 * vtkScanlineKdTreeFilter attaches, and UseKdTree is on, subtrees outside
 * the restrict box or the view are skipped before scan conversion (the
 * image does not change), and PreviewDepth >= 0 draws the tree's
 * approximation instead of the cells: the fast preview of 3.4.3. A tree
 * whose block signatures do not match the blocks rendered (other geometry,
 * or NaN/Inf in the chosen array blanking other cells) is ignored with a
 * warning.
 *
 * Parallel rendering (SetController): with a vtkMultiProcessController of
 * several processes (pvbatch's or pvserver's MPI controller), each process
 * holds some blocks and the image is rendered sort-first: the processes
 * split it into row bands, every process sends each band's owner the
 * screen-space triangles of its blocks that cover the band, and each owner
 * renders its rows from all of them. Overlapping blocks on different
 * processes are therefore rendered exactly, and the image is bitwise
 * identical to one process rendering all blocks. Process 0 gathers the rows
 * and draws the image; the others draw nothing. Every process must render
 * every frame (the steps are collective). Not applied in parallel: opaque
 * geometry ending the rays (they run to the end of the volume) and the k-d
 * tree previews (the exact image is drawn; a warning says so once).
 */
#ifndef vtkScanlineVolumeMapper_h
#define vtkScanlineVolumeMapper_h

#include "ScanlineVolumeRenderingModule.h" // For export macro
#include "vtkVolumeMapper.h"

#include <memory> // For std::unique_ptr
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
struct Light;
struct Shading;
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

  ///@{
  /**
   * How values combine where grids overlap. AVERAGE (default): mean of the
   * covering grids' own interpolated fields. PRIORITY: the covering grid with
   * the highest priority (see PriorityRule) wins. SUM: separate media whose
   * extinction and emission add. Range 0..2.
   */
  vtkSetClampMacro(OverlapPolicy, int, AVERAGE, SUM);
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
  vtkSetClampMacro(PriorityRule, int, FINEST_CELL, BLOCK_ORDER);
  vtkGetMacro(PriorityRule, int);
  ///@}

  ///@{
  /**
   * A ray stops compositing once its opacity reaches this value (early ray
   * termination). Default 0.99, range 0..1; 1 composites every segment.
   */
  vtkSetClampMacro(EarlyTerminationOpacity, double, 0.0, 1.0);
  vtkGetMacro(EarlyTerminationOpacity, double);
  ///@}

  ///@{
  /**
   * Render at 1/ImageSampleDistance of the viewport resolution in each
   * direction and upsample. Default 1, range 1..32.
   */
  vtkSetClampMacro(ImageSampleDistance, double, 1.0, 32.0);
  vtkGetMacro(ImageSampleDistance, double);
  ///@}

  ///@{
  /**
   * Threads that share the queue of scan-line bands (OpenMP). 0 (default)
   * uses all OpenMP offers; range 0..1024. Without OpenMP, 1. The image is
   * bitwise identical for any value.
   */
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /**
   * Size of the sampled transfer-function table. Default 4096, range 2..65536.
   */
  vtkSetClampMacro(TransferFunctionSamples, int, 2, 65536);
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
   * homogeneous sub-steps, for convergence studies. Range 0..2.
   * The default follows Testing/Benchmarks/AccuracyVsTime.md: over its 24
   * cases pre-integration cut the RMSE against the ground truth to 0.30 of
   * the homogeneous method's (0.16 with sharp transfer functions) for 1.85
   * times its frame time (geometric means).
   */
  vtkSetClampMacro(IntegrationMethod, int, HOMOGENEOUS, SUBDIVIDED);
  vtkGetMacro(IntegrationMethod, int);
  ///@}

  ///@{
  /**
   * Triangles per quadrilateral cell face: 2 (default; split on the
   * diagonal through its lowest-ID point, as the thesis) or 4 (around a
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
  vtkSetClampMacro(Subdivisions, int, 1, 1024);
  vtkGetMacro(Subdivisions, int);
  ///@}

  ///@{
  /**
   * Side of the pre-integration table (entries per axis). Default 256
   * (256 KiB, shared by all mappers using that size; largest lookup error
   * 4.7e-4 of the segment's emission), range 16..1024 (1024: 4 MiB, 5.9 s to build, measured here).
   * The table itself does not depend on the transfer function; the transfer function's breakpoints
   * are found again when it or the scalar range changes.
   */
  vtkSetClampMacro(PreIntegrationTableSize, int, 16, 1024);
  vtkGetMacro(PreIntegrationTableSize, int);
  ///@}

  ///@{
  /**
   * How many times the pre-integration table was (re)built, the seconds the
   * last build took, and its stated error (for tests and reports).
   */
  vtkGetMacro(PreIntegrationBuildCount, int);
  vtkGetMacro(LastPreIntegrationBuildTime, double);
  double GetPreIntegrationTableError() const;
  ///@}

  ///@{
  /**
   * Use the k-d tree attached to the input (vtkScanlineKdTreeFilter), if
   * any, for culling and previews. Default on.
   */
  vtkSetClampMacro(UseKdTree, int, 0, 1);
  vtkGetMacro(UseKdTree, int);
  vtkBooleanMacro(UseKdTree, int);
  ///@}

  ///@{
  /**
   * -1 (default): render the cells exactly. 0..64: draw the k-d tree's
   * approximation instead (thesis 3.4.3): the nodes at this depth (or
   * leaves above it) inside the restrict box, each a box with trilinear
   * corner values. Needs an attached tree that approximated the chosen
   * array; otherwise the exact image is drawn, with a warning.
   */
  vtkSetClampMacro(PreviewDepth, int, -1, 64);
  vtkGetMacro(PreviewDepth, int);
  ///@}

  ///@{
  /**
   * With PreviewDepth >= 0, a node whose error term (largest deviation of
   * the data from its approximation) is at most this is drawn whole rather
   * than refined. Default 0 (depth alone decides), range 0..1e30.
   */
  vtkSetClampMacro(PreviewTolerance, double, 0.0, 1e30);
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
  vtkSetClampMacro(SurfaceScalarVisibility, vtkTypeBool, 0, 1);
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
   * near clipping plane, inside/outside contradictions (0 on valid meshes), and the seconds
   * spent transforming vertices, building Y-buckets and scanning.
   */
  vtkGetMacro(LastTriangleCount, vtkTypeUInt64);
  vtkGetMacro(LastActiveTriangleCount, vtkTypeUInt64);
  vtkGetMacro(LastFragmentCount, vtkTypeUInt64);
  vtkGetMacro(LastNearClippedCount, vtkTypeUInt64);
  vtkGetMacro(LastStateErrors, vtkTypeUInt64);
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
   * 1 everywhere, costs nothing): per-point gradients are computed once per
   * dataset and array, the first time a frame needs them. How many times that happened, and the
   * seconds it took the last time.
   */
  vtkGetMacro(GradientBuildCount, int);
  vtkGetMacro(LastGradientTime, double);
  ///@}

  /// The per-pixel kernel of the last render ("minimal, perspective,
  /// pre-integrated", "generic", ...): only the effects the scene uses.
  const char* GetLastKernel() const { return this->LastKernel; }
  vtkGetMacro(LastTransformTime, double);
  vtkGetMacro(LastBucketTime, double);
  vtkGetMacro(LastScanTime, double);
  ///@}

  ///@{
  /**
   * For benchmarks of the parallel design (thesis 3.2): the seconds of the
   * last Y-bucket build that no thread shares, and each scan-line band's
   * seconds (one value per band of 8 lines, filled into `out`).
   */
  vtkGetMacro(LastBucketSerialTime, double);
  void GetLastBandTimes(vtkDoubleArray* out) const;
  ///@}

  ///@{
  /**
   * k-d tree statistics of the last render: triangles the traversal skipped,
   * the traversal's seconds, boxes drawn by a preview (0 for an exact
   * render), the preview's error (the largest error term of its boxes: how
   * far the data deviate from what is drawn; it never grows with depth),
   * and whether a tree was used at all.
   */
  vtkGetMacro(LastCulledTriangleCount, vtkTypeUInt64);
  vtkGetMacro(LastCullTime, double);
  vtkGetMacro(LastPreviewBoxCount, vtkTypeUInt64);
  vtkGetMacro(LastPreviewError, double);
  bool GetKdTreeInUse() const;
  ///@}

  ///@{
  /**
   * How many times the triangle data were built (for tests: a camera change
   * must not rebuild them), and the seconds the last build took (the blocks
   * adapted to the core and the attached k-d tree read; what a benchmark
   * counts as preprocessing, with LastPreIntegrationBuildTime).
   */
  vtkGetMacro(SceneBuildCount, int);
  vtkGetMacro(LastSceneBuildTime, double);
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
  vtkGetVector3Macro(LastMaxPhaseTimes, double);
  ///@}

  double* GetBounds() override;
  using vtkVolumeMapper::GetBounds;

  void ReleaseGraphicsResources(vtkWindow*) override;

protected:
  vtkScanlineVolumeMapper();
  ~vtkScanlineVolumeMapper() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;

  int OverlapPolicy = AVERAGE;
  int PriorityRule = FINEST_CELL;
  double EarlyTerminationOpacity = 0.99;
  double ImageSampleDistance = 1.0;
  int TransferFunctionSamples = 4096;
  int NumberOfThreads = 0;
  int UseKdTree = 1;
  int IntegrationMethod = PRE_INTEGRATED;
  int Subdivisions = 8;
  int QuadSplit = 2;
  int PreIntegrationTableSize = 256;
  int PreIntegrationBuildCount = 0;
  double LastPreIntegrationBuildTime = 0;
  int PreviewDepth = -1;
  double PreviewTolerance = 0.0;

  vtkTypeUInt64 LastTriangleCount = 0;
  vtkTypeUInt64 LastActiveTriangleCount = 0;
  vtkTypeUInt64 LastFragmentCount = 0;
  vtkTypeUInt64 LastNearClippedCount = 0;
  vtkTypeUInt64 LastStateErrors = 0;
  const char* LastKernel = "";
  vtkTypeBool ForceGenericKernel = 0;
  int GradientBuildCount = 0;
  double LastGradientTime = 0;
  double LastTransformTime = 0;
  double LastBucketTime = 0;
  double LastScanTime = 0;
  double LastBucketSerialTime = 0;
  vtkTypeUInt64 LastCulledTriangleCount = 0;
  double LastCullTime = 0;
  vtkTypeUInt64 LastPreviewBoxCount = 0;
  double LastPreviewError = 0;
  int SceneBuildCount = 0;
  double LastSceneBuildTime = 0;
  vtkTypeBool SurfaceScalarVisibility = 1;
  double LastMaxPhaseTimes[3] = { 0, 0, 0 };

private:
  vtkScanlineVolumeMapper(const vtkScanlineVolumeMapper&) = delete;
  void operator=(const vtkScanlineVolumeMapper&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Impl;

  bool RenderCore(vtkRenderer* ren, vtkVolume* vol, double viewportW, double viewportH, int imageW,
    int imageH, const double* depthLimit);
  bool UpdateScene();
  /// A controller of more than one process is set.
  bool IsParallel();
  /// GetBounds' answer in parallel, from the last ShareGrids.
  void KeepGlobalBounds();
  void UpdateTree(vtkDataObject* input);
  /// Grid gradients, once per scene build (shading, gradient opacity).
  void UpdateGradients();
  /// The renderer's lights, as the core takes them.
  void SetUpLights(vtkRenderer* ren, std::vector<slv::Light>& lights);
  /// Each surface grid's material for this frame; true when one can show.
  bool SetUpSurfaces();
};

#endif
