#include "vtkScanlineScene.h"

#include "vtkCompositeDataDisplayAttributes.h"
#include "vtkDataObjectTree.h"
#include "vtkDataSet.h"
#include "vtkFieldData.h"
#include "vtkObjectFactory.h"
#include "vtkProperty.h"
#include "vtkScanlineLeaves.h"
#include "vtkTimerLog.h"

#include "slv/Gradients.h"
#include "slv/SceneIndex.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkScanlineScene);

namespace
{
/// Modification time of a data object including its leaves.
vtkMTimeType deepMTime(vtkDataObject* obj)
{
  vtkMTimeType t = obj->GetMTime();
  if (auto* tree = vtkDataObjectTree::SafeDownCast(obj))
  {
    for (vtkDataObject* leaf : vtkScanlineLeaves(tree))
      t = std::max(t, leaf->GetMTime());
  }
  return t;
}
} // namespace

void vtkScanlineScene::Release()
{
  this->Grids.clear();
  this->Builder->Release();
  this->Tree = vtkScanlineKdTreeArrays::Contents{};
  this->TreeUsable = false;
  this->Built = false;
  this->GradientsDone = false;
  this->BuiltFrom = this->BuiltSurfacesFrom = nullptr;
}

bool vtkScanlineScene::Update(vtkDataObject* input, vtkDataObject* surfaces,
  const vtkScanlineSceneBuilder::Selection& sel, bool useTree, const std::array<double, 16>& matrix,
  vtkObject* owner, bool parallel)
{
  const vtkMTimeType t = std::max(input ? deepMTime(input) : 0, surfaces ? deepMTime(surfaces) : 0);
  if (this->Built && this->BuiltFrom == input && this->BuiltSurfacesFrom == surfaces &&
      this->BuiltTime == t && this->BuiltSelection == sel && this->BuiltUseTree == useTree &&
      std::equal(matrix.begin(), matrix.end(), this->Builder->GetMatrix()))
    return !this->Grids.empty();
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  this->Builder->SetQuietEmptyBlocks(parallel);
  this->Builder->Build(input, sel, owner, surfaces, matrix.data());
  this->BuiltFrom = input;
  this->BuiltSurfacesFrom = surfaces;
  this->BuiltTime = t;
  this->BuiltSelection = sel;
  this->BuiltUseTree = useTree;
  this->Built = true;
  this->GradientsDone = false;
  ++this->BuildCount;
  this->Grids.clear();
  for (const slv::Grid& g : this->Builder->GetGrids())
    this->Grids.push_back(&g);
  this->TreeUsable = false;
  this->Tree = {};
  if (useTree)
    this->UpdateTree(input, owner);
  timer->StopTimer();
  this->LastBuildTime = timer->GetElapsedTime();
  // Said once per build, not per frame. ParaView's client-side placeholder
  // (a bare vtkDataObject) is silently empty, and so is a process of a
  // parallel run that holds no cells (or only ghosts): its share is nothing.
  // Blocks skipped for a reason still say so, and then this too.
  if (this->Grids.empty() && !(parallel && this->Builder->GetAllBlocksQuiet()) &&
      (vtkDataSet::SafeDownCast(input) || vtkDataObjectTree::SafeDownCast(input)))
    vtkWarningWithObjectMacro(owner, "Nothing to render: the input "
                                       << input->GetClassName()
                                       << " has no block with renderable cells.");
  return !this->Grids.empty();
}

void vtkScanlineScene::UpdateTree(vtkDataObject* input, vtkObject* owner)
{
  vtkFieldData* fd = input ? input->GetFieldData() : nullptr;
  if (!vtkScanlineKdTreeArrays::Present(fd) || this->Grids.empty())
    return;
  if (this->Builder->GetTransformed())
  {
    // Its boxes are in the data's own coordinates, the grids in world ones.
    vtkWarningWithObjectMacro(owner,
      "The volume has a transform (its matrix is not the identity): the k-d tree "
      "attached to the input is not used (no restrict-box culling, no previews); "
      "rendering exactly without it.");
    return;
  }
  std::string why;
  if (!vtkScanlineKdTreeArrays::Read(fd, this->Tree, why))
  {
    vtkWarningWithObjectMacro(owner,
      "The k-d tree attached to the input is unusable (" << why << "); rendering without it.");
    this->Tree = {};
    return;
  }
  // The tree indexes the first input's grids, which come first; surfaces
  // of the second input after them are never culled.
  const std::size_t indexed = this->Builder->GetNumberOfInputGrids();
  if (this->Tree.signatures.size() != indexed)
  {
    vtkWarningWithObjectMacro(
      owner, "The k-d tree attached to the input indexes "
               << this->Tree.signatures.size() << " blocks, but " << indexed
               << " are rendered (blocks without the array are skipped); rendering without it.");
    this->Tree = {};
    return;
  }
  for (std::size_t g = 0; g < indexed; ++g)
    if (slv::gridSignature(*this->Grids[g]) != this->Tree.signatures[g])
    {
      vtkWarningWithObjectMacro(
        owner, << this->Grids[g]->name
               << " differs from the block the attached k-d tree was built for (other "
                  "geometry, or NaN/Inf in the chosen array left other cells out); "
                  "rendering without the tree.");
      this->Tree = {};
      return;
    }
  this->TreeUsable = true;
}

void vtkScanlineScene::UpdateGradients(vtkObject* owner)
{
  if (this->GradientsDone)
    return;
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  for (slv::Grid& g : this->Builder->GetGrids())
  {
    g.gradients = slv::pointGradients(g);
    if (g.cellScalars && !g.nanCells) // NaN cells have one colour, unshaded
      vtkWarningWithObjectMacro(
        owner, << g.name
               << ": shading and gradient opacity need point scalars; its cells (cell "
                  "scalars, constant in each cell) are left as they are.");
  }
  timer->StopTimer();
  this->LastGradientTime = timer->GetElapsedTime();
  ++this->GradientBuildCount;
  this->GradientsDone = true;
}

bool vtkScanlineScene::UpdateSurfaceMaterials(
  vtkProperty* p, vtkCompositeDataDisplayAttributes* attrs, bool pointColours)
{
  const std::vector<vtkDataObject*>& sources = this->Builder->GetSources();
  std::vector<slv::Grid>& grids = this->Builder->GetGrids();
  bool any = false;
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
    m.pointColours = pointColours;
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
