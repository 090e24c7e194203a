// The k-d tree over the scene's triangles (thesis 3.4.1, 3.4.2).
#pragma once

#include "slv/Box.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace slv
{

/// One node. Regions bisect their parent's region along axis depth % 3
/// (x, y, z, x, ...: the thesis' fixed dimensional order).
struct KdNode
{
  Box region; ///< the node's region; the root's is the bounds of all boxes
  Box bounds; ///< union of the element boxes of the subtree (empty: none)
  Box reach;  ///< union of the elements' reach boxes (see build); contains bounds
  /// How far an own element's reach may exceed its own box: lo[a] and hi[a]
  /// are the largest such margins below and above on axis a (>= 0). Lets a
  /// partial node test its own elements one by one from their boxes alone.
  Box margin;
  Box occupied; ///< region clipped to the volume boxes overlapping it (the preview's box)
  std::uint32_t begin = 0;  ///< ids()[begin, ownEnd): the node's own elements,
  std::uint32_t ownEnd = 0; ///< ids()[begin, end): its whole subtree (prefix order)
  std::uint32_t end = 0;
  std::int32_t left = -1, right = -1; ///< both -1 for a leaf
  std::int32_t depth = 0;
  bool leaf() const { return left < 0; }
  int axis() const { return depth % 3; }
};

/// Elements (triangle IDs) live in the smallest node whose region wholly
/// contains their box, after Greene: an element is passed to a child only
/// when all of it lies on that child's side of the splitting plane, so no
/// element is ever split or duplicated. IDs sit in one array in prefix
/// order, so any subtree is one contiguous range.
class KdTree
{
public:
  struct BuildOptions
  {
    /// A node receiving fewer elements than this is a leaf (3.4.1).
    std::uint32_t leafThreshold = 64;
    /// Deepest level; guards against boxes that no plane separates.
    int maxDepth = 30;
  };

  /// elements[i] is the box of ID i; empty boxes (IDs naming no triangle,
  /// non-finite coordinates) are left out of the tree. volumes: boxes of the
  /// cells, used only for each node's `occupied` box (may be empty).
  /// reach(i), if given, is a box around element i that the restrict-box
  /// test must respect (a triangle's two cells); it does not affect where
  /// the element is placed. Without it, reach = bounds.
  void build(const std::vector<Box>& elements, const std::vector<Box>& volumes,
    const BuildOptions& options, const std::function<Box(std::uint32_t)>& reach = {});

  enum class Overlap
  {
    Outside, ///< no element of the subtree can be kept
    Partial, ///< keep the node's own elements and look at the children
    Inside   ///< keep the whole subtree
  };
  struct Range
  {
    std::uint32_t begin, end; ///< into ids()
    bool whole;               ///< a whole subtree classified Inside
    std::int32_t node;        ///< the node it comes from
  };
  /// Thesis 3.4.2: ranges of IDs a traversal keeps. Partial nodes give
  /// their own segment (a superset: each element may still be tested);
  /// Inside nodes give their whole subtree; Outside subtrees are skipped.
  void select(const std::function<Overlap(const KdNode&)>& test, std::vector<Range>& out) const;
  /// The restrict-box test on a node's reach.
  static Overlap boxTest(const KdNode& node, const Box& box);

  /// Adopts nodes and IDs from storage (e.g. arrays attached to a dataset),
  /// checking every index and range first: on failure returns false with
  /// the reason, and the tree is left empty.
  bool assign(std::vector<KdNode> nodes, std::vector<std::uint32_t> ids, std::size_t elementCount,
    std::string& why);

  const std::vector<KdNode>& nodes() const { return Nodes; }
  const std::vector<std::uint32_t>& ids() const { return Ids; }
  /// Size of the ID space the tree was built for (elements.size()).
  std::size_t elementCount() const { return ElementCount; }
  bool empty() const { return Nodes.empty(); }
  std::size_t memoryBytes() const
  {
    return Nodes.capacity() * sizeof(KdNode) + Ids.capacity() * sizeof(std::uint32_t);
  }

private:
  std::vector<KdNode> Nodes;
  std::vector<std::uint32_t> Ids;
  std::size_t ElementCount = 0;
};

} // namespace slv
