// Axis-aligned boxes: k-d tree regions, element bounds and the restrict box.
#pragma once

#include "slv/Types.h"

#include <algorithm>
#include <limits>

namespace slv
{

/// Closed box [lo, hi]; empty when lo > hi on some axis (the default).
struct Box
{
  double lo[3] = { std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::infinity() };
  double hi[3] = { -std::numeric_limits<double>::infinity(),
    -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity() };

  /// From VTK's (xmin, xmax, ymin, ymax, zmin, zmax) order.
  static Box fromBounds(const double b[6])
  {
    Box r;
    for (int a = 0; a < 3; ++a)
    {
      r.lo[a] = b[2 * a];
      r.hi[a] = b[2 * a + 1];
    }
    return r;
  }
  /// Empty also when a coordinate is NaN (comparisons fail).
  bool empty() const { return !(lo[0] <= hi[0] && lo[1] <= hi[1] && lo[2] <= hi[2]); }
  void add(const Vec3& p)
  {
    const double c[3] = { p.x, p.y, p.z };
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], c[a]);
      hi[a] = std::max(hi[a], c[a]);
    }
  }
  void add(const Box& b)
  {
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], b.lo[a]);
      hi[a] = std::max(hi[a], b.hi[a]);
    }
  }
  /// Closed boxes touching on a face overlap.
  bool overlaps(const Box& b) const
  {
    for (int a = 0; a < 3; ++a)
      if (!(lo[a] <= b.hi[a] && b.lo[a] <= hi[a]))
        return false;
    return true;
  }
  bool contains(const Box& b) const
  {
    for (int a = 0; a < 3; ++a)
      if (!(lo[a] <= b.lo[a] && b.hi[a] <= hi[a]))
        return false;
    return true;
  }
  bool contains(const Vec3& p) const
  {
    return lo[0] <= p.x && p.x <= hi[0] && lo[1] <= p.y && p.y <= hi[1] && lo[2] <= p.z &&
           p.z <= hi[2];
  }
  Box intersection(const Box& b) const
  {
    Box r;
    for (int a = 0; a < 3; ++a)
    {
      r.lo[a] = std::max(lo[a], b.lo[a]);
      r.hi[a] = std::min(hi[a], b.hi[a]);
    }
    return r;
  }
  Vec3 corner(int k) const
  {
    return { (k & 1) ? hi[0] : lo[0], (k & 2) ? hi[1] : lo[1], (k & 4) ? hi[2] : lo[2] };
  }
};

} // namespace slv
