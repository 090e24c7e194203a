// vtkScanlineBlockSelection against a brute-force oracle on the selector
// paths: a leaf is shown when a selector is its path or a prefix of it, and
// takes the colour and opacity of the deepest such selector.
#include "vtkScanlineBlockSelection.h"

#include <vtkCompositeDataDisplayAttributes.h>
#include <vtkDataAssembly.h>
#include <vtkDataObjectTreeIterator.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPartitionedDataSet.h>
#include <vtkPartitionedDataSetCollection.h>
#include <vtkSmartPointer.h>

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace
{
vtkSmartPointer<vtkImageData> leaf()
{
  auto im = vtkSmartPointer<vtkImageData>::New();
  im->SetDimensions(2, 2, 2);
  return im;
}

/// Root -> A {a0, a1}, B, (empty), C: flat indices 0; 1 {2, 3}, 4, 5, 6.
vtkSmartPointer<vtkMultiBlockDataSet> tree()
{
  auto root = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  vtkNew<vtkMultiBlockDataSet> a;
  a->SetBlock(0, leaf());
  a->SetBlock(1, leaf());
  a->GetMetaData(0u)->Set(vtkCompositeDataSet::NAME(), "a0");
  a->GetMetaData(1u)->Set(vtkCompositeDataSet::NAME(), "a1");
  root->SetBlock(0, a);
  root->SetBlock(1, leaf());
  root->SetBlock(2, nullptr);
  root->SetBlock(3, leaf());
  root->GetMetaData(0u)->Set(vtkCompositeDataSet::NAME(), "A");
  root->GetMetaData(1u)->Set(vtkCompositeDataSet::NAME(), "B");
  root->GetMetaData(2u)->Set(vtkCompositeDataSet::NAME(), "E");
  root->GetMetaData(3u)->Set(vtkCompositeDataSet::NAME(), "C");
  return root;
}

const std::map<unsigned, std::string> kLeafPaths = { { 2, "/Root/A/a0" }, { 3, "/Root/A/a1" },
  { 4, "/Root/B" }, { 6, "/Root/C" } };
const std::vector<std::string> kNodes = { "/", "/Root", "/Root/A", "/Root/A/a0", "/Root/A/a1",
  "/Root/B", "/Root/C" };

/// Is `selector` the node at `path` or above it?
bool covers(const std::string& selector, const std::string& path)
{
  if (selector == "/")
    return true;
  return path == selector || path.compare(0, selector.size() + 1, selector + "/") == 0;
}

/// The deepest of `chosen` covering `path`, or empty.
std::string deepest(const std::vector<std::string>& chosen, const std::string& path)
{
  std::string best;
  for (const std::string& s : chosen)
    if (covers(s, path) && (best.empty() || s.size() > best.size()))
      best = s;
  return best;
}

/// Leaves left non-null by Apply, by flat index.
std::map<unsigned, vtkDataObject*> leaves(vtkMultiBlockDataSet* t)
{
  std::map<unsigned, vtkDataObject*> out;
  vtkSmartPointer<vtkDataObjectTreeIterator> it;
  it.TakeReference(t->NewTreeIterator());
  it->VisitOnlyLeavesOn();
  it->SkipEmptyNodesOn();
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    out[it->GetCurrentFlatIndex()] = it->GetCurrentDataObject();
  return out;
}
} // namespace

TEST(vtkScanlineBlockSelection, DefaultShowsEverything)
{
  vtkNew<vtkScanlineBlockSelection> sel;
  auto t = tree();
  sel->Apply(t);
  EXPECT_EQ(sel->GetNumberOfHiddenBlocks(), 0);
  EXPECT_EQ(leaves(t).size(), 4u);
  std::ostringstream os;
  sel->Print(os);
  EXPECT_NE(os.str().find("Selectors: /"), std::string::npos);
  EXPECT_NE(os.str().find("Assembly: Hierarchy"), std::string::npos);
}

TEST(vtkScanlineBlockSelection, MatchesThePathOracle)
{
  std::mt19937 rng(20261224);
  for (int trial = 0; trial < 200; ++trial)
  {
    std::vector<std::string> visible, coloured, faded;
    for (const std::string& n : kNodes)
    {
      if (rng() % 3 == 0)
        visible.push_back(n);
      if (rng() % 4 == 0)
        coloured.push_back(n);
      if (rng() % 4 == 0)
        faded.push_back(n);
    }
    vtkNew<vtkScanlineBlockSelection> sel;
    sel->RemoveAllSelectors();
    for (const std::string& s : visible)
      sel->AddSelector(s.c_str());
    std::map<std::string, double> colourOf, opacityOf;
    for (const std::string& s : coloured)
    {
      colourOf[s] = (rng() % 100) / 100.0;
      sel->SetColor(s.c_str(), colourOf[s], 0.5, 1 - colourOf[s]);
    }
    for (const std::string& s : faded)
    {
      opacityOf[s] = (rng() % 3) / 2.0; // 0, 0.5 or 1
      sel->SetOpacity(s.c_str(), opacityOf[s]);
    }
    auto t = tree();
    sel->Apply(t);
    const auto kept = leaves(t);
    vtkNew<vtkCompositeDataDisplayAttributes> attrs;
    sel->FillAttributes(t, attrs);
    int hidden = 0;
    for (const auto& [id, path] : kLeafPaths)
    {
      const std::string op = deepest(faded, path);
      const bool shown = !deepest(visible, path).empty() && (op.empty() || opacityOf[op] > 0);
      hidden += !shown;
      ASSERT_EQ(kept.count(id) > 0, shown) << path << ", trial " << trial;
      if (!shown)
        continue;
      vtkDataObject* block = kept.at(id);
      const std::string col = deepest(coloured, path);
      ASSERT_EQ(attrs->HasBlockColor(block), !col.empty()) << path;
      if (!col.empty())
      {
        EXPECT_DOUBLE_EQ(attrs->GetBlockColor(block)[0], colourOf[col]) << path;
        EXPECT_DOUBLE_EQ(attrs->GetBlockColor(block)[2], 1 - colourOf[col]) << path;
      }
      ASSERT_EQ(attrs->HasBlockOpacity(block), !op.empty()) << path;
      if (!op.empty())
        EXPECT_DOUBLE_EQ(attrs->GetBlockOpacity(block), opacityOf[op]) << path;
    }
    EXPECT_EQ(sel->GetNumberOfHiddenBlocks(), hidden) << "trial " << trial;
  }
}

TEST(vtkScanlineBlockSelection, NoSelectorHidesAllAndNonTreesPassThrough)
{
  vtkNew<vtkScanlineBlockSelection> sel;
  sel->RemoveAllSelectors();
  auto t = tree();
  sel->Apply(t);
  EXPECT_EQ(sel->GetNumberOfHiddenBlocks(), 4);
  EXPECT_TRUE(leaves(t).empty());
  auto im = leaf();
  sel->Apply(im); // a dataset is left as it is
  EXPECT_EQ(sel->GetNumberOfHiddenBlocks(), 0);
  EXPECT_EQ(im->GetNumberOfPoints(), 8);
  sel->AddSelector(nullptr); // ignored, not a crash
  sel->SetColor(nullptr, 1, 0, 0);
  sel->SetOpacity(nullptr, 0);
  sel->Apply(t);
}

TEST(vtkScanlineBlockSelection, SelectsThroughAPartitionedCollectionsAssembly)
{
  // Two partitioned datasets; the assembly groups dataset 1 under "/Root/g".
  vtkNew<vtkPartitionedDataSetCollection> pdc;
  for (unsigned k = 0; k < 2; ++k)
  {
    vtkNew<vtkPartitionedDataSet> pds;
    pds->SetPartition(0, leaf());
    pdc->SetPartitionedDataSet(k, pds);
  }
  vtkNew<vtkDataAssembly> assembly;
  assembly->Initialize();
  assembly->SetRootNodeName("Root");
  const int g = assembly->AddNode("g");
  assembly->AddDataSetIndex(g, 1);
  pdc->SetDataAssembly(assembly);
  vtkNew<vtkScanlineBlockSelection> sel;
  sel->RemoveAllSelectors();
  sel->AddSelector("/Root/g");
  sel->SetAssembly("Assembly");
  sel->Apply(pdc);
  EXPECT_EQ(sel->GetNumberOfHiddenBlocks(), 1);
  EXPECT_EQ(pdc->GetPartition(0, 0), nullptr);
  EXPECT_NE(pdc->GetPartition(1, 0), nullptr);
  sel->SetAssembly(nullptr); // back to the hierarchy
  std::ostringstream os;
  sel->Print(os);
  EXPECT_NE(os.str().find("Assembly: Hierarchy"), std::string::npos);
}
