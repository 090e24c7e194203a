/**
 * @class   vtkScanlineSceneBuilder
 * @brief   Adapts VTK datasets to the scan-line core's grids (private to
 *          vtkScanlineVolumeMapper).
 *
 * Each leaf block (vtkStructuredGrid, vtkUnstructuredGrid, vtkImageData,
 * vtkRectilinearGrid) becomes one slv::Grid. Blanking: vtkGhostType HIDDEN
 * points/cells, and a PLOT3D "IBlank" point array where values <= 0 are
 * blanked (0 = hole; negative = fringe point owned by another grid), are
 * outside the grid. vtkPolyData blocks become embedded surfaces
 * (slv::buildSurface; thesis 3.1.7): their polygons and triangle strips,
 * with unsigned char RGB(A) point scalars as per-point colours and point
 * normals when present; vertices and lines are skipped with a warning.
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
    bool operator==(const Selection& o) const
    {
      return scalarMode == o.scalarMode && arrayAccessMode == o.arrayAccessMode &&
             arrayId == o.arrayId && arrayName == o.arrayName && geometryOnly == o.geometryOnly &&
             quadSplit == o.quadSplit;
    }
  };

  /// Rebuild the grids from `input`, then the surfaces of `surfaces` (the
  /// mapper's second input: vtkPolyData or a tree of them; may be null).
  /// Messages go to `owner` (the mapper). Returns the number of grids built.
  std::size_t Build(vtkDataObject* input, const Selection& sel, vtkObject* owner,
    vtkDataObject* surfaces = nullptr);
  /// How many of the grids came from `input` (the first ones; a k-d tree on
  /// the input indexes exactly these).
  std::size_t GetNumberOfInputGrids() const { return this->InputGrids; }
  /// The block each grid was built from (for per-block display attributes).
  const std::vector<vtkDataObject*>& GetSources() const { return this->Sources; }
  /// Each grid's place in the scene, the same on every process of a
  /// parallel run: input port << 32 | flat block index (0 for a dataset
  /// input). Grids in key order are the grids in build order.
  const std::vector<std::uint64_t>& GetKeys() const { return this->Keys; }

  const std::vector<slv::Grid>& GetGrids() const { return this->Grids; }
  /// For what the mapper adds to the built grids later (shading gradients).
  std::vector<slv::Grid>& GetGrids() { return this->Grids; }
  const double* GetBounds() const { return this->Bounds; }
  /// The scalar array the first grid was built from (empty: none), and
  /// whether it is cell data.
  const std::string& GetArrayName() const { return this->ArrayName; }
  bool GetCellScalars() const { return this->CellScalars; }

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

  std::vector<slv::Grid> Grids;
  std::vector<vtkDataObject*> Sources;
  std::vector<std::uint64_t> Keys;
  std::uint64_t CurrentKey = 0;
  std::size_t InputGrids = 0;
  double Bounds[6] = { 0, -1, 0, -1, 0, -1 };
  std::string ArrayName;
  bool CellScalars = false;
};

#endif
