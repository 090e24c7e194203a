// X-buckets and the per-pixel active list in depth order (thesis 3.1.2).
#pragma once

#include "ActiveTriangleList.h"

#include <cstdint>
#include <vector>

namespace slv
{

/// Spans of one scan-line bucketed by their first pixel: one array plus
/// offsets, like the Y-buckets.
struct XBuckets
{
  std::vector<std::uint32_t> order;
  std::vector<std::uint32_t> offsets; ///< width + 1 entries
  void build(const std::vector<Span>& spans, int width);

private:
  std::vector<std::uint32_t> scratch;
};

/// The active X list: spans covering the current pixel, kept sorted by depth
/// (then by key) from pixel to pixel. Depth order changes only where faces
/// cross, so after updating depths an insertion sort does O(n + swaps) work:
/// the coherence the thesis gets from its linked list.
class SpanList
{
public:
  struct Entry
  {
    double z;
    std::uint32_t span;
  };

  void clear() { List.clear(); }
  /// Move to pixel `i`: drop spans that ended, re-evaluate depths at the
  /// pixel centre, restore the order, then insert the spans starting here.
  void advance(int i, const std::vector<Span>& spans, const std::uint32_t* startFirst,
    const std::uint32_t* startLast);
  /// The same without restoring the depth order, for kernels that do not
  /// need it (maximum and minimum intensity).
  void advanceUnsorted(int i, const std::vector<Span>& spans, const std::uint32_t* startFirst,
    const std::uint32_t* startLast);
  const std::vector<Entry>& entries() const { return List; }
  bool empty() const { return List.empty(); }

private:
  /// Drops the spans that ended before pixel i and re-evaluates the depths.
  void update(int i, const std::vector<Span>& spans);
  std::vector<Entry> List;
};

} // namespace slv
