// Exact empty-space skipping (beyond the thesis): the faces a ray can cross
// only where the transfer function shows nothing.
#pragma once

#include "slv/Grid.h"
#include "slv/TransferTable.h"

#include <cstdint>
#include <vector>

namespace slv
{

/// Which faces of a scene a frame may leave out under one transfer function,
/// with the image unchanged bit for bit.
///
/// A cell is *empty* when the table's extinction is zero at every scalar its
/// faces can give a crossing (the range of its faces' vertex values, or its
/// cell value), widened by a table entry each side and by a relative 1e-6 so
/// that the rounding of a crossing's interpolated value cannot reach an entry
/// that is not zero. A segment through an empty cell then composites zero
/// opacity and zero colour exactly (3.1.6: 1 - exp(-0 L) = 0; pre-integrated
/// pieces of zero depth likewise), and so does the segment a ray crosses
/// through a run of empty cells whose shared faces are gone: its end values
/// lie in the union of their ranges, one interval because neighbours share
/// vertices.
///
/// A face is *dropped* when both its sides are empty cells of its grid that
/// are also *alone*: their bounds meet the bounds of no other volume grid's
/// cells (tested through a grid of bins over the cell's own grid, which can
/// only say "meets" too often). Then no other grid's value enters the
/// integral there (an overlap policy mixes grids only where several are
/// inside), and no other grid's crossing falls between the faces that
/// remain. That is also why a cell another grid's cells meet keeps its
/// faces under every policy, Sum and Priority included: a crossing of this
/// grid splits the other grid's interval there, and a split interval is
/// integrated differently (not only rounded differently). Boundary faces (one side -1) always stay,
/// so each grid's inside/outside state (3.1.5) changes exactly where it did;
/// the near plane's caps are made from every cut face (NearClip.h), dropped
/// or not. Embedded surfaces never make a cell less alone: they are
/// composited at their depth, where the volume around them adds zero.
///
/// It holds only under Composite blending: the other blend modes read the
/// scalar itself at every crossing (Kernels.h: Renderer applies it there).
/// Built once per scene and transfer function (classify() is linear in the
/// triangles), not per frame: update() rebuilds only when either changed.
class EmptySpace
{
public:
  /// Rebuilds when `grids` (pointers, order and face counts), `sceneVersion`
  /// (the caller's count of scene builds: the same pointers may name new
  /// grids) or the table's range and extinctions differ from the last
  /// build's. Returns true when it rebuilt. `threads` 0: all OpenMP offers.
  bool update(const std::vector<const Grid*>& grids, std::uint64_t sceneVersion,
    const TransferTable& tf, int threads);

  /// Are these the grids it was built for (pointers, order, face counts)?
  /// Renderer applies it only then.
  bool matches(const std::vector<const Grid*>& grids) const;
  /// Grid g's faces: 1 kept, 0 dropped; null when every face is kept.
  const std::vector<unsigned char>* kept(std::size_t g) const
  {
    return g < Kept.size() && !Kept[g].empty() ? &Kept[g] : nullptr;
  }

  /// Statistics of the last build: volume cells, the empty ones, the
  /// triangles dropped, and how many builds there were.
  std::uint64_t cells() const { return Cells; }
  std::uint64_t emptyCells() const { return EmptyCells; }
  /// Cells transparent over their range, alone or not (emptyCells() and
  /// those another grid's bounds meet).
  std::uint64_t transparentCells() const { return TransparentCells; }
  std::uint64_t droppedTriangles() const { return Dropped; }
  int builds() const { return Builds; }

  /// Is the table's extinction zero at every scalar in [a, b], with the
  /// margins above? False when a or b is not finite.
  static bool transparent(
    const TransferTable& tf, const std::vector<std::uint32_t>& opaquePrefix, double a, double b);
  /// opaquePrefix[i]: the entries before i whose extinction is not zero.
  static std::vector<std::uint32_t> opaquePrefix(const TransferTable& tf);

private:
  void classify(const std::vector<const Grid*>& grids, const TransferTable& tf, int threads);

  std::vector<const Grid*> Grids;
  std::vector<std::size_t> FaceCounts;
  std::uint64_t SceneVersion = 0;
  double Lo = 0, Hi = 0;
  std::vector<float> Sigma;
  std::vector<std::vector<unsigned char>> Kept;
  std::uint64_t Cells = 0, EmptyCells = 0, TransparentCells = 0, Dropped = 0;
  int Builds = 0;
};

} // namespace slv
