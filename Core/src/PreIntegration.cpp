#include "slv/PreIntegration.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>

namespace slv
{
namespace
{
// Table coordinate w = 1 - 1 / sqrt(1 + tau) in [0, 1]. Moreland and Angel's
// gamma = tau / (1 + tau) leaves psi with a square-root edge where one
// optical depth goes to infinity (psi ~ 1 / sqrt(tau_b)), which bilinear
// lookup resolves badly (error 0.016 at 256^2, measured); in w that edge
// is linear.
double gammaOf(double tau)
{
  return tau < HUGE_VAL ? 1.0 - 1.0 / std::sqrt(1.0 + tau) : 1.0;
}
double tauOf(double w)
{
  return w < 1 ? 1.0 / ((1.0 - w) * (1.0 - w)) - 1.0 : HUGE_VAL;
}
/// The chords from entry i that keep every entry between within tolerance
/// of them: per channel, an interval of slopes (per entry index) that each
/// interior entry narrows. Testing entry j is then O(1), so the greedy
/// breakpoint search is linear in the table's size, not quadratic.
class ChordCone
{
public:
  ChordCone(const std::vector<TransferTable::Entry>& e, int i, double tolColour, double tolSigma)
    : E(e)
    , I(i)
    , Tol{ tolColour, tolColour, tolColour, tolSigma }
  {
  }
  /// Entry k (> i) must stay within tolerance of the chord.
  void keep(int k)
  {
    for (int c = 0; c < 4; ++c)
    {
      const double d = value(k, c) - value(I, c);
      Lo[c] = std::max(Lo[c], (d - Tol[c]) / (k - I));
      Hi[c] = std::min(Hi[c], (d + Tol[c]) / (k - I));
    }
  }
  /// The chord from i to j keeps every entry kept so far.
  bool admits(int j) const
  {
    for (int c = 0; c < 4; ++c)
    {
      const double slope = (value(j, c) - value(I, c)) / (j - I);
      if (!(slope >= Lo[c] && slope <= Hi[c]))
        return false;
    }
    return true;
  }

private:
  double value(int k, int c) const
  {
    const TransferTable::Entry& x = E[k];
    return c == 0 ? x.r : c == 1 ? x.g : c == 2 ? x.b : x.sigma;
  }
  const std::vector<TransferTable::Entry>& E;
  int I;
  double Tol[4];
  double Lo[4] = { -HUGE_VAL, -HUGE_VAL, -HUGE_VAL, -HUGE_VAL };
  double Hi[4] = { HUGE_VAL, HUGE_VAL, HUGE_VAL, HUGE_VAL };
};
} // namespace

double PreIntegrationTable::psiExact(double tf, double tb)
{
  if (!(tf < HUGE_VAL) || !(tb < HUGE_VAL))
    return 0.0; // infinite extinction at one end: no light gets through
  // The integrand falls from 1 to exp(-(tf + tb) / 2); 3-point
  // Gauss-Legendre steps sized so that the exponent grows by at most 1/4 per
  // step (relative error ~1e-10), stopping once the rest is below e^-40 of
  // the first value.
  const double a = tf, b = 0.5 * (tb - tf);
  const auto f = [&](double u) { return std::exp(-(a * u + b * u * u)); };
  const double g = std::sqrt(0.6);
  double sum = 0, u = 0;
  while (u < 1 && a * u + b * u * u < 40)
  {
    // dE/du = a + 2 b u is linear and >= 0 on [0, 1]: bound it at both ends.
    const auto rate = [&](double x) { return std::max(1e-3, a + 2 * b * x); };
    double h = std::min(1.0 - u, std::min(1.0 / 16, 0.25 / rate(u)));
    h = std::min(h, 0.25 / rate(u + h));
    const double m = u + h / 2, r = h / 2;
    sum += r * (5 * f(m - g * r) + 8 * f(m) + 5 * f(m + g * r)) / 9;
    u += h;
  }
  return sum;
}

PreIntegrationTable::PreIntegrationTable(const TransferTable& tf, int size)
  : Size(std::min(1024, std::max(2, size)))
{
  // Breakpoints: the table's entries where its slope changes.
  const int n = static_cast<int>(tf.entries.size());
  double colourScale = 0, sigmaScale = 0;
  for (const TransferTable::Entry& e : tf.entries)
  {
    colourScale = std::max(
      { colourScale, double(std::abs(e.r)), double(std::abs(e.g)), double(std::abs(e.b)) });
    sigmaScale = std::max(sigmaScale, double(std::abs(e.sigma)));
  }
  // A chord within 1e-4 of each channel's largest value: a fortieth of an
  // 8-bit step in colour, and in extinction an optical-depth error of 1e-4
  // of the densest material's over the same distance. Any curved function
  // (extinction from a linear opacity ramp is a logarithm) would otherwise
  // make every table entry a breakpoint and every fragment many pieces.
  // Against 1e-6 this tolerance made frames faster while the RMSE against
  // the ground truth kept its printed digits (both measured in the anchors
  // report in Testing/Benchmarks).
  const double tolColour = 1e-4 * std::max(colourScale, 1e-30);
  const double tolSigma = 1e-4 * std::max(sigmaScale, 1e-30);
  const auto at = [&](int k) { return n > 1 ? tf.lo + (tf.hi - tf.lo) * k / (n - 1) : tf.lo; };
  // Greedy: each breakpoint reaches as far as the entries stay on its chord.
  for (int i = 0; i < n;)
  {
    Breaks.push_back({ at(i), tf.entries[i] });
    int j = i + 1;
    ChordCone cone(tf.entries, i, tolColour, tolSigma);
    for (; j + 1 < n; ++j)
    {
      cone.keep(j);
      if (!cone.admits(j + 1))
        break;
    }
    if (j >= n)
      break;
    if (j == n - 1)
    {
      Breaks.push_back({ at(j), tf.entries[j] });
      break;
    }
    i = j;
  }

  Psi = psiGrid(Size);
  Error = Psi->error;
}

std::shared_ptr<const PreIntegrationTable::PsiGrid> PreIntegrationTable::psiGrid(int size)
{
  static std::mutex lock;
  static std::map<int, std::shared_ptr<const PsiGrid>> cache;
  std::lock_guard<std::mutex> guard(lock);
  std::shared_ptr<const PsiGrid>& slot = cache[size];
  if (slot)
    return slot;
  auto grid = std::make_shared<PsiGrid>();
  grid->values.resize(static_cast<std::size_t>(size) * size);
  const auto wAt = [&](double i) { return i / (size - 1); };
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i)
      grid->values[static_cast<std::size_t>(j) * size + i] =
        static_cast<float>(psiExact(tauOf(wAt(i)), tauOf(wAt(j))));
  slot = grid;
  // The stated error: bilinear lookup against psi at every cell centre.
  PreIntegrationTable probe;
  probe.Size = size;
  probe.Psi = grid;
  for (int j = 0; j + 1 < size; ++j)
    for (int i = 0; i + 1 < size; ++i)
    {
      const double tf = tauOf(wAt(i + 0.5)), tb = tauOf(wAt(j + 0.5));
      grid->error = std::max(grid->error, std::abs(probe.psiTable(tf, tb) - psiExact(tf, tb)));
    }
  return slot;
}

double PreIntegrationTable::psiTable(double tf, double tb) const
{
  const double x = std::min(1.0, std::max(0.0, gammaOf(tf))) * (Size - 1);
  const double y = std::min(1.0, std::max(0.0, gammaOf(tb))) * (Size - 1);
  const int i = std::min(Size - 2, static_cast<int>(x));
  const int j = std::min(Size - 2, static_cast<int>(y));
  const double fx = x - i, fy = y - j;
  const float* p = &Psi->values[static_cast<std::size_t>(j) * Size + i];
  return (1 - fy) * ((1 - fx) * p[0] + fx * p[1]) + fy * ((1 - fx) * p[Size] + fx * p[Size + 1]);
}

} // namespace slv
