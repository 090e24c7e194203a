#include "SpanList.h"

#include <algorithm>
#include <cmath>

namespace slv
{

void XBuckets::build(const std::vector<Span>& spans, int width)
{
  offsets.assign(static_cast<std::size_t>(width) + 1, 0);
  for (const Span& s : spans)
    ++offsets[s.first + 1];
  for (int i = 0; i < width; ++i)
    offsets[i + 1] += offsets[i];
  order.resize(spans.size());
  std::vector<std::uint32_t>& fill = scratch;
  fill.assign(offsets.begin(), offsets.end() - 1);
  for (std::uint32_t k = 0; k < spans.size(); ++k)
    order[fill[spans[k].first]++] = k;
}

namespace
{
/// Gradients equal up to rounding: the two faces lie in one plane.
inline bool sameSlope(double a, double b)
{
  return std::abs(a - b) <= 1e-9 * (std::abs(a) + std::abs(b) + 1e-6);
}

/// Depth order; ties as documented on Span.
inline bool before(const SpanList::Entry& a, const SpanList::Entry& b, const std::vector<Span>& s)
{
  if (a.z != b.z)
    return a.z < b.z;
  const Span& sa = s[a.span];
  const Span& sb = s[b.span];
  if (!sameSlope(sa.dzdx, sb.dzdx))
    return sa.dzdx < sb.dzdx;
  if (!sameSlope(sa.dzdy, sb.dzdy))
    return sa.dzdy < sb.dzdy;
  const bool exitA = sa.cellAfter < 0, exitB = sb.cellAfter < 0;
  if (exitA != exitB)
    return exitA;
  return sa.key < sb.key;
}
} // namespace

/// Moves List[k] down to its place among the sorted List[0..k).
inline void sinkIntoPlace(
  std::vector<SpanList::Entry>& list, std::size_t k, const std::vector<Span>& spans)
{
  const SpanList::Entry e = list[k];
  for (; k > 0 && before(e, list[k - 1], spans); --k)
    list[k] = list[k - 1];
  list[k] = e;
}

void SpanList::update(int i, const std::vector<Span>& spans)
{
  const double px = i + 0.5;
  std::size_t n = 0;
  for (std::size_t k = 0; k < List.size(); ++k)
  {
    const Span& s = spans[List[k].span];
    if (s.last < i)
      continue;
    List[n].span = List[k].span;
    List[n].z = s.z0 + s.dz * (px - s.x0);
    ++n;
  }
  List.resize(n);
}

void SpanList::advance(int i, const std::vector<Span>& spans, const std::uint32_t* startFirst,
  const std::uint32_t* startLast)
{
  update(i, spans);
  // Insertion sort: the order only changes where faces cross, so the list is
  // nearly sorted and this is linear in practice.
  for (std::size_t k = 1; k < List.size(); ++k)
    sinkIntoPlace(List, k, spans);
  const double px = i + 0.5;
  for (const std::uint32_t* it = startFirst; it != startLast; ++it)
  {
    const Span& s = spans[*it];
    List.push_back({ s.z0 + s.dz * (px - s.x0), *it });
    sinkIntoPlace(List, List.size() - 1, spans);
  }
}

void SpanList::advanceUnsorted(int i, const std::vector<Span>& spans,
  const std::uint32_t* startFirst, const std::uint32_t* startLast)
{
  update(i, spans);
  const double px = i + 0.5;
  for (const std::uint32_t* it = startFirst; it != startLast; ++it)
    List.push_back({ spans[*it].z0 + spans[*it].dz * (px - spans[*it].x0), *it });
}

} // namespace slv
