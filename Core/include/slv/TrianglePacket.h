// The screen-space triangles one process sends the owner of some rows
// (sort-first rendering, SortFirst.h), and their wire format.
#pragma once

#include "slv/ScreenTransform.h"
#include "slv/Types.h"

#include <cstdint>
#include <string>
#include <vector>

namespace slv
{

/// One triangle after the vertex transform: indices into its packet's
/// vertices, the grid's index in the image's grid list, its two cells as
/// indices into the packet's cell table of that grid (-1 = outside), and the
/// depth-tie key it has in a one-process frame.
struct PacketTriangle
{
  std::uint32_t v[3];
  std::uint32_t grid;
  std::int32_t cellPos, cellNeg;
  std::uint64_t key;
};

/// The cells of one grid that a packet's triangles bound, renumbered from
/// 0: what the kernels read of a cell (its size for the finest-cell
/// priority, its scalar for cell-scalar grids, and its colour field's value
/// where the colour is a cell field of its own). Each array is empty where
/// the frame does not use it.
struct PacketCells
{
  std::uint32_t grid = 0;
  std::uint32_t count = 0;
  std::vector<float> size;   ///< count entries or none
  std::vector<float> scalar; ///< count entries or none
  std::vector<Vec3> colour;  ///< count entries or none (Grid::colourField)
};

/// Everything a band owner needs of one process's triangles for its rows:
/// no reference to the sender's grids. The per-vertex arrays are parallel;
/// `gradients` and `colours` (an attribute times omega, as FrameData's gq
/// and cq) are empty unless the frame shades or draws surfaces.
struct TrianglePacket
{
  std::vector<ScreenVertex> screen;
  std::vector<double> q; ///< scalar times omega(z)
  std::vector<Vec3> gradients;
  std::vector<Rgba> colours;
  std::vector<PacketTriangle> triangles;
  std::vector<PacketCells> cells; ///< one entry per grid with triangles here

  bool empty() const { return triangles.empty(); }
  void clear();

  /// The wire format: a versioned header, then each array as it is in
  /// memory (little-endian, as every platform ParaView runs on).
  void serialize(std::vector<unsigned char>& out) const;
  /// Reads what serialize() wrote. Any other input (truncated, corrupt,
  /// indices out of range for `grids` grids or for the packet's own
  /// arrays) returns false with `error` set, and never reads or writes
  /// out of bounds.
  bool deserialize(
    const unsigned char* data, std::size_t size, std::size_t grids, std::string& error);
};

} // namespace slv
