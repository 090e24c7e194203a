/**
 * @class   vtkScanlineSceneBuilder
 * @brief   Adapts VTK datasets to the scan-line core's grids (private to
 *          vtkScanlineVolumeMapper).
 *
 * Each leaf block (vtkStructuredGrid, vtkUnstructuredGrid, vtkImageData,
 * vtkRectilinearGrid) becomes one slv::Grid. Blanking: vtkGhostType HIDDEN
 * points/cells, and a PLOT3D "IBlank" point array where values <= 0 are
 * blanked (0 = hole; negative = fringe point owned by another grid), are
 * outside the grid. Problems are reported through the owner's
 * vtkWarningMacro/vtkErrorMacro naming the block.
 */
#ifndef vtkScanlineSceneBuilder_h
#define vtkScanlineSceneBuilder_h

#include "vtkObject.h"

#include "slv/Grid.h"

#include <string>
#include <vector>

class vtkDataObject;
class vtkDataSet;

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

  /// Rebuild the grids from `input`. Messages go to `owner` (the mapper).
  /// Returns the number of grids built.
  std::size_t Build(vtkDataObject* input, const Selection& sel, vtkObject* owner);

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

  std::vector<slv::Grid> Grids;
  double Bounds[6] = { 0, -1, 0, -1, 0, -1 };
  std::string ArrayName;
  bool CellScalars = false;
};

#endif
