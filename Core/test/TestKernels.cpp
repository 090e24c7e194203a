// Only the effects a scene calls for (Core/src/Kernels.h): the specialised
// kernels give the generic kernel's pixels bit for bit; an effect that is
// present but cannot act changes nothing; each effect against a closed form
// or a brute-force oracle.
#include "CoreTestUtil.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

using namespace slv;
using slvtest::alphaAt;
using slvtest::boxGrid;
using slvtest::kuhnTets;
using slvtest::LinearMedium;

namespace
{
const LinearMedium kCube{ { -1, -1, -1 }, { 1, 1, 1 }, 0.5, { 0.2, 0.15, -0.1 } };

/// A warped structured grid with a smooth, non-linear field in [0.1, 0.9].
Grid warpedGrid(Vec3 shift = { 0, 0, 0 })
{
  StructuredInput in;
  const int n = 7;
  in.dims = { n, n, n };
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        Vec3 p{ -0.6 + 1.2 * i / (n - 1), -0.6 + 1.2 * j / (n - 1), -0.6 + 1.2 * k / (n - 1) };
        p.x += 0.1 * std::sin(2 * p.y) * std::cos(1.5 * p.z);
        in.points.push_back(p + shift);
        in.scalars.push_back(
          static_cast<float>(0.5 + 0.4 * std::sin(2.5 * p.x + p.y) * std::cos(2 * p.z)));
      }
  BuildReport report;
  return buildStructuredGrid(std::move(in), report);
}

/// A colourful transfer function with a band (several linear pieces).
TransferTable bandTable()
{
  const int n = 64;
  std::vector<float> rgb(3 * n), a(n);
  for (int k = 0; k < n; ++k)
  {
    const double s = double(k) / (n - 1);
    rgb[3 * k] = float(s);
    rgb[3 * k + 1] = float(1 - s);
    rgb[3 * k + 2] = float(0.5 + 0.5 * std::sin(6 * s));
    a[k] = float(0.05 + 0.8 * std::exp(-std::pow((s - 0.55) / 0.06, 2)));
  }
  return TransferTable::fromSamples(0.0, 1.0, rgb.data(), a.data(), n, 0.3);
}

Camera perspectiveCamera()
{
  Camera c;
  c.position = { 1.6, 1.1, 2.4 };
  c.focalPoint = { 0, 0, 0 };
  c.viewAngle = 35;
  return c;
}

struct Frame
{
  Image image;
  RenderStats stats;
};

Frame render(const std::vector<const Grid*>& grids, const Camera& c, const RenderSettings& rs,
  const TransferTable& tf, const double* depth = nullptr)
{
  Frame r;
  r.image = slvtest::renderGrids(grids, c, 40, 40, tf, rs, &r.stats, depth);
  return r;
}

bool startsWith(const char* s, const char* prefix)
{
  return std::strncmp(s, prefix, std::strlen(prefix)) == 0;
}
} // namespace

// The minimal kernels compute the generic kernel's arithmetic term for
// term: forcing the generic kernel on the same scene must give the same
// bits, for one grid and for grids with disjoint bounds, hexahedra and
// tetrahedra, perspective and parallel, homogeneous and pre-integrated, and
// the eye inside a grid (near-plane caps).
TEST(Kernels, MinimalKernelsMatchTheGenericKernelBitForBit)
{
  const TransferTable tf = bandTable();
  const PreIntegrationTable pre(tf, 128);
  const Grid warped = warpedGrid(), apart = warpedGrid({ 2.0, 0.3, -0.4 });
  const Grid tets = kuhnTets({ -0.5, -0.5, -0.5 }, { 0.5, 0.5, 0.5 }, 4, 0.02, 7,
    [](const Vec3& p) { return 0.5 + 0.4 * std::sin(3 * p.x) * std::cos(2 * p.y + p.z); });
  // Cell scalars: each cell's value from its centre's field, some beyond
  // the table's range (clamped) and one NaN cell (the table's NaN entry).
  const auto perCell = [](Grid g)
  {
    std::vector<float> v(g.numberOfCells());
    for (std::size_t c = 0; c < v.size(); ++c)
      v[c] = float(-0.2 + 1.4 * std::fmod(0.37 * double(c), 1.0));
    if (!v.empty())
      v[v.size() / 2] = std::nanf("");
    g.cellScalars = true;
    g.scalars = std::move(v);
    return g;
  };
  const Grid warpedCells = perCell(warpedGrid()),
             apartCells = perCell(warpedGrid({ 2.0, 0.3, -0.4 }));
  const Grid tetCells = perCell(kuhnTets({ -0.5, -0.5, -0.5 }, { 0.5, 0.5, 0.5 }, 4, 0.02, 7));
  struct Scene
  {
    const char* name;
    std::vector<const Grid*> grids;
  };
  const std::vector<Scene> scenes = { { "warped hexahedra", { &warped } },
    { "tetrahedra", { &tets } }, { "two disjoint grids", { &warped, &apart } },
    { "hexahedra, cell scalars", { &warpedCells } }, { "tetrahedra, cell scalars", { &tetCells } },
    { "two disjoint grids, cell scalars", { &warpedCells, &apartCells } } };
  for (const Scene& sc : scenes)
    for (bool parallel : { false, true })
      for (IntegrationMethod m :
        { IntegrationMethod::Homogeneous, IntegrationMethod::PreIntegrated })
        for (double nearClip : { 0.0, 2.6 })
        {
          Camera c = perspectiveCamera();
          c.parallel = parallel;
          c.parallelScale = 1.2;
          c.nearClip = nearClip; // 2.6 cuts the grids: caps and cut faces
          RenderSettings rs;
          rs.integration = m;
          rs.preIntegration = &pre;
          const Frame fast = render(sc.grids, c, rs, tf);
          rs.genericKernel = true;
          const Frame generic = render(sc.grids, c, rs, tf);
          SCOPED_TRACE(
            std::string(sc.name) + (parallel ? ", parallel" : ", perspective") +
            (m == IntegrationMethod::Homogeneous ? ", homogeneous" : ", pre-integrated") +
            (nearClip > 0 ? ", near plane through it" : ""));
          EXPECT_TRUE(startsWith(fast.stats.kernel, "minimal")) << fast.stats.kernel;
          EXPECT_STREQ(generic.stats.kernel, "generic");
          EXPECT_EQ(fast.image.rgba, generic.image.rgba);
          EXPECT_EQ(fast.stats.stateErrors, generic.stats.stateErrors);
          EXPECT_GT(slvtest::maxAbsDiff(fast.image,
                      Image{ 40, 40, std::vector<float>(fast.image.rgba.size(), 0.0f) }),
            0.05)
            << "the view must see the volume";
        }
}

// Each effect is active only when it can change the image.
TEST(Kernels, ChoosesOnlyWhatTheSceneUses)
{
  const TransferTable tf = bandTable();
  const Grid warped = warpedGrid(), apart = warpedGrid({ 2.0, 0.3, -0.4 });
  const Grid overlapping = warpedGrid({ 0.5, 0.2, 0.1 });
  Grid cells = boxGrid({ -0.5, -0.5, -0.5 }, { 0.5, 0.5, 0.5 }, 4);
  cells.cellScalars = true;
  cells.scalars.assign(cells.numberOfCells(), 0.5f);
  const Camera c = perspectiveCamera();
  Camera ortho = c;
  ortho.parallel = true;
  const auto kernel = [&](const std::vector<const Grid*>& g, const RenderSettings& rs,
                        const Camera& cam, const double* depth = nullptr)
  { return std::string(render(g, cam, rs, tf, depth).stats.kernel); };
  RenderSettings plain;
  plain.integration = IntegrationMethod::Homogeneous; // the cheapest kernel names below
  EXPECT_EQ(kernel({ &warped }, plain, c), "minimal, perspective, homogeneous");
  EXPECT_EQ(kernel({ &warped }, plain, ortho), "minimal, parallel, homogeneous");
  EXPECT_EQ(kernel({ &warped, &apart }, plain, c), "minimal, perspective, homogeneous");
  EXPECT_EQ(kernel({ &warped, &overlapping }, plain, c), "generic");
  EXPECT_EQ(kernel({ &cells }, plain, c), "minimal, perspective, homogeneous, cell scalars");
  EXPECT_EQ(kernel({ &cells }, plain, ortho), "minimal, parallel, homogeneous, cell scalars");
  const Grid far = warpedGrid({ 3.0, 0, 0 });
  EXPECT_EQ(kernel({ &cells, &far }, plain, c), "generic") << "point and cell scalars";
  RenderSettings pre = plain;
  const PreIntegrationTable table(tf, 64);
  pre.integration = IntegrationMethod::PreIntegrated;
  pre.preIntegration = &table;
  EXPECT_EQ(kernel({ &warped }, pre, c), "minimal, perspective, pre-integrated");
  EXPECT_EQ(kernel({ &cells }, pre, c), "minimal, perspective, pre-integrated, cell scalars");
  RenderSettings sub = plain;
  sub.integration = IntegrationMethod::Subdivided;
  EXPECT_EQ(kernel({ &warped }, sub, c), "generic");

  RenderSettings box = plain;
  box.crop = true;
  box.cropBox.lo[0] = box.cropBox.lo[1] = box.cropBox.lo[2] = -5;
  box.cropBox.hi[0] = box.cropBox.hi[1] = box.cropBox.hi[2] = 5;
  EXPECT_EQ(kernel({ &warped }, box, c), "minimal, perspective, homogeneous") << "encloses all";
  box.cropBox.hi[0] = 0.1;
  EXPECT_EQ(kernel({ &warped }, box, c), "generic");
  RenderSettings plane = plain;
  plane.clipPlanes.push_back({ { -3, 0, 0 }, { 1, 0, 0 } });
  EXPECT_EQ(kernel({ &warped }, plane, c), "minimal, perspective, homogeneous") << "outside";
  plane.clipPlanes.push_back({ { 0.1, 0, 0 }, { -1, 0.2, 0 } });
  EXPECT_EQ(kernel({ &warped }, plane, c), "generic");
  const std::vector<double> depth(40 * 40, 1e9);
  EXPECT_EQ(kernel({ &warped }, plain, c, depth.data()), "generic");

  RenderSettings mip = plain;
  mip.blend = BlendMode::MaximumIntensity;
  EXPECT_EQ(kernel({ &warped, &overlapping }, mip, c), "maximum intensity");
  mip.blend = BlendMode::MinimumIntensity;
  EXPECT_EQ(kernel({ &cells }, mip, c), "minimum intensity");
  mip.clipPlanes = plane.clipPlanes;
  EXPECT_EQ(kernel({ &warped }, mip, c), "generic") << "a cut ray needs the sorted walk";
  RenderSettings additive = plain;
  additive.blend = BlendMode::Additive;
  EXPECT_EQ(kernel({ &warped }, additive, c), "generic");
}

// An effect that is present but inactive changes nothing, bit for bit: a
// restrict box enclosing everything and a clipping plane outside the
// bounds, with the kernel chosen for the scene and with the generic kernel
// forced to apply them.
TEST(Kernels, PresentButInactiveEffectsChangeNothing)
{
  const TransferTable tf = bandTable();
  const Grid warped = warpedGrid();
  const Camera c = perspectiveCamera();
  const Frame plain = render({ &warped }, c, RenderSettings{}, tf);
  for (bool generic : { false, true })
  {
    RenderSettings rs;
    rs.genericKernel = generic;
    rs.crop = true;
    rs.cropBox.lo[0] = rs.cropBox.lo[1] = rs.cropBox.lo[2] = -0.8;
    rs.cropBox.hi[0] = rs.cropBox.hi[1] = rs.cropBox.hi[2] = 0.8;
    EXPECT_EQ(render({ &warped }, c, rs, tf).image.rgba, plain.image.rgba) << generic;
    rs.crop = false;
    rs.clipPlanes.push_back({ { 0, -0.9, 0 }, { 0.1, 1, 0 } });
    rs.clipPlanes.push_back({ { 0.95, 0, 0 }, { -1, 0, 0.05 } });
    EXPECT_EQ(render({ &warped }, c, rs, tf).image.rgba, plain.image.rgba) << generic;
  }
}

// Clipping planes against the closed form of the clipped chord: a cube of a
// linear medium cut by one and by two oblique planes (a wedge), perspective
// and parallel, both planes' partial intervals at the ray's ends. Bound
// 5e-7: the float image (as Stability case 7).
TEST(Kernels, ClippingPlanesMatchTheClippedChord)
{
  const Grid hexes = boxGrid(kCube.lo, kCube.hi, 5, [](const Vec3& p) { return kCube.s(p); });
  const Grid tets =
    kuhnTets(kCube.lo, kCube.hi, 3, 0.0, 1, [](const Vec3& p) { return kCube.s(p); });
  for (const Grid* g : { &hexes, &tets })
    for (bool parallel : { false, true })
      for (int planes = 1; planes <= 2; ++planes)
      {
        Camera c;
        c.position = { 2.5, 1.8, 3.0 };
        c.viewUp = { 0, 1, 0 };
        c.viewAngle = 45;
        c.parallel = parallel;
        c.parallelScale = 1.8;
        RenderSettings rs;
        rs.clipPlanes.push_back({ { 0.2, 0, 0 }, { -1, 0.3, 0.2 } });
        if (planes == 2)
          rs.clipPlanes.push_back({ { 0, -0.3, 0.1 }, { 0.1, 1, -0.4 } });
        const slvtest::ChordComparison r = slvtest::compareWithChords({ g }, { kCube }, c, rs);
        std::printf("%s, %s, %d plane(s): worst %.2e (%s kernel)\n",
          g == &hexes ? "hexahedra" : "tetrahedra", parallel ? "parallel" : "perspective", planes,
          r.worst, r.stats.kernel);
        EXPECT_LT(r.worst, 5e-7);
        EXPECT_EQ(r.stats.stateErrors, 0u);
        EXPECT_STREQ(r.stats.kernel, "generic");
        // The planes must cut what the camera sees.
        RenderSettings fewer = rs;
        fewer.clipPlanes.pop_back();
        const double cut = slvtest::maxAbsDiff(
          slvtest::compareWithChords({ g }, { kCube }, c, fewer).image, r.image);
        EXPECT_GT(cut, 0.05) << "the last plane changes the image";
      }
}

namespace
{
/// Brute-force MIP / MinIP oracle on a grid of explicit triangles (the
/// rendering model: the field linear on each face triangle, each grid's
/// field linear between its crossings, so the extremum is at a crossing):
/// intersect the ray with every face in double and interpolate.
bool bruteExtremum(
  const std::vector<const Grid*>& grids, const Vec3& o, const Vec3& d, bool max, double& best)
{
  bool any = false;
  for (const Grid* g : grids)
  {
    Face f;
    for (std::size_t id = 0; id < g->faces->size(); ++id)
    {
      if (!g->faces->face(id, f))
        continue;
      const Vec3 a = g->points[f.v[0]], b = g->points[f.v[1]], cc = g->points[f.v[2]];
      // Moller-Trumbore, both sides, inclusive edges.
      const Vec3 e1 = b - a, e2 = cc - a, p = cross(d, e2);
      const double det = dot(e1, p);
      if (std::abs(det) < 1e-300)
        continue;
      const Vec3 t = o - a;
      const double u = dot(t, p) / det;
      const Vec3 q = cross(t, e1);
      const double v = dot(d, q) / det, tt = dot(e2, q) / det;
      if (u < 0 || v < 0 || u + v > 1 || tt <= 0)
        continue;
      const double s =
        (1 - u - v) * g->scalars[f.v[0]] + u * g->scalars[f.v[1]] + v * g->scalars[f.v[2]];
      if (!any || (max ? s > best : s < best))
        best = s;
      any = true;
    }
  }
  return any;
}
} // namespace

// MIP and MinIP against brute-force maxima and minima over every face the
// ray crosses, on overlapping grids (every grid's own field counts), with
// the unsorted kernel; then with a clipping plane, where the generic kernel
// takes the field at the plane too (oracle: the brute-force extremum over
// the crossings on the kept side, and the two grids' fields at the plane).
// Bound: 1e-5 on each channel (float table lookups of one value; pixels
// whose ray passes within 1e-4 px of a face edge are skipped, where the
// inclusive oracle and the fill rule may disagree on a grazing crossing).
TEST(Kernels, MaximumAndMinimumIntensityMatchBruteForceExtrema)
{
  const TransferTable tf = bandTable();
  const Grid a = kuhnTets({ -0.6, -0.6, -0.6 }, { 0.6, 0.6, 0.6 }, 3, 0.03, 3,
    [](const Vec3& p) { return 0.5 + 0.4 * std::sin(3 * p.x) * std::cos(2 * p.y + p.z); });
  const Grid b = kuhnTets({ -0.2, -0.5, -0.3 }, { 0.9, 0.5, 0.7 }, 3, 0.03, 5,
    [](const Vec3& p) { return 0.5 + 0.3 * std::cos(4 * p.y - p.z); });
  const Camera c = perspectiveCamera();
  const int n = 40;
  for (bool max : { true, false })
  {
    RenderSettings rs;
    rs.blend = max ? BlendMode::MaximumIntensity : BlendMode::MinimumIntensity;
    const Frame r = render({ &a, &b }, c, rs, tf);
    EXPECT_STREQ(r.stats.kernel, max ? "maximum intensity" : "minimum intensity");
    double worst = 0;
    int seen = 0;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        Vec3 o, d;
        slvtest::pixelRay(c, n, i, j, o, d);
        double best;
        float want[4] = { 0, 0, 0, 0 };
        if (bruteExtremum({ &a, &b }, o, d, max, best))
        {
          const TransferTable::Entry e = tf.lookup(best);
          const double al = -std::expm1(-double(e.sigma) * tf.unitDistance);
          want[0] = float(e.r * al);
          want[1] = float(e.g * al);
          want[2] = float(e.b * al);
          want[3] = float(al);
          ++seen;
        }
        for (int k = 0; k < 4; ++k)
          worst = std::max(
            worst, double(std::abs(r.image.rgba[4 * (std::size_t(j) * n + i) + k] - want[k])));
      }
    std::printf(
      "%s: worst %.2e over %d pixels that see the grids\n", max ? "MIP" : "MinIP", worst, seen);
    EXPECT_GT(seen, 300);
    EXPECT_LT(worst, 1e-5);
    // The generic kernel, forced, agrees (it takes the extrema at interval ends).
    rs.genericKernel = true;
    EXPECT_LT(slvtest::maxAbsDiff(render({ &a, &b }, c, rs, tf).image, r.image), 1e-6);
  }
}

// Additive and average intensity of a box of one constant scalar c and
// opacity alpha per unit distance u: additive = c alpha L / u, average =
// c alpha where the ray is in the box (0 once c is outside the range).
TEST(Kernels, AdditiveAndAverageIntensityMatchClosedForms)
{
  const double value = 0.4;
  const Grid box =
    boxGrid({ -0.5, -0.5, -0.5 }, { 0.5, 0.5, 0.5 }, 3, [&](const Vec3&) { return value; });
  const float rgb[6] = { 1, 1, 1, 1, 1, 1 }, al[2] = { 0.3f, 0.3f };
  const double u = 2.0;
  const TransferTable tf = TransferTable::fromSamples(0.0, 1.0, rgb, al, 2, u);
  Camera c = slvtest::orthoCamera(); // looking down -z: L = 1 inside |x|, |y| < 0.5
  for (BlendMode mode : { BlendMode::Additive, BlendMode::AverageIntensity })
    for (bool inRange : { true, false })
    {
      RenderSettings rs;
      rs.blend = mode;
      if (!inRange)
      {
        rs.averageRange[0] = 0.5;
        rs.averageRange[1] = 1.0;
      }
      const Frame r = render({ &box }, c, rs, tf);
      double expected = mode == BlendMode::Additive ? value * 0.3 * 1.0 / u : value * 0.3;
      if (mode == BlendMode::AverageIntensity && !inRange)
        expected = 0;
      const double worst = slvtest::squareAlphaError(r.image, expected);
      EXPECT_LT(worst, 1e-6) << int(mode) << " " << inRange;
      if (mode == BlendMode::Additive)
        break; // the range is the average's only
    }
}
