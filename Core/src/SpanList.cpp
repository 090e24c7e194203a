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
inline bool before(const Fragment& a, const Fragment& b, const std::vector<Span>& spans)
{
  if (a.z != b.z)
    return a.z < b.z;
  const Span& sa = spans[a.span];
  const Span& sb = spans[b.span];
  if (!sameSlope(sa.dzdx, sb.dzdx))
    return sa.dzdx < sb.dzdx;
  if (!sameSlope(sa.dzdy, sb.dzdy))
    return sa.dzdy < sb.dzdy;
  const bool exitA = sa.cellAfter < 0, exitB = sb.cellAfter < 0;
  if (exitA != exitB)
    return exitA;
  return sa.key < sb.key;
}

/// Span `id`'s fragment at pixel point px: depth and s * omega are affine
/// along the span, taken from its left end (never accumulated).
inline Fragment fragmentAt(
  std::uint32_t id, const Span& s, double px, const ScreenTransform* perspective)
{
  Fragment f;
  f.z = s.z0 + s.dz * (px - s.x0);
  f.s = s.q0 + s.dq * (px - s.x0);
  if (perspective)
    f.s /= perspective->omega(f.z);
  f.grid = s.grid;
  f.cellAfter = s.cellAfter;
  f.cellBefore = s.cellBefore;
  f.span = id;
  return f;
}
} // namespace

void SpanList::sink(std::size_t k, const std::vector<Span>& spans)
{
  const Fragment f = Frags[k];
  for (; k > 0 && before(f, Frags[k - 1], spans); --k)
    Frags[k] = Frags[k - 1];
  Frags[k] = f;
}

void SpanList::merge(std::size_t sorted, const std::vector<Span>& spans)
{
  // From the back: each new fragment finds its place among the old ones by
  // binary search, and the old ones behind it move up in one block. With
  // small triangles (the shuttle's) a span starts at nearly every pixel of a
  // long list; walking it one comparison at a time made this list's upkeep
  // the largest cost of a frame (the profile in the anchors report in
  // Testing/Benchmarks).
  const auto cmp = [&](const Fragment& a, const Fragment& b) { return before(a, b, spans); };
  if (sorted + 1 == Frags.size()) // one new span: the common case
  {
    const Fragment f = Frags.back();
    const std::size_t pos =
      std::upper_bound(Frags.begin(), Frags.begin() + sorted, f, cmp) - Frags.begin();
    std::move_backward(Frags.begin() + pos, Frags.begin() + sorted, Frags.end());
    Frags[pos] = f;
    return;
  }
  Scratch.assign(Frags.begin() + sorted, Frags.end());
  // Equal ones (never for distinct keys) keep their bucket order, as if
  // inserted one by one; and go behind equal old ones (upper_bound).
  std::sort(Scratch.begin(), Scratch.end(),
    [&](const Fragment& a, const Fragment& b)
    { return before(a, b, spans) || (!before(b, a, spans) && a.span < b.span); });
  std::size_t end = sorted; // old fragments [0, end) not yet placed
  for (std::size_t j = Scratch.size(); j-- > 0;)
  {
    const std::size_t pos =
      std::upper_bound(Frags.begin(), Frags.begin() + end, Scratch[j], cmp) - Frags.begin();
    std::move_backward(Frags.begin() + pos, Frags.begin() + end, Frags.begin() + end + j + 1);
    Frags[pos + j] = Scratch[j];
    end = pos;
  }
}

void SpanList::update(int i, const std::vector<Span>& spans, const ScreenTransform* perspective)
{
  const double px = i + 0.5;
  std::size_t n = 0;
  for (std::size_t k = 0; k < Frags.size(); ++k)
  {
    const std::uint32_t id = Frags[k].span;
    const Span& s = spans[id];
    if (s.last < i)
      continue;
    Frags[n++] = fragmentAt(id, s, px, perspective);
  }
  Frags.resize(n);
}

void SpanList::advance(int i, const std::vector<Span>& spans, const std::uint32_t* startFirst,
  const std::uint32_t* startLast, const ScreenTransform* perspective)
{
  update(i, spans, perspective);
  // Insertion sort: the order only changes where faces cross, so the list is
  // nearly sorted and this is linear in practice.
  for (std::size_t k = 1; k < Frags.size(); ++k)
    if (Frags[k].z <= Frags[k - 1].z) // else already in place
      sink(k, spans);
  if (startFirst == startLast)
    return;
  const std::size_t sorted = Frags.size();
  const double px = i + 0.5;
  for (const std::uint32_t* it = startFirst; it != startLast; ++it)
    Frags.push_back(fragmentAt(*it, spans[*it], px, perspective));
  merge(sorted, spans);
}

void SpanList::advanceUnsorted(int i, const std::vector<Span>& spans,
  const std::uint32_t* startFirst, const std::uint32_t* startLast,
  const ScreenTransform* perspective)
{
  update(i, spans, perspective);
  const double px = i + 0.5;
  for (const std::uint32_t* it = startFirst; it != startLast; ++it)
    Frags.push_back(fragmentAt(*it, spans[*it], px, perspective));
}

} // namespace slv
