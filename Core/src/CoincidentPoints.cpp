#include "CoincidentPoints.h"

#include "CellValidity.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

namespace slv
{
namespace
{
double length(const Vec3& a, const Vec3& b)
{
  const Vec3 e = b - a;
  return std::sqrt(dot(e, e));
}

/// Union-find whose root is the lowest index of its class.
struct Classes
{
  std::vector<std::size_t> parent;
  explicit Classes(std::size_t n)
    : parent(n)
  {
    std::iota(parent.begin(), parent.end(), std::size_t(0));
  }
  std::size_t root(std::size_t a)
  {
    while (parent[a] != a)
      a = parent[a] = parent[parent[a]];
    return a;
  }
  void join(std::size_t a, std::size_t b)
  {
    a = root(a);
    b = root(b);
    if (a != b)
      parent[std::max(a, b)] = std::min(a, b);
  }
};
} // namespace

std::size_t weldCoincidentPoints(std::array<int, 3> dims, std::vector<Vec3>& points)
{
  const int n[3] = { dims[0], dims[1], dims[2] };
  const std::size_t np = points.size();
  if (n[0] < 1 || n[1] < 1 || n[2] < 1 ||
      np != static_cast<std::size_t>(n[0]) * n[1] * static_cast<std::size_t>(n[2]))
    return 0;
  const std::size_t stride[3] = { 1, static_cast<std::size_t>(n[0]),
    static_cast<std::size_t>(n[0]) * n[1] };
  const std::vector<Vec3>& P = points;
  Classes classes(np);
  // Each point's longest incident grid edge: the scale of its seam test.
  std::vector<double> longest(np, 0.0);
  bool any = false;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
      {
        const int at[3] = { i, j, k };
        const std::size_t p = i + stride[1] * j + stride[2] * k;
        if (!isFinite(P[p]))
          continue;
        for (int d = 0; d < 3; ++d)
        {
          if (at[d] + 1 >= n[d] || !isFinite(P[p + stride[d]]))
            continue;
          const double e = length(P[p], P[p + stride[d]]);
          longest[p] = std::max(longest[p], e);
          longest[p + stride[d]] = std::max(longest[p + stride[d]], e);
          if (e == 0)
            continue;
          // The edges parallel to this one in the cells beside it.
          double parallel = 0;
          for (int o = 1; o < 3; ++o)
          {
            const int e2 = (d + o) % 3;
            for (int s : { -1, 1 })
            {
              const int a = at[e2] + s;
              if (a < 0 || a >= n[e2])
                continue;
              const std::size_t q = s > 0 ? p + stride[e2] : p - stride[e2];
              if (isFinite(P[q]) && isFinite(P[q + stride[d]]))
                parallel = std::max(parallel, length(P[q], P[q + stride[d]]));
            }
          }
          if (e <= kCollapsedEdge * parallel)
          {
            classes.join(p, p + stride[d]);
            any = true;
          }
        }
      }

  // Seams: points on the block's faces, in order along a skew direction (an
  // axis would put a whole planar face at one key); each point is compared
  // with the next ones within its own tolerance, at most kWindow of them, so
  // that no input makes this quadratic.
  std::vector<std::uint32_t> onFace;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
      {
        const bool face =
          i == 0 || j == 0 || k == 0 || i == n[0] - 1 || j == n[1] - 1 || k == n[2] - 1;
        const std::size_t p = i + stride[1] * j + stride[2] * k;
        if (face && isFinite(P[p]) && longest[p] > 0)
          onFace.push_back(static_cast<std::uint32_t>(p));
      }
  const Vec3 axis{ 0.5773, 0.5821, 0.5726 };
  std::vector<double> key(np, 0.0);
  for (std::uint32_t p : onFace)
    key[p] = dot(P[p], axis);
  std::sort(onFace.begin(), onFace.end(),
    [&](std::uint32_t a, std::uint32_t b)
    { return key[a] < key[b] || (key[a] == key[b] && a < b); });
  constexpr std::size_t kWindow = 64;
  auto neighbours = [&](std::size_t a, std::size_t b)
  {
    const std::size_t lo = std::min(a, b), hi = std::max(a, b);
    for (int d = 0; d < 3; ++d)
      if (hi - lo == stride[d])
        return true;
    return false;
  };
  for (std::size_t x = 0; x < onFace.size(); ++x)
  {
    const std::size_t p = onFace[x];
    const double tol = kSeamGap * longest[p];
    for (std::size_t y = x + 1; y < onFace.size() && y <= x + kWindow; ++y)
    {
      const std::size_t q = onFace[y];
      if (key[q] - key[p] > tol)
        break;
      const double gap = length(P[p], P[q]);
      if (gap <= tol && gap <= kSeamGap * longest[q] && !neighbours(p, q))
      {
        classes.join(p, q);
        any = true;
      }
    }
  }
  if (!any)
    return 0;
  std::size_t moved = 0;
  for (std::size_t p = 0; p < np; ++p)
  {
    const std::size_t r = classes.root(p);
    const Vec3& target = points[r];
    if (r != p && (points[p].x != target.x || points[p].y != target.y || points[p].z != target.z))
    {
      points[p] = target;
      ++moved;
    }
  }
  return moved;
}

} // namespace slv
