// X-buckets and the per-pixel active list in depth order (thesis 3.1.2).
#pragma once

#include "ActiveTriangleList.h"
#include "Fragment.h"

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
/// The list holds each span's fragment at the pixel (depth, scalar, grid,
/// cells, span), so that a kernel reads the fragments in depth order
/// straight from it: one pass over the spans per pixel.
class SpanList
{
public:
  void clear() { Frags.clear(); }
  /// Move to pixel `i`: drop spans that ended, re-evaluate the fragments at
  /// the pixel centre, restore the order, then insert the spans starting
  /// here. With `perspective`, scalars are divided by its omega(z) (the
  /// spans interpolate s * omega).
  void advance(int i, const std::vector<Span>& spans, const std::uint32_t* startFirst,
    const std::uint32_t* startLast, const ScreenTransform* perspective);
  /// The same without restoring the depth order, for kernels that do not
  /// need it (maximum and minimum intensity).
  void advanceUnsorted(int i, const std::vector<Span>& spans, const std::uint32_t* startFirst,
    const std::uint32_t* startLast, const ScreenTransform* perspective);
  std::size_t size() const { return Frags.size(); }
  bool empty() const { return Frags.empty(); }
  /// The pixel's fragments, in depth order after advance().
  const Fragment* fragments() const { return Frags.data(); }
  /// The span of fragment k.
  std::uint32_t span(std::size_t k) const { return Frags[k].span; }

private:
  /// Drops the spans that ended before pixel i and re-evaluates the rest.
  void update(int i, const std::vector<Span>& spans, const ScreenTransform* perspective);
  /// Moves entry k down to its place among the sorted entries [0, k).
  void sink(std::size_t k, const std::vector<Span>& spans);
  /// Merges the fragments from `sorted` on (sorted among themselves) into
  /// the sorted ones before it.
  void merge(std::size_t sorted, const std::vector<Span>& spans);
  std::vector<Fragment> Frags;
  std::vector<Fragment> Scratch;
};

} // namespace slv
