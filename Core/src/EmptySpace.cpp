#include "slv/EmptySpace.h"

#include <algorithm>
#include <cmath>
#include <limits>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace slv
{
namespace
{
/// The grid's bounds, from its points where the builder left them unknown:
/// an unknown box must not make a cell look alone.
Box boundsOf(const Grid& g)
{
  if (!g.bounds.empty())
    return g.bounds;
  Box b;
  for (const Vec3& p : g.points)
    b.add(p);
  return b;
}

/// One volume grid's faces: which to keep.
struct GridClassifier
{
  const Grid& grid;
  const TransferTable& tf;
  const std::vector<std::uint32_t>& prefix;
  std::vector<Box> others; ///< the other volume grids' bounds that meet this one's

  std::uint64_t empties = 0, transparent = 0, dropped = 0;

  /// Per cell: the range of the values its faces give crossings (point
  /// scalars), whether one was not finite, and its bounds where others
  /// meet the grid's. Then empty = transparent over the range and alone.
  std::vector<unsigned char> emptyCells()
  {
    const std::size_t nc = grid.numberOfCells();
    const float inf = std::numeric_limits<float>::infinity();
    std::vector<float> lo(nc, inf), hi(nc, -inf);
    std::vector<unsigned char> bad(nc, 0);
    std::vector<Box> boxes(others.empty() ? 0 : nc);
    const std::size_t np = grid.points.size();
    Face f;
    for (std::size_t id = 0; id < grid.faces->size(); ++id)
    {
      if (!grid.faces->face(id, f))
        continue;
      float fl = inf, fh = -inf;
      bool finite = true;
      for (std::uint32_t v : f.v)
      {
        if (v >= np)
        {
          finite = false;
          continue;
        }
        if (!grid.cellScalars)
        {
          const float s = grid.scalars[v];
          finite = finite && std::isfinite(s);
          fl = std::min(fl, s);
          fh = std::max(fh, s);
        }
      }
      for (std::int32_t c : { f.cellPos, f.cellNeg })
      {
        if (c < 0 || std::size_t(c) >= nc)
          continue;
        lo[c] = std::min(lo[c], fl);
        hi[c] = std::max(hi[c], fh);
        bad[c] = bad[c] || !finite;
        if (!boxes.empty())
          for (std::uint32_t v : f.v)
            if (v < np)
              boxes[c].add(grid.points[v]);
      }
    }
    std::vector<unsigned char> empty(nc, 0);
    for (std::size_t c = 0; c < nc; ++c)
    {
      if (bad[c])
        continue;
      double a = lo[c], b = hi[c];
      if (grid.cellScalars)
      {
        if (c >= grid.scalars.size())
          continue;
        a = b = grid.scalars[c];
      }
      else if (!(lo[c] <= hi[c]))
        continue; // no face: never crossed
      if (!EmptySpace::transparent(tf, prefix, a, b))
        continue;
      ++transparent;
      if (!boxes.empty() &&
          (boxes[c].empty() || std::any_of(others.begin(), others.end(),
                                 [&](const Box& o) { return o.overlaps(boxes[c]); })))
        continue;
      empty[c] = 1;
      ++empties;
    }
    return empty;
  }

  /// 1 per face ID to keep; empty when every face is kept.
  std::vector<unsigned char> keptFaces([[maybe_unused]] int threads)
  {
    const std::vector<unsigned char> empty = emptyCells();
    if (empties == 0)
      return {};
    const std::int64_t n = static_cast<std::int64_t>(grid.faces->size());
    std::vector<unsigned char> kept(grid.faces->size(), 1);
    std::uint64_t count = 0;
    const std::int64_t nc = static_cast<std::int64_t>(empty.size());
#ifdef _OPENMP
#pragma omp parallel for num_threads(threads) schedule(static) reduction(+ : count)
#endif
    for (std::int64_t id = 0; id < n; ++id)
    {
      Face f;
      if (!grid.faces->face(id, f))
        continue;
      const bool inside = f.cellPos >= 0 && f.cellNeg >= 0 && f.cellPos < nc && f.cellNeg < nc;
      if (inside && empty[f.cellPos] && empty[f.cellNeg])
      {
        kept[id] = 0;
        ++count;
      }
    }
    dropped = count;
    if (count == 0)
      return {};
    return kept;
  }
};
} // namespace

std::vector<std::uint32_t> EmptySpace::opaquePrefix(const TransferTable& tf)
{
  std::vector<std::uint32_t> prefix(tf.entries.size() + 1, 0);
  for (std::size_t i = 0; i < tf.entries.size(); ++i)
    prefix[i + 1] = prefix[i] + (tf.entries[i].sigma == 0 ? 0 : 1); // NaN counts as opaque
  return prefix;
}

bool EmptySpace::transparent(
  const TransferTable& tf, const std::vector<std::uint32_t>& prefix, double a, double b)
{
  const int n = static_cast<int>(tf.entries.size());
  if (n == 0 || prefix.size() != tf.entries.size() + 1 || !std::isfinite(a) || !std::isfinite(b))
    return false;
  if (a > b)
    std::swap(a, b);
  // TransferTable::lookup maps every finite scalar to entries.front() when
  // the range is empty.
  if (!(tf.hi > tf.lo))
    return tf.entries.front().sigma == 0;
  const double pad = 1e-6 * std::max(std::fabs(a), std::fabs(b));
  const double scale = (n - 1) / (tf.hi - tf.lo);
  const auto index = [&](double s)
  { return std::clamp((s - tf.lo) * scale, 0.0, double(n - 1)); }; // NaN cannot occur
  // lookup() blends entries floor(t) and floor(t) + 1; one more each side
  // absorbs the difference between its rounding and this one's.
  const int first = std::max(0, static_cast<int>(std::floor(index(a - pad))) - 1);
  const int last = std::min(n - 1, static_cast<int>(std::ceil(index(b + pad))) + 1);
  return prefix[last + 1] == prefix[first];
}

bool EmptySpace::matches(const std::vector<const Grid*>& grids) const
{
  if (grids != Grids)
    return false;
  for (std::size_t g = 0; g < grids.size(); ++g)
    if ((grids[g]->faces ? grids[g]->faces->size() : 0) != FaceCounts[g])
      return false;
  return true;
}

bool EmptySpace::update(const std::vector<const Grid*>& grids, std::uint64_t sceneVersion,
  const TransferTable& tf, int threads)
{
  const bool sameTable = tf.lo == Lo && tf.hi == Hi && tf.entries.size() == Sigma.size() &&
                         std::equal(tf.entries.begin(), tf.entries.end(), Sigma.begin(),
                           [](const TransferTable::Entry& e, float s)
                           { return e.sigma == s || (e.sigma != e.sigma && s != s); });
  if (Builds > 0 && sameTable && sceneVersion == SceneVersion && matches(grids))
    return false;
  Grids = grids;
  FaceCounts.clear();
  for (const Grid* g : grids)
    FaceCounts.push_back(g->faces ? g->faces->size() : 0);
  SceneVersion = sceneVersion;
  Lo = tf.lo;
  Hi = tf.hi;
  Sigma.clear();
  for (const TransferTable::Entry& e : tf.entries)
    Sigma.push_back(e.sigma);
  classify(grids, tf, threads);
  ++Builds;
  return true;
}

void EmptySpace::classify(
  const std::vector<const Grid*>& grids, const TransferTable& tf, int threads)
{
#ifdef _OPENMP
  if (threads <= 0)
    threads = omp_get_max_threads();
#endif
  Kept.assign(grids.size(), {});
  Cells = EmptyCells = TransparentCells = Dropped = 0;
  const std::vector<std::uint32_t> prefix = opaquePrefix(tf);
  if (prefix.back() == tf.entries.size() && !tf.entries.empty())
  {
    // Nothing in the table is transparent: no cell can be empty.
    for (const Grid* g : grids)
      Cells += g->surface ? 0 : g->numberOfCells();
    return;
  }
  std::vector<Box> bounds(grids.size());
  for (std::size_t g = 0; g < grids.size(); ++g)
    if (!grids[g]->surface)
      bounds[g] = boundsOf(*grids[g]);
  for (std::size_t g = 0; g < grids.size(); ++g)
  {
    const Grid& grid = *grids[g];
    if (grid.surface || !grid.faces)
      continue;
    Cells += grid.numberOfCells();
    GridClassifier c{ grid, tf, prefix, {} };
    for (std::size_t o = 0; o < grids.size(); ++o)
      if (o != g && !grids[o]->surface &&
          (bounds[o].empty() ? !grids[o]->points.empty() : bounds[o].overlaps(bounds[g])))
        c.others.push_back(bounds[o].empty() ? bounds[g] : bounds[o]);
    Kept[g] = c.keptFaces(threads);
    EmptyCells += c.empties;
    TransparentCells += c.transparent;
    Dropped += c.dropped;
  }
}

} // namespace slv
