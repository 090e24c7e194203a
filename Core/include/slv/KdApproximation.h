// Per-node approximations of one scalar field (thesis 3.4.1, 3.4.3).
#pragma once

#include "slv/KdTree.h"

#include <string>
#include <vector>

namespace slv
{

/// For every node of a KdTree: the values at the 8 corners of its region of
/// the trilinear function closest (least squares) to the field samples in
/// the region, and an error term, the largest deviation of a sample from it.
/// A node with too few samples to determine 8 values leans on its parent's
/// function (a small ridge towards it), and one with no samples inherits the
/// parent's function and error: the approximation is defined everywhere.
/// Corners and error terms are finite floats: a fit that reaches beyond
/// float's range saturates there, and an error term of FLT_MAX means at
/// least that much.
class KdApproximation
{
public:
  /// samples: positions and finite values (a point field's points, or a
  /// cell field's cell centres).
  void build(
    const KdTree& tree, const std::vector<Vec3>& positions, const std::vector<float>& values);

  /// Corner k in Box::corner(k) order (bit 0: x, bit 1: y, bit 2: z).
  const float* corners(std::size_t node) const { return &Corners[8 * node]; }
  float error(std::size_t node) const { return Errors[node]; }
  /// The node's trilinear function at p (clamped to the region).
  double evaluate(const KdNode& node, std::size_t index, const Vec3& p) const;

  /// Adopts stored values (8 corners and 1 error per node) after checking
  /// their sizes and finiteness; false with the reason otherwise.
  bool assign(
    std::vector<float> corners, std::vector<float> errors, std::size_t nodeCount, std::string& why);
  const std::vector<float>& cornerData() const { return Corners; }
  const std::vector<float>& errorData() const { return Errors; }
  std::size_t nodeCount() const { return Errors.size(); }

private:
  std::vector<float> Corners;
  std::vector<float> Errors;
};

} // namespace slv
