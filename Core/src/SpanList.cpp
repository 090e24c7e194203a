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
inline bool before(double za, const Span& sa, double zb, const Span& sb)
{
  if (za != zb)
    return za < zb;
  if (!sameSlope(sa.dzdx, sb.dzdx))
    return sa.dzdx < sb.dzdx;
  if (!sameSlope(sa.dzdy, sb.dzdy))
    return sa.dzdy < sb.dzdy;
  const bool exitA = sa.cellAfter < 0, exitB = sb.cellAfter < 0;
  if (exitA != exitB)
    return exitA;
  return sa.key < sb.key;
}

/// Span s's fragment at pixel point px: depth and s * omega are affine
/// along the span, taken from its left end (never accumulated).
inline Fragment fragmentAt(const Span& s, double px, const ScreenTransform* perspective)
{
  Fragment f;
  f.z = s.z0 + s.dz * (px - s.x0);
  f.s = s.q0 + s.dq * (px - s.x0);
  if (perspective)
    f.s /= perspective->omega(f.z);
  f.grid = s.grid;
  f.cellAfter = s.cellAfter;
  f.cellBefore = s.cellBefore;
  return f;
}
} // namespace

void SpanList::sink(std::size_t k, const std::vector<Span>& spans)
{
  const Fragment f = Frags[k];
  const std::uint32_t id = Ids[k];
  const Span& s = spans[id];
  for (; k > 0 && before(f.z, s, Frags[k - 1].z, spans[Ids[k - 1]]); --k)
  {
    Frags[k] = Frags[k - 1];
    Ids[k] = Ids[k - 1];
  }
  Frags[k] = f;
  Ids[k] = id;
}

void SpanList::update(int i, const std::vector<Span>& spans, const ScreenTransform* perspective)
{
  const double px = i + 0.5;
  std::size_t n = 0;
  for (std::size_t k = 0; k < Ids.size(); ++k)
  {
    const Span& s = spans[Ids[k]];
    if (s.last < i)
      continue;
    Ids[n] = Ids[k];
    Frags[n] = fragmentAt(s, px, perspective);
    ++n;
  }
  Ids.resize(n);
  Frags.resize(n);
}

void SpanList::append(
  std::uint32_t id, const Span& s, double px, const ScreenTransform* perspective)
{
  Ids.push_back(id);
  Frags.push_back(fragmentAt(s, px, perspective));
}

void SpanList::advance(int i, const std::vector<Span>& spans, const std::uint32_t* startFirst,
  const std::uint32_t* startLast, const ScreenTransform* perspective)
{
  update(i, spans, perspective);
  // Insertion sort: the order only changes where faces cross, so the list is
  // nearly sorted and this is linear in practice.
  for (std::size_t k = 1; k < Ids.size(); ++k)
    if (Frags[k].z <= Frags[k - 1].z) // else already in place
      sink(k, spans);
  const double px = i + 0.5;
  for (const std::uint32_t* it = startFirst; it != startLast; ++it)
  {
    append(*it, spans[*it], px, perspective);
    sink(Ids.size() - 1, spans);
  }
}

void SpanList::advanceUnsorted(int i, const std::vector<Span>& spans,
  const std::uint32_t* startFirst, const std::uint32_t* startLast,
  const ScreenTransform* perspective)
{
  update(i, spans, perspective);
  const double px = i + 0.5;
  for (const std::uint32_t* it = startFirst; it != startLast; ++it)
    append(*it, spans[*it], px, perspective);
}

} // namespace slv
