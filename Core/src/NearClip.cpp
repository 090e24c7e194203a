#include "NearClip.h"

#include "ThreadFailure.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <vector>

namespace slv
{
namespace
{
double cross2(const ScreenVertex& o, const ScreenVertex& a, const ScreenVertex& b)
{
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

/// One side of a cap: the cut of one face through one cell.
struct CapSide
{
  std::uint32_t grid;
  std::int32_t cell;
  std::uint32_t a, b; ///< cut vertices
};

/// The vertices and triangles one frame's clip adds.
class Clipper
{
public:
  Clipper(const ScreenTransform& xf, const FrameData& frame)
    : Xf(xf)
    , Frame(frame)
    , Base(static_cast<std::uint32_t>(frame.vertexOffset.back()))
  {
  }

  /// The vertex where edge (a, b) of grid g meets the plane.
  std::uint32_t cut(std::uint32_t g, std::uint32_t a, std::uint32_t b)
  {
    if (b < a)
      std::swap(a, b); // index order: the same point from every face on the edge
    const std::uint64_t key = (std::uint64_t(a) << 32) | b;
    const auto found = Cuts.find(key);
    if (found != Cuts.end())
      return found->second;
    const Grid& grid = *Frame.grids[g];
    const std::size_t la = a - Frame.vertexOffset[g], lb = b - Frame.vertexOffset[g];
    const Vec3& pa = grid.points[la];
    const Vec3& pb = grid.points[lb];
    const double za = Xf.viewDepth(pa), zb = Xf.viewDepth(pb);
    // One end is beyond the plane and one is not, so za != zb and t is in [0, 1].
    const double t = std::clamp((za - Xf.nearLimit()) / (za - zb), 0.0, 1.0);
    const Vec3 p = pa + t * (pb - pa);
    double s = 0;
    if (!grid.cellScalars)
      s = grid.scalars[la] + t * (double(grid.scalars[lb]) - grid.scalars[la]);
    Vec3 grad{ 0, 0, 0 };
    if (grid.gradients.size() == grid.points.size())
      grad = grid.gradients[la] + t * (grid.gradients[lb] - grid.gradients[la]);
    // A surface's lit colour is linear along the edge in world space, as
    // its interpolation over the face is.
    Rgba lit{};
    if (Frame.lit)
      lit = Frame.lit[a] + t * (Frame.lit[b] - Frame.lit[a]);
    return add(p, s, grad, key, lit);
  }

  /// A vertex on the plane; key 0 = not shared (a cap centre, which bounds a
  /// cell: no surface colour).
  std::uint32_t add(
    const Vec3& p, double s, const Vec3& grad, std::uint64_t key = 0, const Rgba& lit = {})
  {
    const std::uint32_t index = Base + static_cast<std::uint32_t>(Screen.size());
    const ScreenVertex sv = Xf.projectOnNearPlane(p);
    // A near plane absurdly close to the eye can put a cut point beyond
    // double range; the pieces using it are dropped.
    Finite.push_back(std::isfinite(sv.x) && std::isfinite(sv.y) && std::isfinite(sv.z));
    Screen.push_back(sv);
    Q.push_back(s * Xf.omega(sv.z));
    G.push_back(Xf.omega(sv.z) * grad);
    Lit.push_back(lit);
    CQ.push_back(Xf.omega(sv.z) * lit);
    World.push_back(p);
    Scalar.push_back(s);
    Gradient.push_back(grad);
    if (key)
      Cuts.emplace(key, index);
    return index;
  }

  const ScreenVertex& screen(std::uint32_t v) const
  {
    return v >= Base ? Screen[v - Base] : Frame.screen[v];
  }
  const Vec3& world(std::uint32_t v) const { return World[v - Base]; }
  double scalar(std::uint32_t v) const { return Scalar[v - Base]; }
  const Vec3& gradient(std::uint32_t v) const { return Gradient[v - Base]; }
  /// Are the screen coordinates of all three finite?
  bool finite(const std::uint32_t v[3]) const
  {
    for (int k = 0; k < 3; ++k)
      if (v[k] >= Base && !Finite[v[k] - Base])
        return false;
    return true;
  }

  std::vector<ScreenVertex> Screen;
  std::vector<double> Q;
  std::vector<Vec3> G;       ///< gradient times omega, as FrameData::gq
  std::vector<Rgba> Lit, CQ; ///< as FrameData::lit and cq

private:
  const ScreenTransform& Xf;
  const FrameData& Frame;
  const std::uint32_t Base;
  std::vector<Vec3> World;
  std::vector<double> Scalar;
  std::vector<Vec3> Gradient;
  std::vector<bool> Finite;
  std::unordered_map<std::uint64_t, std::uint32_t> Cuts;
};

/// The grid faces with vertices on both sides of the plane, in ID order.
std::vector<std::uint32_t> crossingFaces(const FrameData& frame, [[maybe_unused]] int threads)
{
  const std::size_t total = frame.triangleOffset.back();
  const int nt = std::max(1, threads);
  std::vector<std::vector<std::uint32_t>> found(nt);
  ThreadFailure failure; // a push_back out of memory: rethrown after the region
#ifdef _OPENMP
#pragma omp parallel for num_threads(nt) schedule(static, 1)
#endif
  for (int p = 0; p < nt; ++p)
    failure.run(
      [&]
      {
        // Contiguous ranges, concatenated in order: the same list for any count.
        const std::size_t lo = total * p / nt, hi = total * (p + 1) / nt;
        std::uint32_t g = 0;
        FrameTriangle f;
        for (std::size_t t = lo; t < hi; ++t)
        {
          while (frame.triangleOffset[g + 1] <= t)
            ++g;
          if (!frame.gridTriangle(g, t, f))
            continue;
          const int beyond =
            frame.projected[f.v[0]] + frame.projected[f.v[1]] + frame.projected[f.v[2]];
          if (beyond == 1 || beyond == 2)
            found[p].push_back(static_cast<std::uint32_t>(t));
        }
      });
  failure.rethrow();
  std::vector<std::uint32_t> all;
  for (const auto& v : found)
    all.insert(all.end(), v.begin(), v.end());
  return all;
}

std::uint64_t clipKey(std::uint32_t grid, std::size_t serial)
{
  return (std::uint64_t(grid) << 40) | (std::uint64_t(1) << 39) | serial;
}
} // namespace

std::uint64_t clipAtNearPlane(const ScreenTransform& xf, int threads, FrameData& frame)
{
  const std::vector<std::uint32_t> crossing = crossingFaces(frame, threads);
  if (crossing.empty())
    return 0;
  Clipper clip(xf, frame);
  std::vector<CapSide> sides;
  for (std::uint32_t id : crossing)
  {
    FrameTriangle f{};
    const std::uint32_t g = frame.gridOf(id);
    frame.gridTriangle(g, id, f); // true: crossingFaces() found it
    // The part beyond the plane, in the face's winding: 3 or 4 vertices.
    std::uint32_t poly[4], cuts[2];
    int n = 0, nc = 0;
    for (int k = 0; k < 3; ++k)
    {
      const std::uint32_t a = f.v[k], b = f.v[(k + 1) % 3];
      if (frame.projected[a])
        poly[n++] = a;
      if (frame.projected[a] != frame.projected[b])
        poly[n++] = cuts[nc++] = clip.cut(g, a, b);
    }
    const bool kept = frame.selected.empty() || frame.selected[id];
    for (int k = 1; kept && k + 1 < n; ++k)
    {
      const std::uint32_t tri[3] = { poly[0], poly[k], poly[k + 1] };
      if (clip.finite(tri))
        frame.clipped.push_back({ { tri[0], tri[1], tri[2] }, g, f.cellPos, f.cellNeg,
          clipKey(g, frame.clipped.size()) });
    }
    for (std::int32_t cell : { f.cellPos, f.cellNeg })
      if (cell >= 0)
        sides.push_back({ g, cell, cuts[0], cuts[1] });
  }

  // Caps, cell by cell; the stable sort keeps the face order within a cell.
  std::stable_sort(sides.begin(), sides.end(),
    [](const CapSide& a, const CapSide& b)
    { return a.grid != b.grid ? a.grid < b.grid : a.cell < b.cell; });
  for (std::size_t i = 0; i < sides.size();)
  {
    std::size_t j = i;
    Vec3 sum{ 0, 0, 0 }, sumG{ 0, 0, 0 };
    double sumS = 0;
    for (; j < sides.size() && sides[j].grid == sides[i].grid && sides[j].cell == sides[i].cell;
         ++j)
    {
      sum = sum + clip.world(sides[j].a) + clip.world(sides[j].b);
      sumS += clip.scalar(sides[j].a) + clip.scalar(sides[j].b);
      sumG = sumG + clip.gradient(sides[j].a) + clip.gradient(sides[j].b);
    }
    const double w = 1.0 / (2.0 * double(j - i));
    const std::uint32_t centre = clip.add(w * sum, w * sumS, w * sumG);
    for (; i < j; ++i)
    {
      std::uint32_t a = sides[i].a, b = sides[i].b;
      const std::uint32_t tri[3] = { centre, a, b };
      if (!clip.finite(tri))
        continue;
      const double area = cross2(clip.screen(centre), clip.screen(a), clip.screen(b));
      if (area == 0)
        continue;
      if (area < 0)
        std::swap(a, b);
      // Counter-clockwise: seen from the front, the ray enters the cell here.
      frame.clipped.push_back({ { centre, a, b }, sides[i].grid, -1, sides[i].cell,
        clipKey(sides[i].grid, frame.clipped.size()) });
    }
  }

  // Append the new vertices to the frame's arrays.
  const std::size_t nv = frame.vertexOffset.back(), added = clip.Screen.size();
  std::unique_ptr<ScreenVertex[]> screen(new ScreenVertex[nv + added]);
  std::unique_ptr<double[]> q(new double[nv + added]);
  std::unique_ptr<unsigned char[]> projected(new unsigned char[nv + added]);
  std::copy(frame.screen.get(), frame.screen.get() + nv, screen.get());
  std::copy(frame.q.get(), frame.q.get() + nv, q.get());
  std::copy(frame.projected.get(), frame.projected.get() + nv, projected.get());
  std::copy(clip.Screen.begin(), clip.Screen.end(), screen.get() + nv);
  std::copy(clip.Q.begin(), clip.Q.end(), q.get() + nv);
  std::fill(projected.get() + nv, projected.get() + nv + added, 1);
  if (frame.gq)
  {
    std::unique_ptr<Vec3[]> gq(new Vec3[nv + added]);
    std::copy(frame.gq.get(), frame.gq.get() + nv, gq.get());
    std::copy(clip.G.begin(), clip.G.end(), gq.get() + nv);
    frame.gq = std::move(gq);
  }
  if (frame.lit)
  {
    std::unique_ptr<Rgba[]> lit(new Rgba[nv + added]), cq(new Rgba[nv + added]);
    std::copy(frame.lit.get(), frame.lit.get() + nv, lit.get());
    std::copy(frame.cq.get(), frame.cq.get() + nv, cq.get());
    std::copy(clip.Lit.begin(), clip.Lit.end(), lit.get() + nv);
    std::copy(clip.CQ.begin(), clip.CQ.end(), cq.get() + nv);
    frame.lit = std::move(lit);
    frame.cq = std::move(cq);
  }
  frame.vertices = nv + added;
  frame.screen = std::move(screen);
  frame.q = std::move(q);
  frame.projected = std::move(projected);
  return crossing.size();
}

} // namespace slv
