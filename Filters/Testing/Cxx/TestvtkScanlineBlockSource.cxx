// Tests of vtkScanlineBlockSource, through its two sources: which process
// (piece) generates which block. No render window.
#include "vtkScanlineOverlapSource.h"
#include "vtkScanlineShuttleSource.h"

#include "ScanlineTestUtil.h"

#include "vtkCompositeDataSet.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <gtest/gtest.h>

#include <sstream>
#include <vector>

namespace
{
/// Which blocks piece `piece` of `pieces` holds (1: generated, 0: null),
/// checking every block keeps its name.
std::vector<int> held(vtkScanlineBlockSource* src, int piece, int pieces)
{
  src->UpdatePiece(piece, pieces, 0);
  auto* out = vtkMultiBlockDataSet::SafeDownCast(src->GetOutputDataObject(0));
  std::vector<int> h;
  if (!out)
    return h;
  for (unsigned b = 0; b < out->GetNumberOfBlocks(); ++b)
  {
    EXPECT_TRUE(out->HasMetaData(b) && out->GetMetaData(b)->Has(vtkCompositeDataSet::NAME()))
      << "block " << b << " of piece " << piece;
    h.push_back(out->GetBlock(b) != nullptr ? 1 : 0);
  }
  return h;
}
} // namespace

TEST(vtkScanlineBlockSource, RoundRobinByDefault)
{
  vtkNew<vtkScanlineOverlapSource> src;
  src->SetResolution(4);
  EXPECT_EQ(held(src, 0, 1), (std::vector<int>{ 1, 1, 1 }));
  EXPECT_EQ(held(src, 0, 2), (std::vector<int>{ 1, 0, 1 }));
  EXPECT_EQ(held(src, 1, 2), (std::vector<int>{ 0, 1, 0 }));
  // More pieces than blocks: the last one holds nothing.
  EXPECT_EQ(held(src, 3, 4), (std::vector<int>{ 0, 0, 0 }));

  vtkNew<vtkScanlineShuttleSource> shuttle;
  shuttle->SetScale(0.1);
  const std::vector<int> a = held(shuttle, 0, 2), b = held(shuttle, 1, 2);
  ASSERT_EQ(a.size(), 9u);
  for (int g = 0; g < 9; ++g)
    EXPECT_EQ(a[g] + b[g], 1) << "block " << g << " on exactly one of two pieces";
}

TEST(vtkScanlineBlockSource, ChosenPiecesAndBadInput)
{
  vtkNew<vtkScanlineOverlapSource> src;
  src->SetResolution(4);
  // Blocks 0 and 2 on piece 0, block 1 on piece 2: piece 1 holds nothing.
  src->SetBlockPiece(0, 0);
  src->SetBlockPiece(1, 2);
  src->SetBlockPiece(2, 0);
  EXPECT_EQ(src->GetNumberOfBlockPieces(), 3);
  EXPECT_EQ(held(src, 0, 3), (std::vector<int>{ 1, 0, 1 }));
  EXPECT_EQ(held(src, 1, 3), (std::vector<int>{ 0, 0, 0 }));
  EXPECT_EQ(held(src, 2, 3), (std::vector<int>{ 0, 1, 0 }));
  // Pieces wrap modulo the number of pieces; one piece holds all.
  EXPECT_EQ(held(src, 0, 2), (std::vector<int>{ 1, 1, 1 }));
  EXPECT_EQ(held(src, 0, 1), (std::vector<int>{ 1, 1, 1 }));
  EXPECT_EQ(src->PieceOfBlock(1, 2), 0);

  vtkNew<slvt::MessageCounter> messages;
  src->AddObserver(vtkCommand::ErrorEvent, messages);
  src->SetBlockPiece(-4, 1);
  src->SetBlockPiece(1000000, 1);
  EXPECT_EQ(messages->errors, 2);
  EXPECT_EQ(src->GetNumberOfBlockPieces(), 3);
  src->SetBlockPiece(1, -7); // below -1: round robin
  EXPECT_EQ(src->GetBlockPiece(1), -1);
  EXPECT_EQ(src->GetBlockPiece(99), -1);
  src->SetNumberOfBlockPieces(-3);
  EXPECT_EQ(src->GetNumberOfBlockPieces(), 0);
  EXPECT_EQ(held(src, 1, 2), (std::vector<int>{ 0, 1, 0 }));
  std::ostringstream os;
  src->Print(os);
  EXPECT_NE(os.str().find("BlockPieces"), std::string::npos);
}
