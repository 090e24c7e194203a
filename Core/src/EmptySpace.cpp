#include "slv/EmptySpace.h"

#include "ThreadFailure.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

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

/// A cell's bounds in float, rounded outwards: half the memory of a Box,
/// and it still contains the cell.
struct CellBox
{
  float lo[3] = { INFINITY, INFINITY, INFINITY }, hi[3] = { -INFINITY, -INFINITY, -INFINITY };
  void add(const Vec3& p)
  {
    const double c[3] = { p.x, p.y, p.z };
    for (int a = 0; a < 3; ++a)
    {
      const float f = static_cast<float>(c[a]);
      lo[a] = std::min(lo[a], double(f) > c[a] ? std::nextafter(f, -INFINITY) : f);
      hi[a] = std::max(hi[a], double(f) < c[a] ? std::nextafter(f, INFINITY) : f);
    }
  }
  bool empty() const { return !(lo[0] <= hi[0] && lo[1] <= hi[1] && lo[2] <= hi[2]); }
  bool overlaps(const Box& b) const
  {
    for (int a = 0; a < 3; ++a)
      if (!(lo[a] <= b.hi[a] && b.lo[a] <= hi[a]))
        return false;
    return true;
  }
};

/// One volume grid's cells as its faces see them: the range of the values
/// its faces give crossings (point scalars), whether one was not finite,
/// and, where another grid's bounds meet this one's, its bounds.
struct CellTable
{
  std::vector<float> lo, hi;
  std::vector<unsigned char> bad;
  std::vector<CellBox> boxes; ///< empty unless needed
  Box all;                    ///< of the boxes

  CellTable(const Grid& grid, bool withBoxes)
  {
    const std::size_t nc = grid.numberOfCells();
    lo.assign(nc, INFINITY);
    hi.assign(nc, -INFINITY);
    bad.assign(nc, 0);
    if (withBoxes)
      boxes.assign(nc, CellBox{});
    const std::size_t np = grid.points.size();
    Face f;
    for (std::size_t id = 0; id < grid.faces->size(); ++id)
    {
      if (!grid.faces->face(id, f))
        continue;
      float fl = INFINITY, fh = -INFINITY;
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
        if (withBoxes)
          for (std::uint32_t v : f.v)
            if (v < np)
            {
              boxes[c].add(grid.points[v]);
              all.add(grid.points[v]);
            }
      }
    }
  }
};

/// Which bins of a box other grids' cells reach: a cell whose bins none
/// reached meets no other grid's cell. Binning is monotone in each
/// coordinate, so two boxes that meet share a bin; coordinates outside
/// clamp to the edge bins.
class Occupancy
{
public:
  Occupancy(const Box& box, std::size_t cells)
    : Region(box)
  {
    const double target = double(std::clamp<std::size_t>(cells, 512, std::size_t(1) << 21));
    double ext[3], volume = 1;
    int flat = 0;
    for (int a = 0; a < 3; ++a)
    {
      ext[a] = box.hi[a] - box.lo[a];
      if (ext[a] > 0)
        volume *= ext[a];
      else
        ++flat;
    }
    const double h = flat < 3 ? std::pow(volume / target, 1.0 / (3 - flat)) : 1;
    for (int a = 0; a < 3; ++a)
    {
      N[a] = ext[a] > 0 && h > 0 ? int(std::clamp(std::ceil(ext[a] / h), 1.0, 256.0)) : 1;
      Scale[a] = ext[a] > 0 ? N[a] / ext[a] : 0;
    }
    Bits.assign(std::size_t(N[0]) * N[1] * N[2], 0);
  }
  void mark(const CellBox& b)
  {
    int r[6];
    if (range(b, r))
      for (int k = r[4]; k <= r[5]; ++k)
        for (int j = r[2]; j <= r[3]; ++j)
          std::fill_n(Bits.begin() + index(r[0], j, k), r[1] - r[0] + 1, 1);
  }
  bool reached(const CellBox& b) const
  {
    int r[6];
    if (!range(b, r))
      return false;
    for (int k = r[4]; k <= r[5]; ++k)
      for (int j = r[2]; j <= r[3]; ++j)
        for (int i = r[0]; i <= r[1]; ++i)
          if (Bits[index(i, j, k)])
            return true;
    return false;
  }

private:
  std::size_t index(int i, int j, int k) const { return (std::size_t(k) * N[1] + j) * N[0] + i; }
  int bin(int a, double x) const
  {
    const double t = (x - Region.lo[a]) * Scale[a];
    return t > 0 ? int(std::min(t, double(N[a] - 1))) : 0; // NaN cannot occur
  }
  /// The bins of b, false when b misses the region (then it reaches none).
  bool range(const CellBox& b, int r[6]) const
  {
    if (b.empty() || !b.overlaps(Region))
      return false;
    for (int a = 0; a < 3; ++a)
    {
      r[2 * a] = bin(a, b.lo[a]);
      r[2 * a + 1] = bin(a, b.hi[a]);
    }
    return true;
  }

  Box Region;
  int N[3];
  double Scale[3];
  std::vector<unsigned char> Bits;
};

/// One volume grid's faces: which to keep.
struct GridClassifier
{
  const Grid& grid;
  const CellTable& cells;
  const TransferTable& tf;
  const std::vector<std::uint32_t>& prefix;
  const Occupancy* others; ///< other grids' cells over this one, or null when none meets it

  std::uint64_t empties = 0, transparent = 0, dropped = 0;

  /// Empty: transparent over its range, and alone.
  std::vector<unsigned char> emptyCells()
  {
    const std::size_t nc = grid.numberOfCells();
    std::vector<unsigned char> empty(nc, 0);
    for (std::size_t c = 0; c < nc; ++c)
    {
      if (cells.bad[c])
        continue;
      double a = cells.lo[c], b = cells.hi[c];
      if (grid.cellScalars)
      {
        if (c >= grid.scalars.size())
          continue;
        a = b = grid.scalars[c];
      }
      else if (!(a <= b))
        continue; // no face: never crossed
      if (!EmptySpace::transparent(tf, prefix, a, b))
        continue;
      ++transparent;
      if (others && (cells.boxes[c].empty() || others->reached(cells.boxes[c])))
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
    if (!grids[g]->surface && grids[g]->faces)
      bounds[g] = boundsOf(*grids[g]);
  // A grid needs cell boxes when another grid's bounds meet its own (or
  // either is unknown: then every grid is taken to meet it).
  const auto meet = [&](std::size_t a, std::size_t b)
  { return bounds[a].empty() || bounds[b].empty() || bounds[a].overlaps(bounds[b]); };
  std::vector<std::unique_ptr<CellTable>> tables(grids.size());
  std::vector<std::vector<std::size_t>> met(grids.size());
  for (std::size_t g = 0; g < grids.size(); ++g)
    if (!grids[g]->surface && grids[g]->faces)
      for (std::size_t o = 0; o < grids.size(); ++o)
        if (o != g && !grids[o]->surface && grids[o]->faces && meet(g, o))
          met[g].push_back(o);
  // Each grid's table is one serial pass over its faces; grids in parallel.
  ThreadFailure failure; // out of memory on a thread: rethrown after the loop
  const std::int64_t ng = static_cast<std::int64_t>(grids.size());
#ifdef _OPENMP
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
#endif
  for (std::int64_t g = 0; g < ng; ++g)
    if (!grids[g]->surface && grids[g]->faces && !failure.failed())
      failure.run([&] { tables[g] = std::make_unique<CellTable>(*grids[g], !met[g].empty()); });
  failure.rethrow();
  for (std::size_t g = 0; g < grids.size(); ++g)
  {
    if (!tables[g])
      continue;
    const Grid& grid = *grids[g];
    Cells += grid.numberOfCells();
    // Other grids' cells over this grid's: a cell none of them meets is
    // alone, though the grids' bounds meet.
    std::unique_ptr<Occupancy> others;
    if (!met[g].empty())
    {
      others = std::make_unique<Occupancy>(tables[g]->all, grid.numberOfCells());
      for (std::size_t o : met[g])
        for (const CellBox& b : tables[o]->boxes)
          others->mark(b);
    }
    GridClassifier c{ grid, *tables[g], tf, prefix, others.get() };
    Kept[g] = c.keptFaces(threads);
    EmptyCells += c.empties;
    TransparentCells += c.transparent;
    Dropped += c.dropped;
  }
}

} // namespace slv
