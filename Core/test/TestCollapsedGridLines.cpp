// Collapsed grid lines: the singular lines real CFD grids keep, where grid
// points coincide and edges have zero length. A C-H grid's wedge (the j-lines
// of one face collapsed onto an edge of the block), an O-grid's polar axis
// (every cell around it a wedge, and a periodic seam where the block meets
// itself), a wing tip (a whole face collapsed onto one point) and a C-grid
// around a section of zero thickness (a face folded onto itself, its
// non-planar quadrilaterals met from both sides: with the diagonal through
// the lowest-ID corner the two copies split differently, measured 49,956
// state errors over the 48 views and a streak 0.050 off in opacity, the
// symptom seen on a real C-H wing grid; QuadDiagonal.h). Each shape
// is a convex polyhedron with planar boundary faces, so the exact chord of
// every pixel's ray is known (clipping by half-spaces). With a field linear
// in space and an extinction linear in the field, homogeneous integration is
// exact on every interval, so each pixel must equal 1 - exp(-tau) (bound
// 1e-5, float compositing) and the inside/outside tracking of 3.1.5 must
// never contradict itself (state errors 0), at many oblique views, in
// parallel and perspective projection.
#include "CoreTestUtil.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

using namespace slv;
using namespace slvtest;

namespace
{
/// A structured block with its exact domain: the half-spaces n.(p - o) >= 0.
struct CollapsedBlock
{
  const char* name;
  StructuredInput in;
  std::vector<Plane> halfSpaces;
};

double field(const Vec3& p)
{
  return 0.5 + 0.3 * p.x - 0.2 * p.y + 0.25 * p.z;
}

/// Optical depth of ray o + t d (t >= tStart) through the half-spaces, in
/// the linear medium of `field` and linearExtinction().
double chordTau(const std::vector<Plane>& hs, const Vec3& o, const Vec3& d, double tStart)
{
  double t0, t1;
  const Vec3 big{ 1e6, 1e6, 1e6 };
  if (!chordRange(-1.0 * big, big, o, d, tStart, hs, t0, t1))
    return 0;
  const Vec3 mid = o + (0.5 * (t0 + t1)) * d;
  return std::sqrt(dot(d, d)) * (t1 - t0) * (kSigmaA + kSigmaB * field(mid));
}

/// Moves every point not on the block's boundary by up to `fraction` of
/// its distance to the nearest grid neighbour in each coordinate (fixed
/// seed): the interior of a real grid is neither uniform nor planar, but
/// never tangled (a fold would make the chord through it count twice).
void jitterInterior(StructuredInput& in, double fraction, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-fraction, fraction);
  const int ni = in.dims[0], nj = in.dims[1], nk = in.dims[2];
  auto id = [&](int i, int j, int k) { return i + std::size_t(ni) * (j + std::size_t(nj) * k); };
  const std::vector<Vec3> orig = in.points;
  for (int k = 1; k + 1 < nk; ++k)
    for (int j = 1; j + 1 < nj; ++j)
      for (int i = 1; i + 1 < ni; ++i)
      {
        const Vec3 p = orig[id(i, j, k)];
        double spacing = 1e300;
        const std::size_t nb[6] = { id(i - 1, j, k), id(i + 1, j, k), id(i, j - 1, k),
          id(i, j + 1, k), id(i, j, k - 1), id(i, j, k + 1) };
        for (std::size_t q : nb)
        {
          const Vec3 e = orig[q] - p;
          spacing = std::min(spacing, std::sqrt(dot(e, e)));
        }
        in.points[id(i, j, k)] = p + spacing * Vec3{ u(rng), u(rng), u(rng) };
      }
}

void setField(StructuredInput& in)
{
  in.scalars.clear();
  for (const Vec3& p : in.points)
    in.scalars.push_back(static_cast<float>(field(p)));
}

/// A C-H grid's wedge: x along i, the angle along j over [0, 80] degrees,
/// the radius along k from 0 (the collapsed j-lines: face k = 0 is the
/// block's edge) to 0.7, the radial spacing stretched towards the edge as
/// a boundary layer.
CollapsedBlock chWedge()
{
  CollapsedBlock b{ "C-H wedge (the j-lines of face k = 0 collapsed onto an edge)", {}, {} };
  const int ni = 9, nj = 11, nk = 8;
  const double a1 = 80 * M_PI / 180, R = 0.7;
  b.in.dims = { ni, nj, nk };
  for (int k = 0; k < nk; ++k)
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < ni; ++i)
      {
        const double t = double(k) / (nk - 1), r = R * t * t;
        const double a = a1 * j / (nj - 1);
        b.in.points.push_back(
          { -0.6 + 1.2 * i / (ni - 1), -0.3 + r * std::cos(a), -0.3 + r * std::sin(a) });
      }
  // The planes x = +-0.6, the angle's two sides and the outer facets.
  b.halfSpaces.push_back({ { -0.6, 0, 0 }, { 1, 0, 0 } });
  b.halfSpaces.push_back({ { 0.6, 0, 0 }, { -1, 0, 0 } });
  const Vec3 axis{ 0, -0.3, -0.3 };
  b.halfSpaces.push_back({ axis, { 0, 0, 1 } });
  b.halfSpaces.push_back({ axis, { 0, std::sin(a1), -std::cos(a1) } });
  for (int j = 0; j + 1 < nj; ++j)
  {
    const double am = a1 * (j + 0.5) / (nj - 1), half = 0.5 * a1 / (nj - 1);
    const Vec3 n{ 0, std::cos(am), std::sin(am) };
    b.halfSpaces.push_back({ axis + (R * std::cos(half)) * n, -1.0 * n });
  }
  jitterInterior(b.in, 0.2, 3);
  setField(b.in);
  return b;
}

/// An O-grid around its polar axis: the angle along j over a full turn, so
/// that j = 0 and j = nj - 1 are one surface (the periodic seam, its points
/// duplicated as in a single-block O-grid); the radius along k from 0 (the
/// axis, where every j-line collapses) to 0.6; x along i.
CollapsedBlock oGrid()
{
  CollapsedBlock b{ "O-grid (a polar axis inside the block, a periodic seam)", {}, {} };
  const int ni = 8, nj = 13, nk = 7;
  const double R = 0.6;
  b.in.dims = { ni, nj, nk };
  for (int k = 0; k < nk; ++k)
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < ni; ++i)
      {
        const double r = R * k / (nk - 1);
        const double a = 2 * M_PI * (j % (nj - 1)) / (nj - 1);
        b.in.points.push_back(
          { -0.5 + 1.0 * i / (ni - 1), 0.05 + r * std::cos(a), -0.02 + r * std::sin(a) });
      }
  b.halfSpaces.push_back({ { -0.5, 0, 0 }, { 1, 0, 0 } });
  b.halfSpaces.push_back({ { 0.5, 0, 0 }, { -1, 0, 0 } });
  const Vec3 axis{ 0, 0.05, -0.02 };
  for (int j = 0; j + 1 < nj; ++j)
  {
    const double am = 2 * M_PI * (j + 0.5) / (nj - 1), half = M_PI / (nj - 1);
    const Vec3 n{ 0, std::cos(am), std::sin(am) };
    b.halfSpaces.push_back({ axis + (R * std::cos(half)) * n, -1.0 * n });
  }
  // The axis and the seam stay where they are; other interior points move.
  jitterInterior(b.in, 0.2, 5);
  for (int k = 0; k < nk; ++k)
    for (int i = 0; i < ni; ++i)
    {
      auto at = [&](int j) -> Vec3&
      { return b.in.points[i + std::size_t(ni) * (j + std::size_t(nj) * k)]; };
      at(nj - 1) = at(0);
      if (k == 0)
        for (int j = 1; j < nj; ++j)
          at(j) = at(0);
    }
  setField(b.in);
  return b;
}

/// A wing tip: the chord along i, the span along j and the thickness along
/// k shrink together to one point at the tip (face j = nj - 1 collapsed in
/// both directions), a square pyramid of apex (0, 0.6, 0) over the root
/// section [-0.5, 0.5] x [-0.3, 0.3] at y = -0.6.
CollapsedBlock wingTip()
{
  CollapsedBlock b{ "wing tip (a whole face collapsed onto one point)", {}, {} };
  const int ni = 9, nj = 10, nk = 6;
  b.in.dims = { ni, nj, nk };
  for (int k = 0; k < nk; ++k)
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < ni; ++i)
      {
        const double v = std::sqrt(double(j) / (nj - 1)); // clustered towards the tip
        const double u = double(i) / (ni - 1), w = double(k) / (nk - 1);
        const double s = 1 - v;
        b.in.points.push_back({ s * (-0.5 + u), -0.6 + 1.2 * v, s * (-0.3 + 0.6 * w) });
      }
  // Root y >= -0.6, and four sides through the apex.
  const Vec3 apex{ 0, 0.6, 0 };
  b.halfSpaces.push_back({ { 0, -0.6, 0 }, { 0, 1, 0 } });
  b.halfSpaces.push_back({ apex, { 1.2, -0.5, 0 } });  // x >= -0.5 (1 - v)
  b.halfSpaces.push_back({ apex, { -1.2, -0.5, 0 } }); // x <= 0.5 (1 - v)
  b.halfSpaces.push_back({ apex, { 0, -0.3, 1.2 } });  // z >= -0.3 (1 - v)
  b.halfSpaces.push_back({ apex, { 0, -0.3, -1.2 } }); // z <= 0.3 (1 - v)
  jitterInterior(b.in, 0.2, 7);
  setField(b.in);
  return b;
}

/// A C-grid around a cambered plate of zero thickness, as beyond a wing tip
/// where the section has closed: elliptic coordinates in (y, z), the angle
/// along j over a full turn (j = 0 and nj - 1 one surface), the radius
/// along k from the plate (face k = 0 covers the plate twice: upper and
/// lower points coincide) to an outer polygon; x along i. The plate is
/// cambered in x and y, so the quadrilaterals on it are not planar.
CollapsedBlock cGridPlate()
{
  CollapsedBlock b{ "C-grid around a plate of zero thickness (face k = 0 folded onto itself)", {},
    {} };
  const int ni = 8, nj = 17, nk = 7;
  const double a = 0.4, muMax = 0.9;
  b.in.dims = { ni, nj, nk };
  auto camber = [](double x, double y) { return 0.08 * std::sin(3 * x + 1) * (1 - 4 * y * y); };
  for (int k = 0; k < nk; ++k)
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < ni; ++i)
      {
        const double mu = muMax * k / (nk - 1), nu = 2 * M_PI * (j % (nj - 1)) / (nj - 1);
        const double x = -0.5 + 1.0 * i / (ni - 1);
        const double y = a * std::cosh(mu) * std::cos(nu);
        double z = a * std::sinh(mu) * std::sin(nu);
        z += camber(x, a * std::cos(nu)) * (1 - double(k) / (nk - 1));
        b.in.points.push_back({ x, y, z });
      }
  // The plate's lower side is its upper side's points, as a grid generator
  // writes a cut: bitwise the same coordinates.
  for (int j = (nj - 1) / 2 + 1; j < nj; ++j)
    for (int i = 0; i < ni; ++i)
      b.in.points[i + std::size_t(ni) * j] = b.in.points[i + std::size_t(ni) * (nj - 1 - j)];
  b.halfSpaces.push_back({ { -0.5, 0, 0 }, { 1, 0, 0 } });
  b.halfSpaces.push_back({ { 0.5, 0, 0 }, { -1, 0, 0 } });
  for (int j = 0; j + 1 < nj; ++j)
  {
    auto at = [&](int jj)
    {
      const double nu = 2 * M_PI * jj / (nj - 1);
      return Vec3{ 0, a * std::cosh(muMax) * std::cos(nu), a * std::sinh(muMax) * std::sin(nu) };
    };
    const Vec3 p = at(j), q = at(j + 1);
    const Vec3 e = q - p;
    const Vec3 inward{ 0, e.z, -e.y }; // the polygon runs anticlockwise
    b.halfSpaces.push_back({ p, -1.0 * inward });
  }
  setField(b.in);
  return b;
}

struct ViewResult
{
  double worst = 0;
  std::uint64_t stateErrors = 0;
  int ambiguous = 0;
};

/// Renders the block from camera c at w x h and compares every pixel with
/// the exact chord. A ray within 1e-7 of the silhouette (its chord differs
/// from a neighbouring ray's a hair away) may be in or out, one or the other.
ViewResult compareView(const Grid& g, const std::vector<Plane>& hs, const Camera& c, int w, int h)
{
  RenderSettings rs;
  rs.integration = IntegrationMethod::Homogeneous;
  rs.earlyTerminationOpacity = 1.0;
  ViewResult r;
  RenderStats stats;
  ScreenTransform xf(c, w, h, w, h, { 0, 0, 0 });
  Image im;
  Renderer().render({ &g }, xf, linearExtinction(), rs, nullptr, im, stats);
  r.stateErrors = stats.stateErrors;
  const Vec3 toFocal = c.focalPoint - c.position;
  const double scale =
    std::max(std::sqrt(dot(c.position, c.position)), std::sqrt(dot(toFocal, toFocal)));
  const double nearT = c.parallel ? 0.0 : 1e-9 * scale;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
    {
      Vec3 o, d;
      pixelRay(c, w, h, i, j, o, d);
      const double expected = -std::expm1(-chordTau(hs, o, d, nearT));
      const double got = im.rgba[4 * (std::size_t(j) * w + i) + 3];
      bool edge = false;
      for (int e = 0; e < 4 && !edge; ++e)
      {
        const double di = e == 0   ? 1e-6
                          : e == 1 ? -1e-6
                                   : 0,
                     dj = e == 2   ? 1e-6
                          : e == 3 ? -1e-6
                                   : 0;
        Vec3 o2, d2;
        pixelRay(c, w, h, i + di, j + dj, o2, d2);
        const double near = -std::expm1(-chordTau(hs, o2, d2, nearT));
        edge = (expected == 0) != (near == 0);
      }
      if (edge)
      {
        ++r.ambiguous;
        r.worst = std::max(r.worst, std::min(std::abs(got), std::abs(got - expected)));
      }
      else
        r.worst = std::max(r.worst, std::abs(got - expected));
    }
  return r;
}

/// Oblique views: directions on a fixed-seed sphere, none along an axis.
std::vector<Vec3> obliqueDirections(int n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  std::vector<Vec3> out;
  while (int(out.size()) < n)
  {
    Vec3 v{ g(rng), g(rng), g(rng) };
    const double l = std::sqrt(dot(v, v));
    v = (1.0 / l) * v;
    if (std::abs(v.x) > 0.99 || std::abs(v.y) > 0.99 || std::abs(v.z) > 0.99)
      continue;
    out.push_back(v);
  }
  return out;
}
} // namespace

TEST(CollapsedGridLines, ExactChordsAndNoStateErrorsAtObliqueViews)
{
  for (CollapsedBlock (*make)() : { chWedge, oGrid, wingTip, cGridPlate })
  {
    CollapsedBlock b = make();
    BuildReport report;
    Grid g = buildStructuredGrid(b.in, report);
    ASSERT_TRUE(report.error.empty()) << report.error;
    // Each collapsed cell is a wedge or a pyramid, not degenerate: none is
    // left out, or the chord would have a hole.
    EXPECT_EQ(report.degenerateCells, 0u) << b.name;
    double worst = 0;
    std::uint64_t errors = 0;
    int views = 0, ambiguous = 0;
    for (bool parallel : { true, false })
      for (const Vec3& dir : obliqueDirections(24, parallel ? 11 : 12))
      {
        Camera c;
        c.parallel = parallel;
        c.parallelScale = 0.9;
        c.viewAngle = 30;
        c.position = (parallel ? 10.0 : 3.2) * dir;
        c.focalPoint = { 0, 0, 0 };
        c.viewUp = std::abs(dir.y) < 0.9 ? Vec3{ 0, 1, 0 } : Vec3{ 1, 0, 0 };
        const ViewResult r = compareView(g, b.halfSpaces, c, 160, 120);
        worst = std::max(worst, r.worst);
        errors += r.stateErrors;
        ambiguous += r.ambiguous;
        ++views;
        EXPECT_LT(r.worst, 1e-5) << b.name << (parallel ? ", parallel" : ", perspective")
                                 << " view from (" << dir.x << ", " << dir.y << ", " << dir.z
                                 << ")";
        EXPECT_EQ(r.stateErrors, 0u)
          << b.name << (parallel ? ", parallel" : ", perspective") << " view from (" << dir.x
          << ", " << dir.y << ", " << dir.z << ")";
      }
    std::printf("%s: %d views at 160x120, worst %.2e, state errors %llu, %d silhouette rays\n",
      b.name, views, worst, static_cast<unsigned long long>(errors), ambiguous);
  }
}

// The same blocks with the points that should coincide as a grid file
// often has them: computed twice (the plate's lower side from cos(2 pi - a),
// the seam and the axis from their own formulae) or written in single
// precision, so that they differ by rounding, 1e-16 to 1e-7 of the block.
// Measured before the welding, over 48 views: 31,493 state errors on the
// O-grid and 48,186 on the plate with copies 1e-9 apart, 2 on the wedge at
// 1e-7, with the image still right (the nesting count of 3.1.5 absorbs
// overlaps a rounding wide). The builder makes such
// points equal (CoincidentPoints.h); a boundary layer's short edges, which
// are real, stay as they are.
TEST(CollapsedGridLines, CopiesThatDifferByRoundingAreMadeEqual)
{
  for (double eps : { 1e-16, 1e-12, 1e-7 })
    for (CollapsedBlock (*make)() : { chWedge, oGrid, wingTip, cGridPlate })
    {
      CollapsedBlock b = make();
      std::mt19937 rng(1);
      std::uniform_real_distribution<double> u(-eps, eps);
      std::size_t copies = 0;
      for (std::size_t q = 0; q < b.in.points.size(); ++q)
        for (std::size_t r = 0; r < q; ++r)
          if (b.in.points[q].x == b.in.points[r].x && b.in.points[q].y == b.in.points[r].y &&
              b.in.points[q].z == b.in.points[r].z)
          {
            const Vec3 was = b.in.points[q];
            b.in.points[q] = was + Vec3{ u(rng), u(rng), u(rng) };
            const Vec3& now = b.in.points[q];
            copies += now.x != was.x || now.y != was.y || now.z != was.z; // 1e-16 may round away
            break;
          }
      setField(b.in);
      BuildReport report;
      Grid g = buildStructuredGrid(b.in, report);
      EXPECT_EQ(report.weldedPoints, copies) << b.name << ", eps " << eps;
      std::uint64_t errors = 0;
      double worst = 0;
      for (bool parallel : { true, false })
        for (const Vec3& dir : obliqueDirections(12, parallel ? 21 : 22))
        {
          Camera c;
          c.parallel = parallel;
          c.parallelScale = 0.9;
          c.position = (parallel ? 10.0 : 3.2) * dir;
          c.viewUp = std::abs(dir.y) < 0.9 ? Vec3{ 0, 1, 0 } : Vec3{ 1, 0, 0 };
          const ViewResult r = compareView(g, b.halfSpaces, c, 160, 120);
          errors += r.stateErrors;
          worst = std::max(worst, r.worst);
        }
      std::printf("%s, %zu copies apart by up to %g: %zu points made equal, worst %.2e, state "
                  "errors %llu\n",
        b.name, copies, eps, report.weldedPoints, worst, static_cast<unsigned long long>(errors));
      EXPECT_EQ(errors, 0u) << b.name << ", eps " << eps;
      EXPECT_LT(worst, 1e-5) << b.name << ", eps " << eps;
    }
}

TEST(CollapsedGridLines, ABoundaryLayerKeepsItsShortEdges)
{
  // A wall-bounded block: first spacing 1e-6 of a cell 1e-2 long (aspect
  // ratio 1e4), growing by 1.5 per layer; and two of its boundary points
  // 1e-6 apart across the wall-normal direction are grid neighbours, not a
  // seam. Nothing may move.
  StructuredInput in;
  const int ni = 6, nj = 5, nk = 12;
  in.dims = { ni, nj, nk };
  for (int k = 0; k < nk; ++k)
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < ni; ++i)
      {
        const double z = 1e-6 * (std::pow(1.5, k) - 1) / 0.5;
        in.points.push_back({ 1e-2 * i, 1e-2 * j, z });
        in.scalars.push_back(0.5f);
      }
  BuildReport report;
  Grid g = buildStructuredGrid(in, report);
  EXPECT_EQ(report.weldedPoints, 0u);
  EXPECT_EQ(report.degenerateCells, 0u);
  for (std::size_t p = 0; p < in.points.size(); ++p)
    EXPECT_EQ(g.points[p].z, in.points[p].z);
}
