/**
 * @class   vtkScanlineBlockSource
 * @brief   A multiblock source whose blocks are generated on the processes
 *          of a parallel run, block by block (the demo and shuttle sources).
 *
 * Under a parallel pipeline (pvbatch or pvserver on MPI) each process asks
 * for its piece: UPDATE_PIECE_NUMBER of UPDATE_NUMBER_OF_PIECES. The output
 * keeps every block's place and name on every process, and only the
 * process whose piece owns a block generates it (the others hold a null
 * block there), so the blocks are spread over the processes without any
 * data moving.
 *
 * Block b belongs to piece GetBlockPiece(b) modulo the number of pieces
 * when that is set (>= 0), else to piece b modulo the number of pieces
 * (round robin, the default). With one piece every block is generated.
 * SetBlockPiece puts chosen blocks on chosen processes, e.g. overlapping
 * blocks on different ones, or none on some.
 */
#ifndef vtkScanlineBlockSource_h
#define vtkScanlineBlockSource_h

#include "ScanlineVolumeFiltersModule.h" // For export macro
#include "vtkMultiBlockDataSetAlgorithm.h"

#include <vector> // For std::vector

class SCANLINEVOLUMEFILTERS_EXPORT vtkScanlineBlockSource : public vtkMultiBlockDataSetAlgorithm
{
public:
  vtkTypeMacro(vtkScanlineBlockSource, vtkMultiBlockDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The piece that generates block `block` (>= 0; -1, the default: round
   * robin). SetNumberOfBlockPieces sizes the list (new entries -1, range
   * 0..100000); SetBlockPiece grows it as needed (blocks 0..100000; pieces
   * below -1 are taken as -1). GetBlockPiece of a block beyond the list is -1.
   */
  void SetNumberOfBlockPieces(int n);
  int GetNumberOfBlockPieces() const { return static_cast<int>(this->BlockPieces.size()); }
  void SetBlockPiece(int block, int piece);
  int GetBlockPiece(int block) const;
  ///@}

  /**
   * The piece of `pieces` (>= 1) that generates block `block`.
   */
  int PieceOfBlock(int block, int pieces) const;

protected:
  vtkScanlineBlockSource();
  ~vtkScanlineBlockSource() override;

  /// Declares that this source can produce pieces (CAN_HANDLE_PIECE_REQUEST).
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// Does this request's piece generate block `block`?
  bool GeneratesBlock(vtkInformationVector* outputVector, int block) const;

private:
  vtkScanlineBlockSource(const vtkScanlineBlockSource&) = delete;
  void operator=(const vtkScanlineBlockSource&) = delete;

  std::vector<int> BlockPieces;
};

#endif
