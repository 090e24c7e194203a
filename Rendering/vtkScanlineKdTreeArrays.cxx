#include "vtkScanlineKdTreeArrays.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkTypeUInt32Array.h"
#include "vtkTypeUInt64Array.h"

#include <cmath>
#include <limits>

namespace
{
const char* const kPrefix = "ScanlineKdTree.";
const char* const kNodes = "ScanlineKdTree.Nodes";
const char* const kIds = "ScanlineKdTree.Ids";
const char* const kGrids = "ScanlineKdTree.GridSignatures";
const char* const kInfo = "ScanlineKdTree.Info";
const std::string kPointField = "ScanlineKdTree.PointField.";
const std::string kCellField = "ScanlineKdTree.CellField.";
constexpr int kVersion = 3;
// Node layout: region, bounds, reach, occupied, margin (6 each, VTK bounds
// order), then begin, ownEnd, end, left, right, depth.
constexpr int kNodeComponents = 36;
constexpr int kIndex = 30;

void putBox(const slv::Box& b, double* out)
{
  for (int a = 0; a < 3; ++a)
  {
    out[2 * a] = b.lo[a];
    out[2 * a + 1] = b.hi[a];
  }
}
slv::Box getBox(const double* in)
{
  return slv::Box::fromBounds(in);
}
bool isIndex(double v, double limit)
{
  return v >= -1 && v <= limit && v == std::floor(v);
}

void writeField(const std::string& name, const slv::KdApproximation& a, vtkFieldData* fd)
{
  vtkNew<vtkFloatArray> arr;
  arr->SetName(name.c_str());
  arr->SetNumberOfComponents(9);
  arr->SetNumberOfTuples(static_cast<vtkIdType>(a.nodeCount()));
  for (std::size_t i = 0; i < a.nodeCount(); ++i)
  {
    float* t = arr->GetPointer(9 * static_cast<vtkIdType>(i));
    std::copy(a.corners(i), a.corners(i) + 8, t);
    t[8] = a.error(i);
  }
  fd->AddArray(arr);
}
} // namespace

namespace vtkScanlineKdTreeArrays
{

void Write(const Contents& c, vtkFieldData* fd)
{
  Remove(fd);
  const auto& nodes = c.tree.nodes();
  vtkNew<vtkDoubleArray> n;
  n->SetName(kNodes);
  n->SetNumberOfComponents(kNodeComponents);
  n->SetNumberOfTuples(static_cast<vtkIdType>(nodes.size()));
  for (std::size_t i = 0; i < nodes.size(); ++i)
  {
    double* t = n->GetPointer(kNodeComponents * static_cast<vtkIdType>(i));
    putBox(nodes[i].region, t);
    putBox(nodes[i].bounds, t + 6);
    putBox(nodes[i].reach, t + 12);
    putBox(nodes[i].occupied, t + 18);
    putBox(nodes[i].margin, t + 24);
    t[kIndex] = nodes[i].begin;
    t[kIndex + 1] = nodes[i].ownEnd;
    t[kIndex + 2] = nodes[i].end;
    t[kIndex + 3] = nodes[i].left;
    t[kIndex + 4] = nodes[i].right;
    t[kIndex + 5] = nodes[i].depth;
  }
  fd->AddArray(n);

  vtkNew<vtkTypeUInt32Array> ids;
  ids->SetName(kIds);
  ids->SetNumberOfTuples(static_cast<vtkIdType>(c.tree.ids().size()));
  std::copy(c.tree.ids().begin(), c.tree.ids().end(), ids->GetPointer(0));
  fd->AddArray(ids);

  vtkNew<vtkTypeUInt64Array> grids;
  grids->SetName(kGrids);
  grids->SetNumberOfTuples(static_cast<vtkIdType>(c.signatures.size()));
  std::copy(c.signatures.begin(), c.signatures.end(), grids->GetPointer(0));
  fd->AddArray(grids);

  vtkNew<vtkDoubleArray> info; // version, element count, leaf threshold
  info->SetName(kInfo);
  info->SetNumberOfTuples(3);
  info->SetValue(0, kVersion);
  info->SetValue(1, static_cast<double>(c.tree.elementCount()));
  info->SetValue(2, c.leafThreshold);
  fd->AddArray(info);

  for (const auto& f : c.pointFields)
    writeField(kPointField + f.first, f.second, fd);
  for (const auto& f : c.cellFields)
    writeField(kCellField + f.first, f.second, fd);
}

bool Present(vtkFieldData* fd)
{
  return fd && fd->GetAbstractArray(kNodes);
}

void Remove(vtkFieldData* fd)
{
  if (!fd)
    return;
  for (int i = fd->GetNumberOfArrays(); i-- > 0;)
  {
    const char* name = fd->GetAbstractArray(i)->GetName();
    if (name && std::string(name).rfind(kPrefix, 0) == 0)
      fd->RemoveArray(i);
  }
}

bool Read(vtkFieldData* fd, Contents& c, std::string& why)
{
  auto* n = vtkDoubleArray::SafeDownCast(fd ? fd->GetAbstractArray(kNodes) : nullptr);
  auto* ids = vtkTypeUInt32Array::SafeDownCast(fd ? fd->GetAbstractArray(kIds) : nullptr);
  auto* grids = vtkTypeUInt64Array::SafeDownCast(fd ? fd->GetAbstractArray(kGrids) : nullptr);
  auto* info = vtkDoubleArray::SafeDownCast(fd ? fd->GetAbstractArray(kInfo) : nullptr);
  if (!n || !ids || !grids || !info || n->GetNumberOfComponents() != kNodeComponents ||
      ids->GetNumberOfComponents() != 1 || grids->GetNumberOfComponents() != 1 ||
      info->GetNumberOfTuples() < 3)
  {
    why = "its arrays are missing or of the wrong type";
    return false;
  }
  if (info->GetValue(0) != kVersion)
  {
    why = "it was written by another version (" + std::to_string(info->GetValue(0)) + ")";
    return false;
  }
  const double elements = info->GetValue(1);
  if (!(elements >= 0 && elements < 4294967295.0))
  {
    why = "its triangle count is invalid";
    return false;
  }
  // Converted to int below: out of int's range (or NaN) no cast may take it.
  const double leafThreshold = info->GetValue(2);
  if (!(leafThreshold >= 0 && leafThreshold <= std::numeric_limits<int>::max()))
  {
    why = "its leaf threshold is invalid";
    return false;
  }
  const vtkIdType nn = n->GetNumberOfTuples();
  std::vector<slv::KdNode> nodes(nn);
  for (vtkIdType i = 0; i < nn; ++i)
  {
    const double* t = n->GetPointer(kNodeComponents * i);
    for (int k = kIndex; k < kIndex + 6; ++k)
      if (!isIndex(t[k], 4294967295.0))
      {
        why = "node " + std::to_string(i) + " holds a non-integer index";
        return false;
      }
    slv::KdNode& d = nodes[i];
    d.region = getBox(t);
    d.bounds = getBox(t + 6);
    d.reach = getBox(t + 12);
    d.occupied = getBox(t + 18);
    d.margin = getBox(t + 24);
    const double* x = t + kIndex;
    // The depth is an int32 (isIndex allows up to 2^32 - 1).
    if (x[0] < 0 || x[1] < 0 || x[2] < 0 || x[5] < 0 ||
        x[5] > std::numeric_limits<std::int32_t>::max() || x[3] > nn || x[4] > nn)
    {
      why = "node " + std::to_string(i) + " has an index out of range";
      return false;
    }
    d.begin = static_cast<std::uint32_t>(x[0]);
    d.ownEnd = static_cast<std::uint32_t>(x[1]);
    d.end = static_cast<std::uint32_t>(x[2]);
    d.left = static_cast<std::int32_t>(x[3]);
    d.right = static_cast<std::int32_t>(x[4]);
    d.depth = static_cast<std::int32_t>(x[5]);
  }
  std::vector<std::uint32_t> idv(ids->GetPointer(0), ids->GetPointer(0) + ids->GetNumberOfTuples());
  if (!c.tree.assign(std::move(nodes), std::move(idv), static_cast<std::size_t>(elements), why))
    return false;
  c.signatures.assign(grids->GetPointer(0), grids->GetPointer(0) + grids->GetNumberOfTuples());
  c.leafThreshold = static_cast<int>(leafThreshold);
  c.pointFields.clear();
  c.cellFields.clear();
  for (int i = 0; i < fd->GetNumberOfArrays(); ++i)
  {
    auto* arr = vtkFloatArray::SafeDownCast(fd->GetAbstractArray(i));
    const char* name = arr ? arr->GetName() : nullptr;
    if (!name)
      continue;
    const std::string s(name);
    const bool point = s.rfind(kPointField, 0) == 0, cell = s.rfind(kCellField, 0) == 0;
    if (!point && !cell)
      continue;
    if (arr->GetNumberOfComponents() != 9)
    {
      why = "approximation '" + s + "' does not have 9 components";
      return false;
    }
    const std::size_t count = static_cast<std::size_t>(arr->GetNumberOfTuples());
    std::vector<float> corners(8 * count), errors(count);
    for (std::size_t k = 0; k < count; ++k)
    {
      const float* t = arr->GetPointer(9 * static_cast<vtkIdType>(k));
      std::copy(t, t + 8, &corners[8 * k]);
      errors[k] = t[8];
    }
    slv::KdApproximation a;
    if (!a.assign(std::move(corners), std::move(errors), c.tree.nodes().size(), why))
    {
      why = "approximation '" + s + "': " + why;
      return false;
    }
    (point ? c.pointFields : c.cellFields)[s.substr((point ? kPointField : kCellField).size())] =
      std::move(a);
  }
  return true;
}

} // namespace vtkScanlineKdTreeArrays
