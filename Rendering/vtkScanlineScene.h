/**
 * @class   vtkScanlineScene
 * @brief   The mapper's scene across frames: the core grids built from the
 *          inputs, the attached k-d tree, and what frames add to the grids
 *          (private to vtkScanlineVolumeMapper).
 *
 * The triangle data (thesis 3.1.1) are built once per dataset: Update
 * rebuilds them only when the input or surface object, their modification
 * time, the array selection, UseKdTree or the volume's matrix changed,
 * never for a camera change. The k-d tree that vtkScanlineKdTreeFilter
 * attaches (thesis 3.4) is read and checked against the grids at each
 * build. Gradients (shading, gradient opacity) are computed once per build,
 * the first time a frame needs them; surface materials are set per frame.
 * Messages go to the owner (the mapper) and name the block.
 */
#ifndef vtkScanlineScene_h
#define vtkScanlineScene_h

#include "vtkNew.h" // For vtkNew
#include "vtkObject.h"

#include "vtkScanlineKdTreeArrays.h"
#include "vtkScanlineSceneBuilder.h"

#include <array>  // For std::array
#include <vector> // For std::vector

class vtkCompositeDataDisplayAttributes;
class vtkProperty;

class vtkScanlineScene : public vtkObject
{
public:
  static vtkScanlineScene* New();
  vtkTypeMacro(vtkScanlineScene, vtkObject);

  /// Brings the grids up to date (see the class description); true when
  /// there is a grid to render. `matrix`: the volume's (row-major), an
  /// invertible affine map the caller has checked. `parallel`: this process
  /// is one of several, whose share of the data may be nothing at all or
  /// empty blocks, which is then not worth a warning.
  bool Update(vtkDataObject* input, vtkDataObject* surfaces,
    const vtkScanlineSceneBuilder::Selection& sel, bool useTree,
    const std::array<double, 16>& matrix, vtkObject* owner, bool parallel = false);

  /// Frees the grids and the tree's copy (a frame ran out of memory); the
  /// next Update builds again.
  void Release();

  /// Fills every grid's point gradients, once per build.
  void UpdateGradients(vtkObject* owner);

  /// Each surface grid's material for this frame: `property`'s, overridden
  /// per block by `attributes` (colour, opacity, visibility), as
  /// vtkCompositePolyDataMapper2 does. True when a surface can show.
  bool UpdateSurfaceMaterials(
    vtkProperty* property, vtkCompositeDataDisplayAttributes* attributes, bool pointColours);

  vtkScanlineSceneBuilder* GetBuilder() { return this->Builder; }
  /// The built grids, in build order (input grids first, then surfaces).
  const std::vector<const slv::Grid*>& GetGrids() const { return this->Grids; }
  /// The attached tree, and whether it matches the grids and is used.
  const vtkScanlineKdTreeArrays::Contents& GetTree() const { return this->Tree; }
  bool GetTreeUsable() const { return this->TreeUsable; }

  ///@{
  /// Builds so far and the last one's seconds (blocks adapted, tree read);
  /// gradient computations so far and the last one's seconds.
  int GetBuildCount() const { return this->BuildCount; }
  double GetLastBuildTime() const { return this->LastBuildTime; }
  int GetGradientBuildCount() const { return this->GradientBuildCount; }
  double GetLastGradientTime() const { return this->LastGradientTime; }
  ///@}

protected:
  vtkScanlineScene() = default;
  ~vtkScanlineScene() override = default;

private:
  vtkScanlineScene(const vtkScanlineScene&) = delete;
  void operator=(const vtkScanlineScene&) = delete;

  void UpdateTree(vtkDataObject* input, vtkObject* owner);

  vtkNew<vtkScanlineSceneBuilder> Builder;
  std::vector<const slv::Grid*> Grids;
  // What the grids were built from. A camera change touches none of these.
  vtkDataObject* BuiltFrom = nullptr;
  vtkDataObject* BuiltSurfacesFrom = nullptr;
  vtkMTimeType BuiltTime = 0;
  vtkScanlineSceneBuilder::Selection BuiltSelection;
  bool BuiltUseTree = false;
  bool Built = false;
  bool GradientsDone = false;

  vtkScanlineKdTreeArrays::Contents Tree;
  bool TreeUsable = false;

  int BuildCount = 0;
  double LastBuildTime = 0;
  int GradientBuildCount = 0;
  double LastGradientTime = 0;
};

#endif
