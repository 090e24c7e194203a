#include "slv/PreviewGrid.h"

#include <algorithm>
#include <cmath>

namespace slv
{
namespace
{
/// The 6 faces of a box as corner indices (Box::corner order), each wound
/// so that its normal points out of the box.
constexpr std::uint32_t kQuads[6][4] = {
  { 0, 4, 6, 2 }, // x = lo
  { 1, 3, 7, 5 }, // x = hi
  { 0, 1, 5, 4 }, // y = lo
  { 2, 6, 7, 3 }, // y = hi
  { 0, 2, 3, 1 }, // z = lo
  { 4, 5, 7, 6 }  // z = hi
};

bool drawable(const Box& b)
{
  return !b.empty() && b.hi[0] > b.lo[0] && b.hi[1] > b.lo[1] && b.hi[2] > b.lo[2];
}

void select(const KdTree& tree, const KdApproximation& approx, const PreviewOptions& opt,
  std::int32_t i, std::vector<std::int32_t>& out)
{
  const KdNode& n = tree.nodes()[i];
  if (!drawable(n.occupied) || (opt.crop && !opt.cropBox.overlaps(n.occupied)))
    return;
  if (n.leaf() || n.depth >= opt.depth || approx.error(i) <= opt.tolerance)
  {
    out.push_back(i);
    return;
  }
  select(tree, approx, opt, n.left, out);
  select(tree, approx, opt, n.right, out);
}
} // namespace

Grid buildPreviewGrid(const KdTree& tree, const KdApproximation& approx,
  const PreviewOptions& options, PreviewInfo* info)
{
  std::vector<std::int32_t> chosen;
  if (!tree.empty() && approx.nodeCount() == tree.nodes().size())
    select(tree, approx, options, 0, chosen);
  Grid g;
  g.name = "k-d tree preview";
  std::vector<Face> faces;
  faces.reserve(12 * chosen.size());
  for (std::size_t c = 0; c < chosen.size(); ++c)
  {
    const KdNode& n = tree.nodes()[chosen[c]];
    const std::uint32_t base = static_cast<std::uint32_t>(g.points.size());
    for (int k = 0; k < 8; ++k)
    {
      const Vec3 p = n.occupied.corner(k);
      g.points.push_back(p);
      g.scalars.push_back(static_cast<float>(approx.evaluate(n, chosen[c], p)));
    }
    const Vec3 d = n.occupied.corner(7) - n.occupied.corner(0);
    g.cellSize.push_back(static_cast<float>(std::sqrt(dot(d, d))));
    const std::int32_t cell = static_cast<std::int32_t>(c);
    for (const auto& q : kQuads)
    {
      // Outward normal: the outside (-1) is on the side the normal points to.
      faces.push_back({ { base + q[0], base + q[1], base + q[2] }, -1, cell });
      faces.push_back({ { base + q[0], base + q[2], base + q[3] }, -1, cell });
    }
  }
  g.faces = std::make_unique<ExplicitFaceSet>(std::move(faces));
  if (info)
  {
    info->boxes = chosen.size();
    info->maxError = 0;
    for (std::int32_t i : chosen)
      info->maxError = std::max(info->maxError, double(approx.error(i)));
  }
  for (const Vec3& p : g.points)
    g.bounds.add(p);
  return g;
}

} // namespace slv
