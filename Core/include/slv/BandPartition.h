// Which process renders which rows of the image (sort-first, SortFirst.h).
#pragma once

#include <vector>

namespace slv
{

/// Contiguous row ranges, one per process, in whole scan-line bands (the
/// renderer's unit of work, YBuckets::kBandLines rows): process p owns rows
/// [first[p], first[p + 1]). A process may own none.
struct BandPartition
{
  std::vector<int> first; ///< processes + 1 entries, from 0 to the image height

  int processes() const { return static_cast<int>(first.size()) - 1; }
  int height() const { return first.empty() ? 0 : first.back(); }
  /// The process that owns row `line` (in [0, height())).
  int owner(int line) const;

  /// The same number of bands for each process (the first frame's split).
  static BandPartition even(int height, int processes);
  /// Bands split so that each process gets about the same share of
  /// `bandCost` (seconds per band of the whole image, e.g. last frame's
  /// RenderStats::bandSeconds gathered from every process). Costs that are
  /// not finite and positive count as zero; without any cost: even().
  static BandPartition balanced(int height, int processes, const std::vector<double>& bandCost);
};

} // namespace slv
