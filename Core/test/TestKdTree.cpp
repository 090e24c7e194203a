// The k-d tree against brute force on random triangle soups (fixed seeds).
#include "slv/KdTree.h"

#include <gtest/gtest.h>

#include <random>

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
