#include "slv/SceneIndex.h"

#include <algorithm>
#include <cstring>

namespace slv
{

SceneBoxes sceneBoxes(const std::vector<const Grid*>& grids)
{
  SceneBoxes out;
  std::size_t cellBase = 0;
  for (const Grid* g : grids)
  {
    const std::size_t nt = g->faces->size();
    const std::size_t nc = g->numberOfCells();
    const std::size_t tbase = out.triangles.size();
    out.triangles.resize(tbase + nt);
    out.cells.resize(cellBase + nc);
    Face f;
    // A cell's bounds are those of its faces' vertices.
    for (std::size_t t = 0; t < nt; ++t)
    {
      if (!g->faces->face(t, f))
        continue;
      Box tri;
      for (std::uint32_t v : f.v)
        tri.add(g->points[v]);
      for (std::int32_t c : { f.cellPos, f.cellNeg })
        if (c >= 0 && static_cast<std::size_t>(c) < nc)
          out.cells[cellBase + c].add(tri);
      out.triangles[tbase + t] = tri;
    }
    cellBase += nc;
  }
  return out;
}

SceneReach::SceneReach(const std::vector<const Grid*>& grids, const SceneBoxes& boxes)
  : Grids(grids)
  , Boxes(boxes)
  , TriangleOffset(1, 0)
  , CellOffset(1, 0)
{
  for (const Grid* g : grids)
  {
    TriangleOffset.push_back(TriangleOffset.back() + g->faces->size());
    CellOffset.push_back(CellOffset.back() + g->numberOfCells());
  }
}

Box SceneReach::operator()(std::uint32_t t) const
{
  const std::size_t g =
    std::upper_bound(TriangleOffset.begin(), TriangleOffset.end(), std::size_t(t)) -
    TriangleOffset.begin() - 1;
  Box r = Boxes.triangles[t];
  Face f;
  if (g >= Grids.size() || !Grids[g]->faces->face(t - TriangleOffset[g], f))
    return r;
  const std::size_t nc = Grids[g]->numberOfCells();
  for (std::int32_t c : { f.cellPos, f.cellNeg })
    if (c >= 0 && static_cast<std::size_t>(c) < nc)
      r.add(Boxes.cells[CellOffset[g] + c]);
  return r;
}

namespace
{
/// FNV-1a over 64-bit words (not bytes: one multiply per eight bytes), with
/// a final avalanche; a digest, not a cryptographic hash.
struct Fnv1a
{
  std::uint64_t h = 1469598103934665603ull;
  void word(std::uint64_t w)
  {
    h ^= w;
    h *= 1099511628211ull;
    h ^= h >> 29;
  }
  void bytes(const void* p, std::size_t n)
  {
    const unsigned char* c = static_cast<const unsigned char*>(p);
    std::size_t k = 0;
    for (; k + 8 <= n; k += 8)
    {
      std::uint64_t w;
      std::memcpy(&w, c + k, 8);
      word(w);
    }
    std::uint64_t tail = 0;
    std::memcpy(&tail, c + k, n - k);
    word(tail ^ (std::uint64_t(n - k) << 56));
  }
  template<class T>
  void value(const T& v)
  {
    bytes(&v, sizeof(T));
  }
};
} // namespace

std::uint64_t gridSignature(const Grid& grid)
{
  Fnv1a h;
  h.value(grid.points.size());
  h.bytes(grid.points.data(), grid.points.size() * sizeof(Vec3));
  const std::size_t nt = grid.faces->size();
  h.value(nt);
  h.value(grid.numberOfCells());
  Face f;
  for (std::size_t t = 0; t < nt; ++t)
  {
    if (!grid.faces->face(t, f))
    {
      h.value(std::int32_t(-2));
      continue;
    }
    h.bytes(f.v, sizeof(f.v));
    h.value(f.cellPos);
    h.value(f.cellNeg);
  }
  return h.h;
}

} // namespace slv
