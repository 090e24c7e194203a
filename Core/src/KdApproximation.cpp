#include "slv/KdApproximation.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace slv
{
namespace
{
constexpr double kFloatMax = std::numeric_limits<float>::max();

/// Local coordinates of p in the region, in [0, 1] (0.5 on a flat axis).
void local(const Box& r, const Vec3& p, double t[3])
{
  const double c[3] = { p.x, p.y, p.z };
  for (int a = 0; a < 3; ++a)
  {
    const double w = r.hi[a] - r.lo[a];
    t[a] = w > 0 ? std::min(1.0, std::max(0.0, (c[a] - r.lo[a]) / w)) : 0.5;
  }
}

/// The 8 trilinear weights of corner k (Box::corner order).
void weights(const double t[3], double w[8])
{
  for (int k = 0; k < 8; ++k)
    w[k] = ((k & 1) ? t[0] : 1 - t[0]) * ((k & 2) ? t[1] : 1 - t[1]) * ((k & 4) ? t[2] : 1 - t[2]);
}

/// Solves the 8x8 symmetric positive definite system M x = b (Cholesky).
void solve8(double M[8][8], double b[8], double x[8])
{
  double L[8][8] = {};
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j <= i; ++j)
    {
      double s = M[i][j];
      for (int k = 0; k < j; ++k)
        s -= L[i][k] * L[j][k];
      L[i][j] = i == j ? std::sqrt(std::max(s, 1e-300)) : s / L[j][j];
    }
  double y[8];
  for (int i = 0; i < 8; ++i)
  {
    double s = b[i];
    for (int k = 0; k < i; ++k)
      s -= L[i][k] * y[k];
    y[i] = s / L[i][i];
  }
  for (int i = 8; i-- > 0;)
  {
    double s = y[i];
    for (int k = i + 1; k < 8; ++k)
      s -= L[k][i] * x[k];
    x[i] = s / L[i][i];
  }
}

struct Fitter
{
  const KdTree& tree;
  const std::vector<Vec3>& pos;
  const std::vector<float>& val;
  std::vector<float>& corners;
  std::vector<float>& errors;

  double maxDeviation(
    const Box& region, const double c[8], const std::vector<std::uint32_t>& samples) const
  {
    double worst = 0, t[3], w[8];
    for (std::uint32_t s : samples)
    {
      local(region, pos[s], t);
      weights(t, w);
      double f = 0;
      for (int k = 0; k < 8; ++k)
        f += w[k] * c[k];
      worst = std::max(worst, std::abs(f - val[s]));
    }
    return worst;
  }

  /// `prior`: the parent's function at this node's corners; `inherited`:
  /// the parent's error. `samples`: the samples in the (closed) region.
  void fit(std::size_t i, const double prior[8], float inherited,
    const std::vector<std::uint32_t>& samples)
  {
    const KdNode& n = tree.nodes()[i];
    double c[8];
    float err = inherited;
    if (samples.empty())
      std::copy(prior, prior + 8, c);
    else
    {
      // Least squares with a small ridge towards the parent: exact for a
      // trilinear field, and well posed with fewer than 8 samples. The
      // root's prior is only the mean, so its ridge is negligible.
      const double lambda = (i == 0 ? 1e-9 : 1e-4) * (1.0 + samples.size());
      double M[8][8] = {}, b[8] = {};
      for (int k = 0; k < 8; ++k)
      {
        M[k][k] = lambda;
        b[k] = lambda * prior[k];
      }
      double t[3], w[8];
      for (std::uint32_t s : samples)
      {
        local(n.region, pos[s], t);
        weights(t, w);
        for (int r = 0; r < 8; ++r)
        {
          b[r] += w[r] * val[s];
          for (int q = 0; q <= r; ++q)
            M[r][q] += w[r] * w[q];
        }
      }
      for (int r = 0; r < 8; ++r)
        for (int q = r + 1; q < 8; ++q)
          M[r][q] = M[q][r];
      solve8(M, b, c);
      // A fit may extrapolate to its corners beyond float's range (samples
      // near its limit): stored corners saturate there, and the error term
      // is measured against what is stored.
      for (double& v : c)
        v = std::clamp(v, -kFloatMax, kFloatMax);
      // A child keeps its parent's function (restricted to it, still
      // trilinear) unless its own fit deviates less from its samples: so
      // the error term never grows from a node to its children, and a
      // deeper preview is never worse by that measure.
      const double own = maxDeviation(n.region, c, samples);
      const double inheritedHere = i == 0 ? own : maxDeviation(n.region, prior, samples);
      if (inheritedHere < own)
        std::copy(prior, prior + 8, c);
      // The parent's function deviates from this node's samples, a subset
      // of its own, by at most the parent's error; more is the rounding of
      // restricting it to this region, so the parent's error caps the term.
      err = static_cast<float>(std::min(kFloatMax,
        i == 0 ? own : std::min({ own, inheritedHere, static_cast<double>(inherited) })));
    }
    for (int k = 0; k < 8; ++k)
      corners[8 * i + k] = static_cast<float>(c[k]);
    errors[i] = err;
    if (n.leaf())
      return;
    // Samples on the splitting plane belong to both closed halves.
    const int a = n.axis();
    const double split = tree.nodes()[n.left].region.hi[a];
    for (int side = 0; side < 2; ++side)
    {
      const std::size_t child = side == 0 ? n.left : n.right;
      std::vector<std::uint32_t> sub;
      for (std::uint32_t s : samples)
      {
        const double x = a == 0 ? pos[s].x : (a == 1 ? pos[s].y : pos[s].z);
        if (side == 0 ? x <= split : x >= split)
          sub.push_back(s);
      }
      double childPrior[8], t[3], w[8];
      const Box& cr = tree.nodes()[child].region;
      for (int k = 0; k < 8; ++k)
      {
        local(n.region, cr.corner(k), t);
        weights(t, w);
        childPrior[k] = 0;
        for (int q = 0; q < 8; ++q)
          childPrior[k] += w[q] * c[q];
      }
      fit(child, childPrior, err, sub);
    }
  }
};
} // namespace

void KdApproximation::build(
  const KdTree& tree, const std::vector<Vec3>& positions, const std::vector<float>& values)
{
  const std::size_t nn = tree.nodes().size();
  Corners.assign(8 * nn, 0.0f);
  Errors.assign(nn, 0.0f);
  if (nn == 0)
    return;
  std::vector<std::uint32_t> samples;
  double mean = 0;
  const Box& root = tree.nodes()[0].region;
  for (std::uint32_t s = 0; s < positions.size() && s < values.size(); ++s)
    if (std::isfinite(values[s]) && root.contains(positions[s]))
    {
      samples.push_back(s);
      mean += values[s];
    }
  if (!samples.empty())
    mean /= samples.size();
  const double prior[8] = { mean, mean, mean, mean, mean, mean, mean, mean };
  Fitter f{ tree, positions, values, Corners, Errors };
  f.fit(0, prior, 0.0f, samples);
}

double KdApproximation::evaluate(const KdNode& node, std::size_t index, const Vec3& p) const
{
  double t[3], w[8];
  local(node.region, p, t);
  weights(t, w);
  double f = 0;
  for (int k = 0; k < 8; ++k)
    f += w[k] * Corners[8 * index + k];
  return f;
}

bool KdApproximation::assign(
  std::vector<float> corners, std::vector<float> errors, std::size_t nodeCount, std::string& why)
{
  Corners.clear();
  Errors.clear();
  if (corners.size() != 8 * nodeCount || errors.size() != nodeCount)
  {
    why = "approximation sizes do not match the tree's " + std::to_string(nodeCount) + " nodes";
    return false;
  }
  for (float v : corners)
    if (!std::isfinite(v))
    {
      why = "approximation has non-finite corner values";
      return false;
    }
  for (float v : errors)
    if (!(v >= 0) || !std::isfinite(v))
    {
      why = "approximation has an invalid error term";
      return false;
    }
  Corners = std::move(corners);
  Errors = std::move(errors);
  return true;
}

} // namespace slv
