// Pre-integrated segments: exact for a scalar linear along the segment and
// the transfer table's piecewise-linear colour and extinction, up to the
// resolution of one table (Moreland & Angel's partial pre-integration).
#pragma once

#include "slv/TransferTable.h"

#include <cstddef>
#include <memory>
#include <vector>

namespace slv
{

/// A transfer table reduced to the scalars where its slope changes, and the
/// table of psi, the mean transmittance over a segment whose extinction
/// goes linearly from tau_f to tau_b (optical depths over the whole
/// segment):
///   psi(tau_f, tau_b) = integral_0^1 exp(-tau_f u - (tau_b - tau_f) u^2 / 2) du.
/// On a piece where extinction s and colour c are linear, light emitted in
/// proportion to extinction reaches the front as
///   C = c_f (1 - psi) + c_b (psi - zeta),  zeta = exp(-(tau_f + tau_b) / 2),
/// and the piece's opacity is 1 - zeta exactly; only psi comes from the
/// table, looked up bilinearly in w = 1 - 1 / sqrt(1 + tau) in [0, 1].
/// psi does not depend on the transfer function: its table is computed once
/// per size and process and shared (measured build times in
/// Testing/Benchmarks); a new transfer function only finds new breakpoints.
class PreIntegrationTable
{
public:
  /// Built from `tf` with a size x size psi table (size clamped to 2..1024).
  PreIntegrationTable(const TransferTable& tf, int size);

  struct Breakpoint
  {
    double s;
    TransferTable::Entry e;
  };
  /// Scalars where the table's slope changes, ascending, with the table's
  /// values there; between two of them everything is linear in s. Outside
  /// the first and last the table is constant (it clamps).
  const std::vector<Breakpoint>& breakpoints() const { return Breaks; }
  double psi(double tauFront, double tauBack) const;
  /// The largest difference between a table lookup and psi computed
  /// directly, found at the centres of the table's cells (where bilinear
  /// interpolation is worst) when the table was built.
  double statedError() const { return Error; }
  int size() const { return Size; }
  /// The psi table's bytes (shared by all tables of this size) and the
  /// breakpoints' bytes (this table's own).
  std::size_t psiBytes() const { return Psi->values.size() * sizeof(float); }
  std::size_t breakpointBytes() const { return Breaks.capacity() * sizeof(Breakpoint); }
  /// psi by direct quadrature (for the table and for tests).
  static double psiExact(double tauFront, double tauBack);

private:
  PreIntegrationTable() = default;
  struct PsiGrid
  {
    std::vector<float> values; ///< size x size, w_f fastest
    double error = 0;
  };
  static std::shared_ptr<const PsiGrid> psiGrid(int size);
  std::vector<Breakpoint> Breaks;
  std::shared_ptr<const PsiGrid> Psi;
  int Size = 0;
  double Error = 0;
};

} // namespace slv
