#include "ActiveTriangleList.h"

#include "EdgeInterpolation.h"
#include "YBuckets.h"

#include <algorithm>

namespace slv
{
namespace
{
/// Lexicographic (y, x, index): the canonical vertex order.
bool below(const FrameData& fr, std::uint32_t a, std::uint32_t b)
{
  const ScreenVertex& A = fr.screen[a];
  const ScreenVertex& B = fr.screen[b];
  if (A.y != B.y)
    return A.y < B.y;
  if (A.x != B.x)
    return A.x < B.x;
  return a < b;
}

double cross2(const ScreenVertex& o, const ScreenVertex& a, const ScreenVertex& b)
{
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}
} // namespace

void ActiveTriangleList::add(
  const FrameData& frame, const std::uint32_t* first, const std::uint32_t* last)
{
  for (const std::uint32_t* it = first; it != last; ++it)
  {
    FrameTriangle f;
    if (!frame.triangle(*it, f))
      continue;
    const std::uint32_t* v = f.v;
    const double area = cross2(frame.screen[v[0]], frame.screen[v[1]], frame.screen[v[2]]);
    if (area == 0)
      continue; // edge-on: covers no pixel centre under the fill rule
    // Counter-clockwise on screen (y up) means the normal faces the eye, so
    // the ray passes from the cellPos side to the cellNeg side (3.1.5).
    const bool front = area > 0;
    ActiveTriangle t;
    t.grid = f.grid;
    t.cellAfter = front ? f.cellNeg : f.cellPos;
    t.cellBefore = front ? f.cellPos : f.cellNeg;
    t.key = f.key;
    // Bottom vertex, then the other two in CCW order (right, left, bottom).
    std::uint32_t lo = v[0];
    for (int k = 1; k < 3; ++k)
      if (below(frame, v[k], lo))
        lo = v[k];
    std::uint32_t a = 0, b = 0;
    for (int k = 0, n = 0; k < 3; ++k)
      if (v[k] != lo)
        (n++ == 0 ? a : b) = v[k];
    if (cross2(frame.screen[lo], frame.screen[a], frame.screen[b]) < 0)
      std::swap(a, b);
    t.bottom = lo;
    t.right = a;
    t.left = b;
    // Depth gradient from the canonical (bottom, right, left) order, so that
    // geometrically identical faces get bit-identical gradients whatever
    // their winding (coincident faces must tie exactly, see Span).
    const ScreenVertex& A = frame.screen[lo];
    const ScreenVertex& B = frame.screen[a];
    const ScreenVertex& C = frame.screen[b];
    const double ccw = cross2(A, B, C);
    t.dzdx = ((B.z - A.z) * (C.y - A.y) - (C.z - A.z) * (B.y - A.y)) / ccw;
    t.dzdy = ((B.x - A.x) * (C.z - A.z) - (C.x - A.x) * (B.z - A.z)) / ccw;
    const double ymid = std::min(frame.screen[a].y, frame.screen[b].y);
    const double ytop = std::max(frame.screen[a].y, frame.screen[b].y);
    t.switchLine = firstCenterAtOrAbove(ymid);
    t.lastLine = lastCenterBelow(ytop);
    List.push_back(t);
  }
}

void ActiveTriangleList::retire(int line)
{
  List.erase(std::remove_if(List.begin(), List.end(),
               [line](const ActiveTriangle& t) { return t.lastLine < line; }),
    List.end());
}

void ActiveTriangleList::spans(const FrameData& frame, int line, int width, std::vector<Span>& out,
  std::vector<SpanGradient>* gradients, std::vector<SpanColour>* colours) const
{
  const double y = line + 0.5;
  for (const ActiveTriangle& t : List)
  {
    // Figure 3.3: which two edges bound the triangle on this scan-line.
    std::uint32_t l0 = t.bottom, l1 = t.left, r0 = t.bottom, r1 = t.right;
    if (line >= t.switchLine)
    {
      if (frame.screen[t.left].y > frame.screen[t.right].y)
        r0 = t.right, r1 = t.left;
      else
        l0 = t.left, l1 = t.right;
    }
    const EdgePoint L = interpolateEdge(frame, l0, l1, y);
    const EdgePoint R = interpolateEdge(frame, r0, r1, y);
    const int first = std::max(0, firstCenterAtOrAbove(L.x));
    const int last = std::min(width - 1, lastCenterBelow(R.x));
    if (first > last)
      continue;
    Span s;
    const double w = R.x - L.x; // > 0: a pixel centre lies in [L.x, R.x)
    s.x0 = L.x;
    s.z0 = L.z;
    s.dz = (R.z - L.z) / w;
    s.q0 = L.q;
    s.dq = (R.q - L.q) / w;
    s.first = first;
    s.last = last;
    s.grid = t.grid;
    s.cellAfter = t.cellAfter;
    s.cellBefore = t.cellBefore;
    s.dzdx = t.dzdx;
    s.dzdy = t.dzdy;
    s.key = t.key;
    out.push_back(s);
    if (gradients)
    {
      const Vec3 gl = interpolateEdgeGradient(frame, l0, l1, y);
      const Vec3 gr = interpolateEdgeGradient(frame, r0, r1, y);
      gradients->push_back({ gl, (1.0 / w) * (gr - gl) });
    }
    if (colours)
    {
      // A surface's lit colour or a volume's colour field; other volumes
      // carry none (placeholders of a parallel frame keep both flags).
      SpanColour c{};
      const Grid& grid = *frame.grids[t.grid];
      if (grid.surface || grid.hasColourField())
      {
        const Rgba cl = interpolateEdgeColour(frame, l0, l1, y);
        const Rgba cr = interpolateEdgeColour(frame, r0, r1, y);
        c = { cl, (1.0 / w) * (cr - cl) };
      }
      colours->push_back(c);
    }
  }
}

} // namespace slv
