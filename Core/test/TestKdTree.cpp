// The k-d tree against brute force on random triangle soups (fixed seeds).
#include "slv/KdTree.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <sstream>

using namespace slv;

namespace
{
/// n triangles in [0,1]^3: mostly small, some spanning much of the cube,
/// a few degenerate (flat on an axis, or a point), a few empty IDs.
std::vector<Box> soup(unsigned seed, std::size_t n)
{
  std::mt19937 rng(seed);
  const auto u = [&] { return (rng() >> 8) * (1.0 / 16777216.0); };
  std::vector<Box> boxes(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    if (i % 97 == 13)
      continue; // an ID naming no triangle
    const double size = (i % 11 == 0) ? 0.6 : 0.03;
    const Vec3 c{ u(), u(), u() };
    for (int k = 0; k < 3; ++k)
    {
      Vec3 p{ c.x + size * (u() - 0.5), c.y + size * (u() - 0.5), c.z + size * (u() - 0.5) };
      if (i % 23 == 5)
        p.z = c.z; // flat
      if (i % 31 == 7)
        p = c; // a point
      boxes[i].add(p);
    }
  }
  return boxes;
}

std::vector<bool> bruteForce(const std::vector<Box>& boxes, const Box& q)
{
  std::vector<bool> keep(boxes.size());
  for (std::size_t i = 0; i < boxes.size(); ++i)
    keep[i] = !boxes[i].empty() && q.overlaps(boxes[i]);
  return keep;
}

/// n boxes on a grid of 1/1024 in [0,1]^3 (mostly small, some large, some
/// flat or points, some empty IDs), and reach boxes grown from them by one
/// fixed margin per side: every sum is exact, so a node's margin gives each
/// element's reach back bit for bit and the renderer's per-element test is
/// exact too.
void dyadicSoup(unsigned seed, std::size_t n, std::vector<Box>& boxes, std::vector<Box>& reach)
{
  std::mt19937 rng(seed);
  const auto cell = [&](int range) { return static_cast<int>(rng() % range); };
  const double q = 1.0 / 1024, grow[2][3] = { { 2 * q, 0, 5 * q }, { 0, 3 * q, q } };
  boxes.assign(n, Box());
  reach.assign(n, Box());
  for (std::size_t i = 0; i < n; ++i)
  {
    if (i % 89 == 3)
      continue;
    const int size = (i % 13 == 0) ? 600 : 30;
    for (int a = 0; a < 3; ++a)
    {
      const int lo = cell(1024 - size);
      const int w = (i % 17 == 4 && a == 1) || i % 29 == 6 ? 0 : cell(size + 1);
      boxes[i].lo[a] = lo * q;
      boxes[i].hi[a] = (lo + w) * q;
      reach[i].lo[a] = boxes[i].lo[a] - grow[0][a];
      reach[i].hi[a] = boxes[i].hi[a] + grow[1][a];
    }
  }
}

struct SelectionCounts
{
  std::size_t candidates = 0, kept = 0, wholeRanges = 0, partialRanges = 0;
};

/// The exact box query as the renderer makes it (Renderer.cpp, cull): the
/// ranges of KdTree::select with boxTest, a whole range kept entirely, each
/// own element of a Partial node kept when its box grown by the node's
/// margin (mayReach) overlaps the query. The kept IDs must be exactly those
/// whose reach box overlaps q by brute force, the candidates must hold them
/// all, and no ID may be listed twice: returns what is wrong ("" if nothing).
std::string selectionErrors(const KdTree& tree, const std::vector<Box>& boxes,
  const std::vector<Box>& reach, const Box& q, SelectionCounts& counts)
{
  std::vector<KdTree::Range> ranges;
  tree.select([&](const KdNode& n) { return KdTree::boxTest(n, q); }, ranges);
  std::vector<int> listed(boxes.size(), 0), kept(boxes.size(), 0);
  for (const KdTree::Range& r : ranges)
  {
    ++(r.whole ? counts.wholeRanges : counts.partialRanges);
    const Box& margin = tree.nodes()[r.node].margin;
    for (std::uint32_t k = r.begin; k < r.end; ++k)
    {
      const std::uint32_t id = tree.ids()[k];
      ++listed[id];
      Box b = boxes[id];
      for (int a = 0; a < 3; ++a)
      {
        b.lo[a] -= margin.lo[a];
        b.hi[a] += margin.hi[a];
      }
      if (r.whole || q.overlaps(b))
        ++kept[id];
    }
  }
  std::ostringstream twice, lost, missing, extra;
  for (std::size_t id = 0; id < boxes.size(); ++id)
  {
    const bool truth = !boxes[id].empty() && q.overlaps(reach[id]);
    if (listed[id] > 1)
      twice << ' ' << id;
    if (truth && listed[id] == 0)
      lost << ' ' << id;
    if (truth && kept[id] == 0)
      missing << ' ' << id;
    if (!truth && kept[id] > 0)
      extra << ' ' << id;
    counts.candidates += listed[id] > 0;
    counts.kept += kept[id] > 0;
  }
  std::string errors;
  const auto report = [&](const std::ostringstream& ids, const char* what)
  {
    if (!ids.str().empty())
      errors += std::string(what) + ":" + ids.str() + "\n";
  };
  report(twice, "listed more than once");
  report(lost, "overlapping, not among the candidates");
  report(missing, "overlapping, not kept");
  report(extra, "kept, not overlapping");
  return errors;
}

/// Queries: random boxes of every size, partly outside the root; boxes of
/// zero width on one, two and three axes (planes, lines, points) on element
/// faces and corners, where closed boxes only touch, and on the root's
/// splitting planes; boxes outside the root, touching it and one rounding
/// beyond it; the root's region and reach themselves; an empty box.
std::vector<Box> queries(unsigned seed, const std::vector<Box>& boxes, const KdTree& tree)
{
  std::mt19937 rng(seed);
  const auto u = [&] { return (rng() >> 8) * (1.0 / 16777216.0); };
  std::vector<Box> out;
  for (int k = 0; k < 300; ++k)
  {
    const double size = k % 3 == 0 ? 0.03 : (k % 3 == 1 ? 0.25 : 0.9);
    Box b;
    const Vec3 c{ u() * 1.2 - 0.1, u() * 1.2 - 0.1, u() * 1.2 - 0.1 };
    b.add(c);
    b.add(Vec3{ c.x + size * u(), c.y + size * u(), c.z + size * u() });
    out.push_back(b);
  }
  const Box& root = tree.nodes()[0].region;
  for (std::size_t id = 0; id < boxes.size() && out.size() < 420; id += 25)
  {
    const Box& e = boxes[id];
    if (e.empty())
      continue;
    Box point, line, plane;
    point.add(e.corner(static_cast<int>(id % 8))); // touches e at a corner
    out.push_back(point);
    line = root;
    line.lo[0] = line.hi[0] = e.hi[0]; // along z, on e's x face
    line.lo[1] = line.hi[1] = 0.5 * (e.lo[1] + e.hi[1]);
    out.push_back(line);
    plane = root;
    plane.lo[2] = plane.hi[2] = e.lo[2];
    out.push_back(plane);
  }
  for (int a = 0; a < 3; ++a)
  {
    Box split = root; // the root's splitting plane on each axis
    split.lo[a] = split.hi[a] = 0.5 * (root.lo[a] + root.hi[a]);
    out.push_back(split);
    Box touching = root, beyond = root, far = root;
    touching.lo[a] = root.hi[a];
    touching.hi[a] = root.hi[a] + 1;
    beyond.lo[a] = std::nextafter(tree.nodes()[0].reach.hi[a], 2.0);
    beyond.hi[a] = beyond.lo[a] + 1;
    far.hi[a] = root.lo[a] - 1;
    far.lo[a] = root.lo[a] - 2;
    out.push_back(touching);
    out.push_back(beyond);
    out.push_back(far);
  }
  out.push_back(root);
  out.push_back(tree.nodes()[0].reach);
  out.push_back(Box());
  return out;
}

struct Soup : ::testing::TestWithParam<unsigned>
{
};
} // namespace

TEST_P(Soup, EveryTriangleInExactlyOneNodeTheSmallestContainingIt)
{
  const std::vector<Box> boxes = soup(GetParam(), 3000);
  KdTree tree;
  tree.build(boxes, {}, { 16, 30 });
  ASSERT_FALSE(tree.empty());
  std::vector<int> owner(boxes.size(), -1);
  for (std::size_t i = 0; i < tree.nodes().size(); ++i)
  {
    const KdNode& n = tree.nodes()[i];
    for (std::uint32_t k = n.begin; k < n.ownEnd; ++k)
    {
      const std::uint32_t id = tree.ids()[k];
      ASSERT_LT(id, boxes.size());
      EXPECT_EQ(owner[id], -1) << "ID " << id << " in two nodes";
      owner[id] = static_cast<int>(i);
      EXPECT_TRUE(n.region.contains(boxes[id])) << "node " << i << " does not contain " << id;
      if (!n.leaf())
      {
        EXPECT_FALSE(tree.nodes()[n.left].region.contains(boxes[id]));
        EXPECT_FALSE(tree.nodes()[n.right].region.contains(boxes[id]));
      }
    }
    // Leaf threshold: inner nodes received at least 16, leaves fewer (or
    // sit at the depth limit).
    if (n.leaf())
      EXPECT_TRUE(n.end - n.begin < 16 || n.depth == 30) << i;
    else
      EXPECT_GE(n.end - n.begin, 16u) << i;
    // Bounds: exactly the union of the subtree's boxes.
    Box u;
    for (std::uint32_t k = n.begin; k < n.end; ++k)
      u.add(boxes[tree.ids()[k]]);
    for (int a = 0; a < 3; ++a)
    {
      EXPECT_EQ(u.lo[a], n.bounds.lo[a]);
      EXPECT_EQ(u.hi[a], n.bounds.hi[a]);
    }
  }
  for (std::size_t id = 0; id < boxes.size(); ++id)
    EXPECT_EQ(owner[id] >= 0, !boxes[id].empty()) << id;
  // Prefix order: the layout passes the storage check.
  KdTree copy;
  std::string why;
  EXPECT_TRUE(copy.assign(tree.nodes(), tree.ids(), boxes.size(), why)) << why;
}

TEST_P(Soup, BoxQueryReturnsExactlyTheOverlappingTriangles)
{
  const std::vector<Box> boxes = soup(GetParam(), 3000);
  KdTree tree;
  tree.build(boxes, {}, { 8, 30 });
  std::mt19937 rng(GetParam() * 7 + 1);
  const auto u = [&] { return (rng() >> 8) * (1.0 / 16777216.0); };
  for (int q = 0; q < 60; ++q)
  {
    Box query;
    query.add(Vec3{ u() * 1.2 - 0.1, u() * 1.2 - 0.1, u() * 1.2 - 0.1 });
    query.add(Vec3{ u() * 1.2 - 0.1, u() * 1.2 - 0.1, u() * 1.2 - 0.1 });
    const std::vector<bool> expect = bruteForce(boxes, query);
    std::vector<KdTree::Range> ranges;
    tree.select([&](const KdNode& n) { return KdTree::boxTest(n, query); }, ranges);
    std::vector<int> seen(boxes.size(), 0);
    for (const KdTree::Range& r : ranges)
      for (std::uint32_t k = r.begin; k < r.end; ++k)
      {
        const std::uint32_t id = tree.ids()[k];
        ++seen[id];
        if (r.whole)
          EXPECT_TRUE(expect[id]) << "whole subtree holds non-overlapping " << id;
      }
    std::size_t kept = 0, candidates = 0;
    for (std::size_t id = 0; id < boxes.size(); ++id)
    {
      EXPECT_LE(seen[id], 1) << "ID listed twice: " << id;
      if (expect[id])
        EXPECT_EQ(seen[id], 1) << "query " << q << " lost " << id;
      // The exact answer: candidates filtered by their own box.
      kept += seen[id] && query.overlaps(boxes[id]);
      candidates += seen[id];
    }
    std::size_t truth = 0;
    for (bool e : expect)
      truth += e;
    EXPECT_EQ(kept, truth);
    EXPECT_LE(candidates, boxes.size());
  }
}

// Exact equality with brute force (nanoflann's test, here for box queries),
// not only the count of the overlapping IDs: no ID missing, none extra
// after the per-element test, none twice, every one among the candidates.
TEST_P(Soup, ExactBoxQueryEqualsBruteForceIdForId)
{
  const std::vector<Box> boxes = soup(GetParam(), 3000);
  KdTree tree;
  tree.build(boxes, {}, { 8, 30 });
  ASSERT_FALSE(tree.empty());
  SelectionCounts counts;
  std::size_t truth = 0;
  for (const Box& q : queries(GetParam() * 5 + 3, boxes, tree))
  {
    EXPECT_EQ(selectionErrors(tree, boxes, boxes, q, counts), "")
      << "query [" << q.lo[0] << ", " << q.hi[0] << "] x [" << q.lo[1] << ", " << q.hi[1] << "] x ["
      << q.lo[2] << ", " << q.hi[2] << "]";
    for (const Box& e : boxes)
      truth += !e.empty() && q.overlaps(e);
  }
  EXPECT_EQ(counts.kept, truth);
  // Both paths ran, and the per-element test removed candidates.
  EXPECT_GT(counts.wholeRanges, 0u);
  EXPECT_GT(counts.partialRanges, 0u);
  EXPECT_GT(counts.candidates, counts.kept);
}

// The same with reach boxes larger than the element boxes, unevenly per
// side: the tree places elements by their boxes but must select by reach,
// and the per-element test grows each box by its node's margin.
TEST_P(Soup, ExactBoxQueryByReachEqualsBruteForceIdForId)
{
  std::vector<Box> boxes, reach;
  dyadicSoup(GetParam(), 3000, boxes, reach);
  KdTree tree;
  tree.build(boxes, {}, { 8, 30 }, [&](std::uint32_t i) { return reach[i]; });
  ASSERT_FALSE(tree.empty());
  SelectionCounts counts;
  for (const Box& q : queries(GetParam() * 5 + 4, boxes, tree))
    EXPECT_EQ(selectionErrors(tree, boxes, reach, q, counts), "")
      << "query [" << q.lo[0] << ", " << q.hi[0] << "] x [" << q.lo[1] << ", " << q.hi[1] << "] x ["
      << q.lo[2] << ", " << q.hi[2] << "]";
  EXPECT_GT(counts.wholeRanges, 0u);
  EXPECT_GT(counts.partialRanges, 0u);
  EXPECT_GT(counts.candidates, counts.kept);
}

// The check above catches a tree that selects wrongly: a node whose reach
// misses one of its elements, a zeroed margin, an ID stored twice.
TEST(KdTree, ExactSelectionCheckCatchesACorruptTree)
{
  std::vector<Box> boxes, reach;
  dyadicSoup(9, 2000, boxes, reach);
  KdTree good;
  good.build(boxes, {}, { 8, 30 }, [&](std::uint32_t i) { return reach[i]; });
  const std::vector<Box> all = queries(11, boxes, good);
  const auto check = [&](const KdTree& t)
  {
    SelectionCounts counts;
    std::string errors;
    for (const Box& q : all)
      errors += selectionErrors(t, boxes, reach, q, counts);
    return errors;
  };
  EXPECT_EQ(check(good), "");
  std::string why;
  KdTree bad;
  {
    // A leaf's reach shrunk to its first element's box.
    auto nodes = good.nodes();
    std::size_t leaf = 0;
    while (!(nodes[leaf].leaf() && nodes[leaf].end - nodes[leaf].begin > 2))
      ++leaf;
    nodes[leaf].reach = boxes[good.ids()[nodes[leaf].begin]];
    ASSERT_TRUE(bad.assign(nodes, good.ids(), boxes.size(), why)) << why;
    EXPECT_NE(check(bad).find("not among the candidates"), std::string::npos);
  }
  {
    auto nodes = good.nodes();
    for (KdNode& n : nodes)
      for (int a = 0; a < 3; ++a)
        n.margin.lo[a] = n.margin.hi[a] = 0;
    ASSERT_TRUE(bad.assign(nodes, good.ids(), boxes.size(), why)) << why;
    EXPECT_NE(check(bad).find("overlapping, not kept"), std::string::npos);
  }
  {
    auto ids = good.ids();
    ids[1] = ids[0];
    ASSERT_TRUE(bad.assign(good.nodes(), ids, boxes.size(), why)) << why;
    EXPECT_NE(check(bad).find("listed more than once"), std::string::npos);
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, Soup, ::testing::Values(1u, 2u, 3u, 42u));

TEST(KdTree, IdenticalBoxesStopAtTheDepthLimit)
{
  std::vector<Box> boxes(500);
  for (Box& b : boxes)
    b.add(Vec3{ 0.25, 0.25, 0.25 });
  boxes[0].add(Vec3{ 1, 1, 1 }); // gives the root a region
  KdTree tree;
  tree.build(boxes, {}, { 4, 12 });
  int deepest = 0;
  for (const KdNode& n : tree.nodes())
    deepest = std::max(deepest, n.depth);
  EXPECT_EQ(deepest, 12);
  EXPECT_EQ(tree.ids().size(), boxes.size());
}

TEST(KdTree, AssignRejectsCorruptStorage)
{
  const std::vector<Box> boxes = soup(5, 400);
  KdTree tree;
  tree.build(boxes, {}, { 8, 30 });
  ASSERT_GT(tree.nodes().size(), 3u);
  std::string why;
  KdTree t;
  {
    auto ids = tree.ids();
    ids[3] = static_cast<std::uint32_t>(boxes.size()); // beyond the ID space
    EXPECT_FALSE(t.assign(tree.nodes(), ids, boxes.size(), why));
    EXPECT_NE(why.find("beyond"), std::string::npos) << why;
  }
  {
    auto nodes = tree.nodes();
    std::swap(nodes[0].left, nodes[0].right); // children out of prefix order
    EXPECT_FALSE(t.assign(nodes, tree.ids(), boxes.size(), why));
  }
  {
    auto nodes = tree.nodes();
    nodes[1].end += 1; // ranges no longer tile
    EXPECT_FALSE(t.assign(nodes, tree.ids(), boxes.size(), why));
  }
  {
    auto nodes = tree.nodes();
    nodes.back().left = 0; // a cycle
    EXPECT_FALSE(t.assign(nodes, tree.ids(), boxes.size(), why));
  }
  EXPECT_TRUE(t.empty());
  EXPECT_TRUE(t.assign(tree.nodes(), tree.ids(), boxes.size(), why)) << why;
}
