// libFuzzer target for the k-d tree (thesis 3.4; Testing/Stability.md case
// 9): grids from the builders and grids whose triangles no builder made (any
// faces between any points and cells: open, inconsistently oriented, both
// sides one cell), then
// - the tree built with any leaf size and depth: every triangle in exactly
//   one node, whose region holds its box and whose reach holds its reach;
// - restrict-box queries against brute force: nothing lost, nothing twice;
// - the tree's storage read back, and read back with values changed (the
//   arrays a dataset carries are input like any other);
// - culling: a frame with the tree is the frame without it, bit for bit,
//   with and without a restrict box that holds the whole scene;
// - the approximation: each node's error term bounds its samples'
//   deviation, and never grows from a node to its children;
// - the preview of any depth, tolerance and crop rendered like any grid.
// Any failed check aborts, and libFuzzer reports the input.
#include "FuzzInputs.h"

#include "slv/KdApproximation.h"
#include "slv/KdTree.h"
#include "slv/PreviewGrid.h"
#include "slv/SceneIndex.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <memory>
#include <string>

namespace slvfuzz
{
namespace
{
[[noreturn]] void fail(const char* what, std::size_t a = 0, std::size_t b = 0)
{
  std::fprintf(stderr, "k-d tree fuzz: %s (%zu, %zu)\n", what, a, b);
  std::abort();
}

/// A volume grid as a caller other than the builders could hand it over:
/// finite points, any faces between them and any cells, in range.
slv::Grid rawGrid(FuzzedDataProvider& in, const Limits& limits)
{
  slv::Grid g;
  g.name = "raw";
  const int np = in.ConsumeIntegralInRange<int>(1, limits.points);
  for (int k = 0; k < np; ++k)
    g.points.push_back(k > 0 && in.ConsumeIntegralInRange<int>(0, 7) == 0
                         ? g.points[in.ConsumeIntegralInRange<int>(0, k - 1)]
                         : slv::Vec3{ in.ConsumeFloatingPointInRange<double>(-1, 1),
                             in.ConsumeFloatingPointInRange<double>(-1, 1),
                             in.ConsumeFloatingPointInRange<double>(-1, 1) });
  const int nc = in.ConsumeIntegralInRange<int>(0, limits.cells);
  g.cellScalars = in.ConsumeBool();
  for (int k = g.cellScalars ? nc : np; k > 0; --k)
    g.scalars.push_back(in.ConsumeFloatingPointInRange<float>(-0.5f, 1.5f));
  for (int k = 0; k < nc; ++k)
    g.cellSize.push_back(in.ConsumeFloatingPointInRange<float>(0, 4));
  std::vector<slv::Face> faces(in.ConsumeIntegralInRange<int>(0, 3 * limits.cells));
  for (slv::Face& f : faces)
  {
    for (std::uint32_t& v : f.v)
      v = in.ConsumeIntegralInRange<std::uint32_t>(0, np - 1);
    f.cellPos = in.ConsumeIntegralInRange<std::int32_t>(-1, nc - 1);
    f.cellNeg = in.ConsumeIntegralInRange<std::int32_t>(-1, nc - 1);
  }
  g.faces = std::make_unique<slv::ExplicitFaceSet>(std::move(faces));
  if (in.ConsumeBool())
    for (const slv::Vec3& p : g.points)
      g.bounds.add(p);
  return g;
}

slv::Box anyBox(FuzzedDataProvider& in, const slv::Box& scene)
{
  switch (in.ConsumeIntegralInRange<int>(0, 3))
  {
    case 0:
      return scene; // the root's region
    case 1:
    {
      slv::Box b; // zero width along some axes
      b.add(anyPoint(in));
      return b;
    }
    default:
    {
      slv::Box b;
      b.add(anyPoint(in));
      b.add(anyPoint(in));
      return b;
    }
  }
}

/// Every triangle with a box in exactly one node, the smallest holding it.
void checkStructure(
  const slv::KdTree& tree, const slv::SceneBoxes& sb, const slv::SceneReach* reach)
{
  std::vector<int> seen(sb.triangles.size(), 0);
  for (const slv::KdNode& n : tree.nodes())
    for (std::uint32_t k = n.begin; k < n.ownEnd; ++k)
    {
      const std::uint32_t id = tree.ids()[k];
      if (id >= seen.size() || seen[id]++)
        fail("an ID out of range or in two nodes", id);
      const slv::Box& b = sb.triangles[id];
      if (!n.region.contains(b) || !n.bounds.contains(b))
        fail("a node's region or bounds do not hold its own triangle", id);
      if (reach && !n.reach.contains((*reach)(id)))
        fail("a node's reach does not hold its triangle's", id);
    }
  for (std::size_t id = 0; id < seen.size(); ++id)
    if (seen[id] != (sb.triangles[id].empty() ? 0 : 1))
      fail("a triangle with a box not in the tree, or one without in it", id);
}

/// Restrict-box queries against brute force: every triangle whose reach
/// meets the box is kept, none twice.
void checkQuery(const slv::KdTree& tree, const slv::SceneBoxes& sb,
  const std::function<slv::Box(std::uint32_t)>& reach, const slv::Box& q)
{
  std::vector<slv::KdTree::Range> ranges;
  tree.select([&](const slv::KdNode& n) { return slv::KdTree::boxTest(n, q); }, ranges);
  std::vector<int> kept(sb.triangles.size(), 0);
  for (const slv::KdTree::Range& r : ranges)
    for (std::uint32_t k = r.begin; k < r.end; ++k)
      if (kept[tree.ids()[k]]++)
        fail("a query keeps a triangle twice", tree.ids()[k]);
  for (std::uint32_t id = 0; id < sb.triangles.size(); ++id)
    if (!sb.triangles[id].empty() && !kept[id] && reach(id).overlaps(q))
      fail("a query loses a triangle whose reach meets the box", id);
}

/// Storage read back as is, and with one value changed: refused, or a tree
/// whose queries stay in bounds.
void checkStorage(FuzzedDataProvider& in, const slv::KdTree& tree)
{
  slv::KdTree copy;
  std::string why;
  if (!copy.assign(tree.nodes(), tree.ids(), tree.elementCount(), why))
    fail("a built tree does not read back");
  if (copy.nodes().size() != tree.nodes().size() || copy.ids() != tree.ids())
    fail("a tree reads back different");
  std::vector<slv::KdNode> nodes = tree.nodes();
  std::vector<std::uint32_t> ids = tree.ids();
  for (int k = in.ConsumeIntegralInRange<int>(0, 3); k > 0; --k)
  {
    if (!nodes.empty() && in.ConsumeBool())
    {
      slv::KdNode& n = nodes[in.ConsumeIntegralInRange<std::size_t>(0, nodes.size() - 1)];
      const std::int64_t v = in.ConsumeIntegralInRange<std::int64_t>(-2, nodes.size() + 2);
      switch (in.ConsumeIntegralInRange<int>(0, 5))
      {
        case 0:
          n.begin = static_cast<std::uint32_t>(v);
          break;
        case 1:
          n.ownEnd = static_cast<std::uint32_t>(v);
          break;
        case 2:
          n.end = static_cast<std::uint32_t>(v);
          break;
        case 3:
          n.left = static_cast<std::int32_t>(v);
          break;
        case 4:
          n.right = static_cast<std::int32_t>(v);
          break;
        default:
          n.depth = static_cast<std::int32_t>(v);
          break;
      }
    }
    else if (!ids.empty())
      ids[in.ConsumeIntegralInRange<std::size_t>(0, ids.size() - 1)] =
        in.ConsumeIntegralInRange<std::uint32_t>(0, ids.size() + 2);
  }
  slv::KdTree changed;
  if (changed.assign(std::move(nodes), std::move(ids), tree.elementCount(), why))
  {
    slv::Box all;
    all.lo[0] = all.lo[1] = all.lo[2] = -INFINITY;
    all.hi[0] = all.hi[1] = all.hi[2] = INFINITY;
    std::vector<slv::KdTree::Range> ranges;
    changed.select([&](const slv::KdNode& n) { return slv::KdTree::boxTest(n, all); }, ranges);
    for (const slv::KdTree::Range& r : ranges)
      if (r.begin > r.end || r.end > changed.ids().size())
        fail("an accepted tree gives a range out of bounds", r.begin, r.end);
  }
}

bool inRegion(const slv::Box& r, const slv::Vec3& p)
{
  return p.x >= r.lo[0] && p.x <= r.hi[0] && p.y >= r.lo[1] && p.y <= r.hi[1] && p.z >= r.lo[2] &&
         p.z <= r.hi[2];
}

/// Each node's error bounds the deviation of the samples in its (closed)
/// region from its function; children never worse than their parent.
void checkApproximation(const slv::KdTree& tree, const slv::KdApproximation& approx,
  const std::vector<slv::Vec3>& pos, const std::vector<float>& val)
{
  const auto& nodes = tree.nodes();
  if (approx.nodeCount() != nodes.size())
    fail("approximation of another size", approx.nodeCount(), nodes.size());
  std::vector<double> scale(nodes.size(), 1.0);
  for (std::size_t i = 0; i < nodes.size(); ++i)
  {
    const float err = approx.error(i);
    for (int k = 0; k < 8; ++k)
    {
      if (!std::isfinite(approx.corners(i)[k]))
        fail("a corner value is not finite", i, k);
      scale[i] = std::max(scale[i], std::abs(double(approx.corners(i)[k])));
    }
    if (!(err >= 0) || !std::isfinite(err))
      fail("an error term is negative or not finite", i);
    for (std::int32_t c : { nodes[i].left, nodes[i].right })
      if (c >= 0 && approx.error(c) > err)
        fail("a child's error term exceeds its parent's", i, c);
  }
  // Each sample down the nodes whose region holds it (both sides of a
  // splitting plane it lies on): samples x depth, not samples x nodes.
  std::vector<std::int32_t> stack;
  for (std::size_t s = 0; s < pos.size(); ++s)
  {
    stack.assign(1, 0);
    while (!stack.empty())
    {
      const std::int32_t i = stack.back();
      stack.pop_back();
      if (!inRegion(nodes[i].region, pos[s]))
        continue;
      const double dev = std::abs(approx.evaluate(nodes[i], i, pos[s]) - val[s]);
      // The corners are stored as float: allow their rounding. An error
      // term of FLT_MAX is saturated: at least that.
      if (approx.error(i) < std::numeric_limits<float>::max() &&
          dev > approx.error(i) + 1e-5 * (scale[i] + std::abs(val[s])))
        fail("a sample deviates beyond its node's error term", i, s);
      if (!nodes[i].leaf())
      {
        stack.push_back(nodes[i].left);
        stack.push_back(nodes[i].right);
      }
    }
  }
  slv::KdApproximation copy;
  std::string why;
  if (!copy.assign(approx.cornerData(), approx.errorData(), nodes.size(), why))
    fail("an approximation does not read back");
}

/// Faces in range: what the renderer trusts of every grid it is given.
void checkFaces(const slv::Grid& g, const char* what)
{
  if (g.scalars.size() != (g.cellScalars ? g.numberOfCells() : g.points.size()) && !g.surface)
    fail(what, g.scalars.size(), g.points.size());
  const std::int64_t cells = static_cast<std::int64_t>(g.numberOfCells());
  slv::Face f;
  for (std::size_t t = 0; g.faces && t < g.faces->size(); ++t)
    if (g.faces->face(t, f))
    {
      for (std::uint32_t v : f.v)
        if (v >= g.points.size())
          fail(what, t, v);
      for (std::int32_t c : { f.cellPos, f.cellNeg })
        if (c < -1 || c >= cells)
          fail(what, t, static_cast<std::size_t>(c));
    }
}

bool sameImage(const slv::Image& a, const slv::Image& b)
{
  return std::equal(a.rgba.begin(), a.rgba.end(), b.rgba.begin(), b.rgba.end(),
    [](float x, float y) { return x == y || (std::isnan(x) && std::isnan(y)); });
}
} // namespace

int fuzzKdTree(const std::uint8_t* data, std::size_t size)
{
  FuzzedDataProvider in(data, size);
  const Limits limits{ 6, 250, 120, 80, 24, 16, 48, true };
  std::vector<slv::Grid> grids, nanCells;
  for (int g = in.ConsumeIntegralInRange<int>(1, 3); g > 0; --g)
    switch (in.ConsumeIntegralInRange<int>(0, 2))
    {
      case 0:
        grids.push_back(rawGrid(in, limits));
        break;
      case 1:
        grids.push_back(structured(in, limits, nanCells));
        break;
      default:
        grids.push_back(unstructured(in, limits, nanCells));
        break;
    }
  std::vector<const slv::Grid*> ptrs;
  for (const slv::Grid& g : grids)
  {
    checkFaces(g, "a grid's faces or scalars out of range");
    ptrs.push_back(&g);
  }

  const slv::SceneBoxes sb = slv::sceneBoxes(ptrs);
  const slv::SceneReach reach(ptrs, sb);
  const bool withReach = in.ConsumeBool();
  slv::KdTree::BuildOptions options;
  options.leafThreshold = in.ConsumeIntegralInRange<std::uint32_t>(1, 64);
  options.maxDepth = in.ConsumeIntegralInRange<int>(0, 30);
  slv::KdTree tree;
  if (withReach)
    tree.build(sb.triangles, sb.cells, options, reach);
  else
    tree.build(sb.triangles, sb.cells, options);
  checkStructure(tree, sb, withReach ? &reach : nullptr);
  const std::function<slv::Box(std::uint32_t)> reachOf = [&](std::uint32_t id)
  { return withReach ? reach(id) : sb.triangles[id]; };
  slv::Box scene = tree.empty() ? slv::Box{} : tree.nodes()[0].region;
  for (int k = in.ConsumeIntegralInRange<int>(1, 4); k > 0; --k)
    checkQuery(tree, sb, reachOf, anyBox(in, scene));
  checkStorage(in, tree);

  // Culling changes no bit of the frame, with or without a restrict box
  // that holds the whole scene.
  slv::Camera cam;
  cam.position = { in.ConsumeFloatingPointInRange<double>(-4, 4),
    in.ConsumeFloatingPointInRange<double>(-4, 4), in.ConsumeFloatingPointInRange<double>(2, 6) };
  cam.parallel = in.ConsumeBool();
  cam.viewAngle = in.ConsumeFloatingPointInRange<double>(1, 60); // zoomed in: subtrees off screen
  cam.parallelScale = in.ConsumeFloatingPointInRange<double>(0.05, 2);
  const int w = in.ConsumeIntegralInRange<int>(1, limits.image);
  const int h = in.ConsumeIntegralInRange<int>(1, limits.image);
  const slv::ScreenTransform xf(cam, w, h, w, h, slv::Vec3{});
  if (!xf.valid())
    return 0;
  const float rgb[6] = { 1, 0, 0, 0, 0, 1 };
  const float alpha[2] = { in.ConsumeFloatingPointInRange<float>(0, 1),
    in.ConsumeFloatingPointInRange<float>(0, 1) };
  const slv::TransferTable tf = slv::TransferTable::fromSamples(0, 1, rgb, alpha, 2, 1.0);
  slv::RenderSettings rs;
  rs.threads = 1;
  rs.overlap = static_cast<slv::OverlapPolicy>(in.ConsumeIntegralInRange<int>(0, 2));
  if (in.ConsumeBool())
  {
    rs.crop = true;
    for (int a = 0; a < 3; ++a)
    {
      rs.cropBox.lo[a] = -1e30;
      rs.cropBox.hi[a] = 1e30;
    }
  }
  slv::Image plain, culled;
  slv::RenderStats s0, s1;
  slv::Renderer().render(ptrs, xf, tf, rs, nullptr, plain, s0);
  checkImage(plain, xf, "the frame without the tree");
  checkThreads(ptrs, xf, tf, rs, {}, plain);
  rs.tree = &tree;
  slv::Renderer().render(ptrs, xf, tf, rs, nullptr, culled, s1);
  if (!s1.treeMismatch && !sameImage(plain, culled))
    fail("culling with the tree changes the frame", s1.culledTriangles);
  checkThreads(ptrs, xf, tf, rs, {}, culled);
  // A restrict box that cuts the scene: no bit to compare with, but the
  // frame must stay sound.
  rs.crop = true;
  rs.cropBox = anyBox(in, scene);
  slv::Image cut;
  slv::Renderer().render(ptrs, xf, tf, rs, nullptr, cut, s1);
  checkImage(cut, xf, "the frame culled to a restrict box");

  // The approximation from every grid's finite point samples, and the
  // preview it draws.
  std::vector<slv::Vec3> pos;
  std::vector<float> val;
  for (const slv::Grid& g : grids)
    if (!g.cellScalars && g.scalars.size() == g.points.size())
      for (std::size_t p = 0; p < g.points.size(); ++p)
        if (std::isfinite(g.scalars[p]) && std::isfinite(g.points[p].x) &&
            std::isfinite(g.points[p].y) && std::isfinite(g.points[p].z))
        {
          pos.push_back(g.points[p]);
          val.push_back(g.scalars[p]);
        }
  if (tree.empty())
    return 0;
  slv::KdApproximation approx;
  approx.build(tree, pos, val);
  checkApproximation(tree, approx, pos, val);
  slv::PreviewOptions po;
  po.depth = in.ConsumeIntegralInRange<int>(0, 64);
  po.tolerance = in.ConsumeBool() ? 0.0 : anyDouble(in);
  po.crop = in.ConsumeBool();
  po.cropBox = anyBox(in, scene);
  slv::PreviewInfo info;
  const slv::Grid preview = slv::buildPreviewGrid(tree, approx, po, &info);
  checkFaces(preview, "a preview's faces out of range");
  if (info.boxes * 12 != preview.faces->size())
    fail("a preview of another number of boxes", info.boxes, preview.faces->size());
  rs.tree = nullptr;
  rs.crop = false;
  slv::Image im;
  slv::RenderStats st;
  slv::Renderer().render({ &preview }, xf, tf, rs, nullptr, im, st);
  checkImage(im, xf, "the preview");
  checkThreads({ &preview }, xf, tf, rs, {}, im);
  return 0;
}

} // namespace slvfuzz
