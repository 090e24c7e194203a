/**
 * @class   vtkScanlineSceneBuilder
 * @brief   Adapts VTK datasets to the scan-line core's grids (private to
 *          vtkScanlineVolumeMapper).
 *
 * Each leaf block (vtkStructuredGrid, vtkUnstructuredGrid, vtkImageData,
 * vtkRectilinearGrid) becomes one slv::Grid; its scalars are the selected
 * array's magnitude or chosen component (Selection::component), or, for
 * dependent components (Selection::dependentComponents), its last component
 * with a colour field of the others (slv::Grid::colourField).
 * Blanking: vtkGhostType HIDDEN points/cells, and a PLOT3D "IBlank" point
 * array where values <= 0 are blanked (0 = hole; negative = fringe point
 * owned by another grid), are outside the grid; so are DUPLICATECELL ghost
 * cells, which another block (on this or another process) owns, as VTK's
 * own mappers skip them. Skipping ghosts is silent, even of a whole block.
 * vtkPolyData blocks become embedded surfaces (slv::buildSurface; thesis
 * 3.1.7): their polygons and triangle strips, with unsigned char RGB(A)
 * point scalars as per-point colours and point normals when present;
 * vertices and lines are skipped with a warning.
 * Cells touching a NaN scalar become a second grid of the block
 * (slv::buildNanCells, after all the input's grids), which the colour
 * map's NaN colour and opacity colour; Inf and non-finite coordinates are
 * left out with a warning.
 * Problems are reported through the owner's vtkWarningMacro/vtkErrorMacro
 * naming the block.
 */
#ifndef vtkScanlineSceneBuilder_h
#define vtkScanlineSceneBuilder_h

#include "vtkObject.h"

#include "slv/Grid.h"

#include <cstdint>
#include <string>
#include <vector>

class vtkDataArray;
class vtkDataObject;
class vtkDataSet;
class vtkPolyData;

class vtkScanlineSceneBuilder : public vtkObject
{
public:
  static vtkScanlineSceneBuilder* New();
  vtkTypeMacro(vtkScanlineSceneBuilder, vtkObject);

  struct Selection
  {
    int scalarMode = 0; ///< VTK_SCALAR_MODE_*
    int arrayAccessMode = 0;
    int arrayId = -1;
    std::string arrayName;
    /// No scalars at all (zeros): the geometry and triangles the k-d tree
    /// indexes, the same as with any array free of NaN/Inf.
    bool geometryOnly = false;
    int quadSplit = 2; ///< triangles per quadrilateral face: 2 or 4
    /// What a multi-component array renders (the mapper's VectorMode and
    /// VectorComponent): -1 its magnitude, else this component.
    int component = 0;
    /// vtkVolumeProperty::IndependentComponents off: a 2-component array
    /// takes its opacity from component 1 and its colour from component 0
    /// through the colour function; a 4-component one its opacity from
    /// component 3 and its colour directly from components 0..2 (integer
    /// types scaled from 0..255, floating point taken in 0..1, both
    /// clamped), as VTK's volume mappers do. Other arrays render as with
    /// independent components, `component` above.
    bool dependentComponents = false;
    /// A separate opacity array of the scalars' association (empty: none)
    /// and its component (-1 or >= its count: the magnitude). With one, the
    /// grid's scalars are its values and the selected array's value is a
    /// colour field (slv::ColourSource::Component); dependentComponents
    /// does not apply.
    std::string opacityArrayName;
    int opacityComponent = 0;
    bool operator==(const Selection& o) const
    {
      return scalarMode == o.scalarMode && arrayAccessMode == o.arrayAccessMode &&
             arrayId == o.arrayId && arrayName == o.arrayName && geometryOnly == o.geometryOnly &&
             quadSplit == o.quadSplit && component == o.component &&
             dependentComponents == o.dependentComponents &&
             opacityArrayName == o.opacityArrayName && opacityComponent == o.opacityComponent;
    }
  };

  /// Rebuild the grids from `input`, then the surfaces of `surfaces` (the
  /// mapper's second input: vtkPolyData or a tree of them; may be null).
  /// Messages go to `owner` (the mapper). Returns the number of grids built.
  /// `modelToWorld`: the volume's matrix (16 values, row-major as
  /// vtkMatrix4x4::Element), an invertible affine transform the caller has
  /// checked; null = identity. Points, and surface normals, are built in
  /// world coordinates, so that lengths along rays, gradients and cell sizes
  /// are world quantities, as for VTK's other mappers.
  std::size_t Build(vtkDataObject* input, const Selection& sel, vtkObject* owner,
    vtkDataObject* surfaces = nullptr, const double* modelToWorld = nullptr);
  /// How many of the grids came from `input` (the first ones; a k-d tree on
  /// the input indexes exactly these).
  std::size_t GetNumberOfInputGrids() const { return this->InputGrids; }
  /// Frees every grid (after a frame ran out of memory); the next Build
  /// starts afresh.
  void Release();
  /// Parallel: a process's share of the data may be empty blocks, which
  /// are then skipped silently (default: with a warning each).
  void SetQuietEmptyBlocks(bool quiet) { this->QuietEmptyBlocks = quiet; }
  /// Whether the last Build had nothing to say: every block it met (none
  /// at all included) gave a grid, or was empty under QuietEmptyBlocks or
  /// all ghost or blanked cells, and so was skipped silently.
  bool GetAllBlocksQuiet() const { return this->Blocks == this->BlocksKept + this->QuietlySkipped; }
  /// The block each grid was built from (for per-block display attributes).
  const std::vector<vtkDataObject*>& GetSources() const { return this->Sources; }
  /// Each grid's place in the scene, the same on every process of a
  /// parallel run: input port << 32 | flat block index (0 for a dataset
  /// input). Grids in key order are the grids in build order.
  const std::vector<std::uint64_t>& GetKeys() const { return this->Keys; }

  const std::vector<slv::Grid>& GetGrids() const { return this->Grids; }
  /// For what the mapper adds to the built grids later (shading gradients).
  std::vector<slv::Grid>& GetGrids() { return this->Grids; }
  /// Bounds of the built grids' finite points, in world coordinates.
  const double* GetBounds() const { return this->Bounds; }
  /// The same points' bounds in the data's own coordinates (before the
  /// volume's matrix): what vtkVolumeMapper::GetBounds reports.
  const double* GetModelBounds() const { return this->ModelBounds; }
  /// The last Build's matrix (16 values, row-major), whether it is other
  /// than the identity, and its maps: a point, and a normal (by the inverse
  /// transpose, then to unit length).
  const double* GetMatrix() const { return this->Matrix; }
  bool GetTransformed() const { return this->Transformed; }
  slv::Vec3 ToWorld(const slv::Vec3& p) const;
  slv::Vec3 NormalToWorld(const slv::Vec3& n) const;
  /// The scalar array the first grid was built from (empty: none), and
  /// whether it is cell data.
  const std::string& GetArrayName() const { return this->ArrayName; }
  bool GetCellScalars() const { return this->CellScalars; }
  /// What the first grid's scalars are of that array: 0 its component 0
  /// (and any one-component array), -1 its magnitude, k > 0 component k.
  int GetArrayComponent() const { return this->ArrayComponent; }
  /// Does some grid colour by a field of its own (dependent components or
  /// a separate opacity array)?
  bool GetColourFields() const;
  /// The ghost bits of tuple i of a vtkGhostType array. VTK's are unsigned
  /// char; in a hand-made array of another type, a value outside 0..255 or
  /// not a number (which no cast may take) is no ghost type: it hides nothing.
  static unsigned char GhostBits(vtkDataArray* ghosts, vtkIdType i);
  /// False for a vtkRectilinearGrid whose coordinate arrays are missing or
  /// shorter than its dimensions: VTK would read its points past them.
  /// True for any other dataset.
  static bool CoordinatesFit(vtkDataSet* ds);

protected:
  vtkScanlineSceneBuilder() = default;
  ~vtkScanlineSceneBuilder() override = default;

private:
  vtkScanlineSceneBuilder(const vtkScanlineSceneBuilder&) = delete;
  void operator=(const vtkScanlineSceneBuilder&) = delete;

  bool AddBlock(vtkDataSet* ds, const std::string& name, const Selection& sel, vtkObject* owner);
  bool AddSurface(vtkPolyData* pd, const std::string& name, vtkObject* owner);
  void AddTree(vtkDataObject* input, int port, const std::string& prefix, const Selection& sel,
    vtkObject* owner);
  void Keep(slv::Grid grid, vtkDataObject* source);
  /// A block's points in world coordinates; their own bounds go to
  /// BlockModelBounds, which Keep adds to ModelBounds.
  std::vector<slv::Vec3> WorldPoints(vtkDataSet* ds);

  std::vector<slv::Grid> Grids;
  std::vector<vtkDataObject*> Sources;
  std::vector<std::uint64_t> Keys;
  std::uint64_t CurrentKey = 0;
  std::size_t InputGrids = 0;
  double Bounds[6] = { 0, -1, 0, -1, 0, -1 };
  double ModelBounds[6] = { 0, -1, 0, -1, 0, -1 };
  double BlockModelBounds[6] = { 0, -1, 0, -1, 0, -1 };
  bool Transformed = false;
  double Matrix[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  double NormalMatrix[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 }; ///< inverse transpose, for normals
  std::string ArrayName;
  bool CellScalars = false;
  int ArrayComponent = 0;
  bool QuietEmptyBlocks = false;
  std::size_t Blocks = 0;         ///< leaves the last Build met
  std::size_t QuietlySkipped = 0; ///< of them, skipped without a message
  std::size_t BlocksKept = 0;     ///< of them, those that gave one grid or two
  /// The blocks without the named array (a partial array), said once per
  /// Build (ReportLackingArray).
  std::vector<std::string> LackingArray;
  void ReportLackingArray(const std::string& arrayName, vtkObject* owner) const;
  /// A block's NaN cells (slv::buildNanCells), kept after the input's grids.
  struct PendingGrid
  {
    slv::Grid grid;
    vtkDataObject* source;
    std::uint64_t key;
    double modelBounds[6];
  };
  std::vector<PendingGrid> PendingNanCells;
  /// What the blocks still to come may take (slv::allocatableBytes at the
  /// start of Build, less each kept block's estimate).
  std::size_t Allocatable = 0;
  /// Added to a block's key for its NaN cells: after every block of its
  /// port (flat indices stay below 2^31), before the next port's.
  static constexpr std::uint64_t kNanCellsKey = std::uint64_t(1) << 31;
};

#endif
