// What every process must know of every grid, its own or not (sort-first
// rendering over several processes, SortFirst.h).
#pragma once

#include "slv/Box.h"
#include "slv/Grid.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace slv
{

/// The properties of a grid that decide a frame's kernel and what each
/// vertex carries (Kernels.h): the same on every process, so that the
/// processes that render the bands of one image all choose alike, whether
/// they hold the grid or not. A few dozen bytes, exchanged once per dataset.
struct GridSummary
{
  std::string name;
  Box bounds;                  ///< of the points (empty: no points)
  bool cellScalars = false;    ///< the scalars are per cell
  bool gradients = false;      ///< point gradients for every point (shading)
  bool surface = false;        ///< an embedded surface (Grid::surface)
  bool surfaceVisible = false; ///< ... that can show (Surface::visible)
  /// Where a volume's colour comes from (Grid::colourSource; Scalars
  /// without a colour field).
  ColourSource colourSource = ColourSource::Scalars;
  bool nanCells = false; ///< Grid::nanCells
};

/// The summary of a grid held here.
GridSummary summarize(const Grid& g);

/// A grid with no points and no triangles, with the name, bounds, cell
/// scalar flag and surface flag of `s`. In the frame of a process that does
/// not hold grid g, it keeps g's place, so that grid indices (and the
/// depth-tie keys made from them) are the same on every process. Its own
/// summary is not `s` (it has no gradients): pass the holders' summaries.
std::unique_ptr<Grid> placeholderGrid(const GridSummary& s);

std::vector<GridSummary> summarize(const std::vector<const Grid*>& grids);

/// What one process tells the others of its grids, once per scene: each
/// grid's summary and key (its place in the whole scene, e.g. input port
/// and flat block index, the same on every process), and the bounds of its
/// scene (the finite points of all its grids; empty without any).
struct ProcessGrids
{
  std::vector<GridSummary> grids;
  std::vector<std::uint64_t> keys; ///< parallel to grids
  Box bounds;

  void serialize(std::vector<unsigned char>& out) const;
  /// Reads what serialize() wrote; anything else gives false and `error`,
  /// and never reads out of bounds.
  bool deserialize(const unsigned char* data, std::size_t size, std::string& error);
};

/// The image's grid list, from every process's own: ordered by key, then
/// by process (a block split over processes keeps one grid per piece). This
/// is the order of a one-process frame over the same blocks.
struct GridList
{
  std::vector<GridSummary> summaries;
  std::vector<int> process;       ///< the process that holds each grid
  std::vector<std::size_t> local; ///< its index in that process's list
  Box bounds;                     ///< of all processes' scenes
};
GridList mergeGridLists(const std::vector<ProcessGrids>& perProcess);

} // namespace slv
