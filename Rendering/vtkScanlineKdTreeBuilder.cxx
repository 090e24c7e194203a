#include "vtkScanlineKdTreeBuilder.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataObjectTree.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkScanlineLeaves.h"
#include "vtkSmartPointer.h"
#include "vtkTimerLog.h"

#include "vtkScanlineKdTreeArrays.h"
#include "vtkScanlineSceneBuilder.h"

#include "slv/SceneIndex.h"

#include <cmath>
#include <limits>
#include <map>

vtkStandardNewMacro(vtkScanlineKdTreeBuilder);

namespace
{
/// Blocks the scene builder renders cells of: not a rectilinear grid short
/// of coordinates, nor a block whose ghost or IBlank arrays have the wrong
/// length (which it skips, and which would be read past their end here).
bool sampled(vtkDataSet* ds)
{
  if (vtkPolyData::SafeDownCast(ds) || !vtkScanlineSceneBuilder::CoordinatesFit(ds))
    return false;
  const char* ghost = vtkDataSetAttributes::GhostArrayName();
  const vtkIdType np = ds->GetNumberOfPoints(), nc = ds->GetNumberOfCells();
  for (vtkDataArray* a :
    { ds->GetPointData()->GetArray(ghost), ds->GetPointData()->GetArray("IBlank") })
    if (a && a->GetNumberOfTuples() != np)
      return false;
  vtkDataArray* cellGhosts = ds->GetCellData()->GetArray(ghost);
  return !cellGhosts || cellGhosts->GetNumberOfTuples() == nc;
}

std::vector<vtkDataSet*> leaves(vtkDataObject* input)
{
  std::vector<vtkDataSet*> out;
  // Surfaces (vtkPolyData) carry no volume field the preview approximates.
  if (auto* ds = vtkDataSet::SafeDownCast(input))
  {
    if (sampled(ds))
      out.push_back(ds);
  }
  else if (auto* tree = vtkDataObjectTree::SafeDownCast(input))
  {
    for (vtkDataObject* block : vtkScanlineLeaves(tree))
      if (auto* leaf = vtkDataSet::SafeDownCast(block))
        if (sampled(leaf))
          out.push_back(leaf);
  }
  return out;
}

/// Samples of every numeric array of one association over all blocks: one
/// position list (points, or cell centres) and per array one value list,
/// NaN where a block lacks the array or hides the sample.
struct Samples
{
  std::vector<slv::Vec3> positions;
  std::map<std::string, std::vector<float>> values;

  void collect(const std::vector<vtkDataSet*>& blocks, bool cells)
  {
    vtkNew<vtkIdList> ids;
    for (vtkDataSet* ds : blocks)
    {
      const std::size_t base = positions.size();
      const vtkIdType n = cells ? ds->GetNumberOfCells() : ds->GetNumberOfPoints();
      vtkDataSetAttributes* attrs = cells ? static_cast<vtkDataSetAttributes*>(ds->GetCellData())
                                          : static_cast<vtkDataSetAttributes*>(ds->GetPointData());
      positions.resize(base + n);
      double p[3];
      for (vtkIdType i = 0; i < n; ++i)
      {
        if (!cells)
        {
          ds->GetPoint(i, p);
          positions[base + i] = { p[0], p[1], p[2] };
          continue;
        }
        ds->GetCellPoints(i, ids);
        // Point ids outside the block (a corrupt cell, which the scene
        // builder skips; a structured grid with fewer points than its
        // dimensions) name no point: GetPoint would read past the array.
        const vtkIdType np = ds->GetNumberOfPoints();
        slv::Vec3 c;
        vtkIdType used = 0;
        for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
        {
          const vtkIdType id = ids->GetId(k);
          if (id < 0 || id >= np)
            continue;
          ds->GetPoint(id, p);
          c = c + slv::Vec3{ p[0], p[1], p[2] };
          ++used;
        }
        positions[base + i] = used ? (1.0 / used) * c
                                   : slv::Vec3{ std::numeric_limits<double>::quiet_NaN(),
                                       std::numeric_limits<double>::quiet_NaN(),
                                       std::numeric_limits<double>::quiet_NaN() };
      }
      // PLOT3D IBLANK <= 0: a hole, or a fringe value owned by another grid;
      // and the ghosts the scene builder leaves out (hidden points, hidden
      // and duplicate cells), so that the approximations sample the cells
      // the tree indexes.
      vtkDataArray* iblank = cells ? nullptr : ds->GetPointData()->GetArray("IBlank");
      vtkDataArray* ghosts = attrs->GetArray(vtkDataSetAttributes::GhostArrayName());
      if (ghosts && ghosts->GetNumberOfTuples() != n)
        ghosts = nullptr;
      const unsigned char skipped =
        cells ? vtkDataSetAttributes::HIDDENCELL | vtkDataSetAttributes::DUPLICATECELL
              : vtkDataSetAttributes::HIDDENPOINT;
      for (int a = 0; a < attrs->GetNumberOfArrays(); ++a)
      {
        vtkDataArray* arr = attrs->GetArray(a);
        if (!arr || !arr->GetName() || arr->GetNumberOfTuples() != n ||
            std::string(arr->GetName()) == vtkDataSetAttributes::GhostArrayName())
          continue;
        std::vector<float>& v = values[arr->GetName()];
        v.resize(base, std::numeric_limits<float>::quiet_NaN());
        v.resize(base + n);
        for (vtkIdType i = 0; i < n; ++i)
        {
          const bool hidden = (iblank && iblank->GetTuple1(i) <= 0) ||
                              (ghosts && vtkScanlineSceneBuilder::GhostBits(ghosts, i) & skipped);
          v[base + i] = hidden ? std::numeric_limits<float>::quiet_NaN()
                               : static_cast<float>(arr->GetComponent(i, 0));
        }
      }
    }
    for (auto& v : values)
      v.second.resize(positions.size(), std::numeric_limits<float>::quiet_NaN());
  }
};
} // namespace

bool vtkScanlineKdTreeBuilder::HasTree(vtkDataObject* data)
{
  return data && vtkScanlineKdTreeArrays::Present(data->GetFieldData());
}

bool vtkScanlineKdTreeBuilder::Attach(vtkDataObject* input, vtkDataObject* output)
{
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  this->NumberOfNodes = this->NumberOfTriangles = this->AttachedBytes = 0;
  this->TreeDepth = this->NumberOfFields = 0;
  if (!input || !output)
  {
    vtkErrorMacro("Attach needs an input and an output.");
    return false;
  }
  // The output's own field data: sharing the input's object would modify it.
  vtkNew<vtkFieldData> fd;
  if (input->GetFieldData())
    fd->ShallowCopy(input->GetFieldData());
  vtkScanlineKdTreeArrays::Remove(fd);
  output->SetFieldData(fd);

  vtkNew<vtkScanlineSceneBuilder> scene;
  vtkScanlineSceneBuilder::Selection geometry;
  geometry.geometryOnly = true;
  geometry.quadSplit = this->QuadSplit;
  // Under MPI a process may hold nothing, or empty blocks: normal there.
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  const bool parallel = controller && controller->GetNumberOfProcesses() > 1;
  scene->SetQuietEmptyBlocks(parallel);
  scene->Build(input, geometry, this);
  std::vector<const slv::Grid*> grids;
  std::size_t triangles = 0;
  for (const slv::Grid& g : scene->GetGrids())
  {
    grids.push_back(&g);
    triangles += g.faces->size();
  }
  if (grids.empty())
  {
    if (!(parallel && scene->GetAllBlocksQuiet()))
      vtkWarningMacro("The input has no block with renderable cells; no k-d tree attached.");
    return false;
  }
  if (triangles >= std::numeric_limits<std::uint32_t>::max())
  {
    vtkErrorMacro(<< triangles
                  << " triangles exceed the 2^32 - 1 the tree addresses; no k-d "
                     "tree attached.");
    return false;
  }

  vtkScanlineKdTreeArrays::Contents c;
  {
    const slv::SceneBoxes boxes = slv::sceneBoxes(grids);
    slv::KdTree::BuildOptions opt;
    opt.leafThreshold = static_cast<std::uint32_t>(this->LeafThreshold);
    opt.maxDepth = this->MaxDepth;
    c.tree.build(boxes.triangles, boxes.cells, opt, slv::SceneReach(grids, boxes));
  }
  c.leafThreshold = this->LeafThreshold;
  for (const slv::Grid* g : grids)
    c.signatures.push_back(slv::gridSignature(*g));

  const std::vector<vtkDataSet*> blocks = leaves(input);
  for (bool cells : { false, true })
  {
    Samples s;
    s.collect(blocks, cells);
    for (const auto& v : s.values)
      (cells ? c.cellFields : c.pointFields)[v.first].build(c.tree, s.positions, v.second);
  }
  vtkScanlineKdTreeArrays::Write(c, fd);

  this->NumberOfNodes = static_cast<vtkIdType>(c.tree.nodes().size());
  this->NumberOfTriangles = static_cast<vtkIdType>(c.tree.ids().size());
  for (const slv::KdNode& n : c.tree.nodes())
    this->TreeDepth = std::max(this->TreeDepth, n.depth);
  this->NumberOfFields = static_cast<int>(c.pointFields.size() + c.cellFields.size());
  for (int i = 0; i < fd->GetNumberOfArrays(); ++i)
  {
    const char* name = fd->GetAbstractArray(i)->GetName();
    if (name && std::string(name).rfind("ScanlineKdTree.", 0) == 0)
      this->AttachedBytes +=
        static_cast<vtkIdType>(fd->GetAbstractArray(i)->GetActualMemorySize()) * 1024;
  }
  timer->StopTimer();
  this->BuildTime = timer->GetElapsedTime();
  return true;
}

void vtkScanlineKdTreeBuilder::SetQuadSplit(int n)
{
  const int v = n < 3 ? 2 : 4;
  if (v != this->QuadSplit)
  {
    this->QuadSplit = v;
    this->Modified();
  }
}

void vtkScanlineKdTreeBuilder::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "QuadSplit: " << this->QuadSplit << "\n";
  os << indent << "LeafThreshold: " << this->LeafThreshold << "\n";
  os << indent << "MaxDepth: " << this->MaxDepth << "\n";
  os << indent << "NumberOfNodes: " << this->NumberOfNodes << "\n";
  os << indent << "NumberOfTriangles: " << this->NumberOfTriangles << "\n";
  os << indent << "TreeDepth: " << this->TreeDepth << "\n";
  os << indent << "NumberOfFields: " << this->NumberOfFields << "\n";
  os << indent << "BuildTime: " << this->BuildTime << "\n";
}
