#include "vtkScanlineBlockSelection.h"

#include "vtkColor.h"
#include "vtkCompositeDataDisplayAttributes.h"
#include "vtkDataAssembly.h"
#include "vtkDataAssemblyUtilities.h"
#include "vtkDataObjectTree.h"
#include "vtkDataObjectTreeIterator.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPartitionedDataSetCollection.h"

#include <algorithm>
#include <set>

vtkStandardNewMacro(vtkScanlineBlockSelection);

vtkScanlineBlockSelection::vtkScanlineBlockSelection() = default;
vtkScanlineBlockSelection::~vtkScanlineBlockSelection() = default;

void vtkScanlineBlockSelection::AddSelector(const char* selector)
{
  if (selector &&
      std::find(this->Selectors.begin(), this->Selectors.end(), selector) == this->Selectors.end())
  {
    this->Selectors.emplace_back(selector);
    this->Modified();
  }
}

void vtkScanlineBlockSelection::RemoveAllSelectors()
{
  if (!this->Selectors.empty())
  {
    this->Selectors.clear();
    this->Modified();
  }
}

void vtkScanlineBlockSelection::SetColor(const char* selector, double r, double g, double b)
{
  if (selector)
  {
    this->Colors[selector] = { r, g, b };
    this->Modified();
  }
}

void vtkScanlineBlockSelection::RemoveAllColors()
{
  if (!this->Colors.empty())
  {
    this->Colors.clear();
    this->Modified();
  }
}

void vtkScanlineBlockSelection::SetOpacity(const char* selector, double opacity)
{
  if (selector)
  {
    this->Opacities[selector] = opacity;
    this->Modified();
  }
}

void vtkScanlineBlockSelection::RemoveAllOpacities()
{
  if (!this->Opacities.empty())
  {
    this->Opacities.clear();
    this->Modified();
  }
}

void vtkScanlineBlockSelection::SetAssembly(const char* name)
{
  const std::string n = name ? name : vtkDataAssemblyUtilities::HierarchyName();
  if (n != this->Assembly)
  {
    this->Assembly = n;
    this->Modified();
  }
}

namespace
{
using IdSet = std::set<unsigned int>;

/// The composite ids of the nodes `selectors` name (not their subtrees).
IdSet selected(
  const std::vector<std::string>& selectors, vtkDataAssembly* assembly, vtkDataObjectTree* tree)
{
  if (selectors.empty() || !assembly)
    return {};
  // An assembly other than the hierarchy maps its nodes through the
  // collection's partitioned datasets.
  auto* pdc = vtkPartitionedDataSetCollection::SafeDownCast(tree);
  const bool hierarchy = !pdc || assembly != pdc->GetDataAssembly();
  const auto ids = vtkDataAssemblyUtilities::GetSelectedCompositeIds(
    selectors, assembly, hierarchy ? nullptr : pdc);
  return IdSet(ids.begin(), ids.end());
}

/// What a node inherits from the nodes above it.
struct Inherited
{
  bool visible = false;
  bool hasColor = false, hasOpacity = false;
  std::array<double, 3> color{ 1, 1, 1 };
  double opacity = 1;
};

/// Pre-order walk numbering nodes as VTK's flat (composite) indices do:
/// the root 0, every node (interior, leaf or empty) one more than the last.
struct Walk
{
  IdSet visible;
  std::vector<std::pair<IdSet, std::array<double, 3>>> colors;
  std::vector<std::pair<IdSet, double>> opacities;
  std::map<unsigned int, Inherited> leaves;

  unsigned int node(vtkDataObject* obj, unsigned int id, Inherited s)
  {
    s.visible = s.visible || this->visible.count(id) > 0;
    for (const auto& c : this->colors)
      if (c.first.count(id))
      {
        s.hasColor = true;
        s.color = c.second;
      }
    for (const auto& o : this->opacities)
      if (o.first.count(id))
      {
        s.hasOpacity = true;
        s.opacity = o.second;
      }
    auto* tree = vtkDataObjectTree::SafeDownCast(obj);
    if (!tree)
    {
      this->leaves[id] = s;
      return id + 1;
    }
    unsigned int next = id + 1;
    vtkSmartPointer<vtkDataObjectTreeIterator> it;
    it.TakeReference(tree->NewTreeIterator());
    it->TraverseSubTreeOff();
    it->VisitOnlyLeavesOff();
    it->SkipEmptyNodesOff();
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
      next = this->node(it->GetCurrentDataObject(), next, s);
    return next;
  }
};
} // namespace

void vtkScanlineBlockSelection::Apply(vtkDataObject* data)
{
  this->LeafColors.clear();
  this->LeafOpacities.clear();
  this->Hidden = 0;
  auto* tree = vtkDataObjectTree::SafeDownCast(data);
  if (!tree)
    return;

  vtkSmartPointer<vtkDataAssembly> assembly;
  if (this->Assembly != vtkDataAssemblyUtilities::HierarchyName())
    assembly = vtkDataAssemblyUtilities::GetDataAssembly(this->Assembly.c_str(), tree);
  if (!assembly)
  {
    assembly = vtkSmartPointer<vtkDataAssembly>::New();
    if (!vtkDataAssemblyUtilities::GenerateHierarchy(tree, assembly))
      return; // no hierarchy to select in: everything shown as it is
  }

  Walk walk;
  walk.visible = selected(this->Selectors, assembly, tree);
  for (const auto& c : this->Colors)
    walk.colors.emplace_back(selected({ c.first }, assembly, tree), c.second);
  for (const auto& o : this->Opacities)
    walk.opacities.emplace_back(selected({ o.first }, assembly, tree), o.second);
  walk.node(tree, 0, Inherited{});

  vtkSmartPointer<vtkDataObjectTreeIterator> it;
  it.TakeReference(tree->NewTreeIterator());
  it->VisitOnlyLeavesOn();
  it->SkipEmptyNodesOn();
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    const unsigned int id = it->GetCurrentFlatIndex();
    const auto found = walk.leaves.find(id);
    const Inherited s = found != walk.leaves.end() ? found->second : Inherited{};
    if (!s.visible || (s.hasOpacity && !(s.opacity > 0)))
    {
      tree->SetDataSet(it, nullptr);
      ++this->Hidden;
      continue;
    }
    if (s.hasColor)
      this->LeafColors[id] = s.color;
    if (s.hasOpacity)
      this->LeafOpacities[id] = std::min(1.0, s.opacity);
  }
}

void vtkScanlineBlockSelection::FillAttributes(
  vtkDataObject* data, vtkCompositeDataDisplayAttributes* attrs) const
{
  attrs->RemoveBlockColors();
  attrs->RemoveBlockOpacities();
  auto* tree = vtkDataObjectTree::SafeDownCast(data);
  if (!tree || (this->LeafColors.empty() && this->LeafOpacities.empty()))
    return;
  vtkSmartPointer<vtkDataObjectTreeIterator> it;
  it.TakeReference(tree->NewTreeIterator());
  it->VisitOnlyLeavesOn();
  it->SkipEmptyNodesOn();
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    const unsigned int id = it->GetCurrentFlatIndex();
    const auto c = this->LeafColors.find(id);
    if (c != this->LeafColors.end())
    {
      const double rgb[3] = { c->second[0], c->second[1], c->second[2] };
      attrs->SetBlockColor(it->GetCurrentDataObject(), rgb);
    }
    const auto o = this->LeafOpacities.find(id);
    if (o != this->LeafOpacities.end())
      attrs->SetBlockOpacity(it->GetCurrentDataObject(), o->second);
  }
}

void vtkScanlineBlockSelection::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Selectors:";
  for (const auto& s : this->Selectors)
    os << " " << s;
  os << "\n" << indent << "Colors: " << this->Colors.size() << "\n";
  os << indent << "Opacities: " << this->Opacities.size() << "\n";
  os << indent << "Assembly: " << this->Assembly << "\n";
  os << indent << "Hidden: " << this->Hidden << "\n";
}
