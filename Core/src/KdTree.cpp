#include "slv/KdTree.h"

#include <algorithm>
#include <sstream>

namespace slv
{
namespace
{
constexpr int kMaxStoredDepth = 64; // assign(): bounds the traversal's recursion

struct Builder
{
  const std::vector<Box>& elements;
  const std::vector<Box>& volumes;
  const std::function<Box(std::uint32_t)>& reach;
  KdTree::BuildOptions options;
  std::vector<KdNode>& nodes;
  std::vector<std::uint32_t>& ids;
  std::vector<std::uint32_t> scratch;

  /// Builds the subtree for ids[b, e) in `region`; `vols` lists the volume
  /// boxes overlapping the region. Returns the node's index.
  std::int32_t node(const Box& region, int depth, std::uint32_t b, std::uint32_t e,
    const std::vector<std::uint32_t>& vols)
  {
    const std::int32_t self = static_cast<std::int32_t>(nodes.size());
    nodes.emplace_back();
    {
      KdNode& n = nodes.back();
      n.region = region;
      n.begin = b;
      n.end = e;
      n.depth = depth;
      for (std::uint32_t v : vols)
        n.occupied.add(volumes[v].intersection(region));
    }
    Box own, ownReach, margin;
    for (int a = 0; a < 3; ++a)
      margin.lo[a] = margin.hi[a] = 0;
    const auto addOwn = [&](std::uint32_t from, std::uint32_t to)
    {
      for (std::uint32_t k = from; k < to; ++k)
      {
        const Box& e = elements[ids[k]];
        const Box r = reach ? reach(ids[k]) : e;
        own.add(e);
        ownReach.add(r);
        for (int a = 0; a < 3; ++a)
        {
          margin.lo[a] = std::max(margin.lo[a], e.lo[a] - r.lo[a]);
          margin.hi[a] = std::max(margin.hi[a], r.hi[a] - e.hi[a]);
        }
      }
    };
    if (e - b < options.leafThreshold || depth >= options.maxDepth)
    {
      addOwn(b, e);
      nodes[self].ownEnd = e;
      nodes[self].bounds = own;
      nodes[self].reach = ownReach;
      nodes[self].reach.add(own);
      nodes[self].margin = margin;
      return self;
    }
    // 3.4.1: an element wholly on the lesser side goes left, wholly on the
    // greater side right, otherwise it stays. Stable, so each node's own
    // IDs stay ascending.
    const int a = depth % 3;
    const double split = 0.5 * (region.lo[a] + region.hi[a]);
    const auto side = [&](const Box& box)
    { return box.hi[a] <= split ? 1 : (box.lo[a] >= split ? 2 : 0); };
    scratch.clear();
    std::uint32_t count[3] = { 0, 0, 0 };
    for (int pass = 0; pass < 3; ++pass)
      for (std::uint32_t k = b; k < e; ++k)
        if (side(elements[ids[k]]) == pass)
        {
          scratch.push_back(ids[k]);
          ++count[pass];
        }
    std::copy(scratch.begin(), scratch.end(), ids.begin() + b);
    const std::uint32_t ownEnd = b + count[0], leftEnd = ownEnd + count[1];
    addOwn(b, ownEnd);

    Box leftRegion = region, rightRegion = region;
    leftRegion.hi[a] = split;
    rightRegion.lo[a] = split;
    std::vector<std::uint32_t> leftVols, rightVols;
    for (std::uint32_t v : vols)
    {
      if (volumes[v].lo[a] < split)
        leftVols.push_back(v);
      if (volumes[v].hi[a] > split)
        rightVols.push_back(v);
    }
    const std::int32_t l = node(leftRegion, depth + 1, ownEnd, leftEnd, leftVols);
    leftVols = {};
    const std::int32_t r = node(rightRegion, depth + 1, leftEnd, e, rightVols);
    KdNode& n = nodes[self];
    n.ownEnd = ownEnd;
    n.left = l;
    n.right = r;
    n.bounds = own;
    n.bounds.add(nodes[l].bounds);
    n.bounds.add(nodes[r].bounds);
    n.reach = ownReach;
    n.reach.add(own);
    n.margin = margin;
    n.reach.add(nodes[l].reach);
    n.reach.add(nodes[r].reach);
    return self;
  }
};

void visit(const std::vector<KdNode>& nodes, std::int32_t i,
  const std::function<KdTree::Overlap(const KdNode&)>& test, std::vector<KdTree::Range>& out)
{
  const KdNode& n = nodes[i];
  if (n.begin == n.end)
    return;
  const KdTree::Overlap o = test(n);
  if (o == KdTree::Overlap::Outside)
    return;
  if (o == KdTree::Overlap::Inside)
  {
    out.push_back({ n.begin, n.end, true, i });
    return;
  }
  if (n.ownEnd > n.begin)
    out.push_back({ n.begin, n.ownEnd, false, i });
  if (!n.leaf())
  {
    visit(nodes, n.left, test, out);
    visit(nodes, n.right, test, out);
  }
}
} // namespace

void KdTree::build(const std::vector<Box>& elements, const std::vector<Box>& volumes,
  const BuildOptions& options, const std::function<Box(std::uint32_t)>& reach)
{
  Nodes.clear();
  Ids.clear();
  ElementCount = elements.size();
  Box root;
  for (std::uint32_t i = 0; i < elements.size(); ++i)
    if (!elements[i].empty())
    {
      Ids.push_back(i);
      root.add(elements[i]);
    }
  std::vector<std::uint32_t> vols;
  for (std::uint32_t v = 0; v < volumes.size(); ++v)
    if (!volumes[v].empty())
    {
      vols.push_back(v);
      root.add(volumes[v]);
    }
  if (root.empty())
    return;
  BuildOptions opt = options;
  opt.leafThreshold = std::max<std::uint32_t>(1, opt.leafThreshold);
  opt.maxDepth = std::min(std::max(0, opt.maxDepth), kMaxStoredDepth);
  Builder b{ elements, volumes, reach, opt, Nodes, Ids, {} };
  b.node(root, 0, 0, static_cast<std::uint32_t>(Ids.size()), vols);
}

void KdTree::select(
  const std::function<Overlap(const KdNode&)>& test, std::vector<Range>& out) const
{
  out.clear();
  if (!Nodes.empty())
    visit(Nodes, 0, test, out);
}

KdTree::Overlap KdTree::boxTest(const KdNode& node, const Box& box)
{
  if (node.reach.empty() || !box.overlaps(node.reach))
    return Overlap::Outside;
  return box.contains(node.reach) ? Overlap::Inside : Overlap::Partial;
}

bool KdTree::assign(std::vector<KdNode> nodes, std::vector<std::uint32_t> ids,
  std::size_t elementCount, std::string& why)
{
  Nodes.clear();
  Ids.clear();
  ElementCount = 0;
  std::ostringstream err;
  const std::size_t nn = nodes.size();
  if (nn == 0 && !ids.empty())
    err << "IDs without nodes";
  else if (nn > 0 && (nodes[0].begin != 0 || nodes[0].end != ids.size() || nodes[0].depth != 0))
    err << "the root does not span all " << ids.size() << " IDs";
  for (std::size_t i = 0; i < nn && err.str().empty(); ++i)
  {
    const KdNode& n = nodes[i];
    if (!(n.begin <= n.ownEnd && n.ownEnd <= n.end && n.end <= ids.size()) || n.depth < 0 ||
        n.depth > kMaxStoredDepth)
      err << "node " << i << " has an invalid range or depth";
    else if (n.leaf() != (n.right < 0) || (n.leaf() && n.ownEnd != n.end))
      err << "node " << i << " is neither a leaf nor an inner node";
    else if (!n.leaf())
    {
      // Prefix order: the left child follows its parent, the right child
      // follows the left subtree, and their ranges tile the parent's.
      const std::size_t l = n.left, r = n.right;
      if (l != i + 1 || r <= l || r >= nn)
        err << "node " << i << " has children out of prefix order";
      else if (nodes[l].depth != n.depth + 1 || nodes[r].depth != n.depth + 1 ||
               nodes[l].begin != n.ownEnd || nodes[l].end != nodes[r].begin ||
               nodes[r].end != n.end)
        err << "node " << i << "'s children do not tile its range";
    }
  }
  for (std::size_t k = 0; k < ids.size() && err.str().empty(); ++k)
    if (ids[k] >= elementCount)
      err << "ID " << ids[k] << " is beyond the " << elementCount << " triangles";
  if (!err.str().empty())
  {
    why = err.str();
    return false;
  }
  Nodes = std::move(nodes);
  Ids = std::move(ids);
  ElementCount = elementCount;
  return true;
}

} // namespace slv
