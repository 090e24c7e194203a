#include "vtkScanlineBlockSource.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>

namespace
{
constexpr int kMaxBlocks = 100000;
}

vtkScanlineBlockSource::vtkScanlineBlockSource()
{
  this->SetNumberOfInputPorts(0);
}

vtkScanlineBlockSource::~vtkScanlineBlockSource() = default;

void vtkScanlineBlockSource::SetNumberOfBlockPieces(int n)
{
  n = std::clamp(n, 0, kMaxBlocks);
  if (n != static_cast<int>(this->BlockPieces.size()))
  {
    this->BlockPieces.resize(n, -1);
    this->Modified();
  }
}

void vtkScanlineBlockSource::SetBlockPiece(int block, int piece)
{
  if (block < 0 || block > kMaxBlocks)
  {
    vtkErrorMacro(
      "SetBlockPiece: block " << block << " is outside 0.." << kMaxBlocks << "; ignored.");
    return;
  }
  piece = std::max(-1, piece);
  if (block >= static_cast<int>(this->BlockPieces.size()))
    this->BlockPieces.resize(block + 1, -1);
  if (this->BlockPieces[block] != piece)
  {
    this->BlockPieces[block] = piece;
    this->Modified();
  }
}

int vtkScanlineBlockSource::GetBlockPiece(int block) const
{
  return block >= 0 && block < static_cast<int>(this->BlockPieces.size()) ? this->BlockPieces[block]
                                                                          : -1;
}

int vtkScanlineBlockSource::PieceOfBlock(int block, int pieces) const
{
  pieces = std::max(1, pieces);
  const int set = this->GetBlockPiece(block);
  return (set >= 0 ? set : std::max(0, block)) % pieces;
}

int vtkScanlineBlockSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  outputVector->GetInformationObject(0)->Set(CAN_HANDLE_PIECE_REQUEST(), 1);
  return 1;
}

bool vtkScanlineBlockSource::GeneratesBlock(vtkInformationVector* outputVector, int block) const
{
  vtkInformation* info = outputVector->GetInformationObject(0);
  int piece = 0, pieces = 1;
  if (info && info->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()))
    piece = info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER());
  if (info && info->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()))
    pieces = info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES());
  if (pieces < 1 || piece < 0 || piece >= pieces)
    return piece == 0; // no usable request: everything on the first
  return this->PieceOfBlock(block, pieces) == piece;
}

void vtkScanlineBlockSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BlockPieces:";
  for (int p : this->BlockPieces)
    os << " " << p;
  os << (this->BlockPieces.empty() ? " (round robin)\n" : "\n");
}
