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
/// and the piece's opacity is 1 - zeta exactly; psi comes from its series
/// on thin pieces, else from the table, looked up bilinearly in
/// w = 1 - 1 / sqrt(1 + tau) in [0, 1].
/// psi does not depend on the transfer function: its table is computed once
/// per size and process and shared (its build time: the anchors report in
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
  /// psi: by its series where the piece is thin (mean optical depth at most
  /// kSeriesDepth, error below 1e-7), else from the table.
  double psi(double tauFront, double tauBack) const
  {
    return 0.5 * (tauFront + tauBack) <= kSeriesDepth ? psiSeries(tauFront, tauBack)
                                                      : psiTable(tauFront, tauBack);
  }
  /// Pieces up to this mean optical depth (tau_f + tau_b) / 2 use series.
  static constexpr double kSeriesDepth = 0.2;
  /// psi's Taylor series to fifth order in the optical depths, for
  /// tau_f, tau_b >= 0. The exponent a u + b u^2 (a = tau_f,
  /// b = (tau_b - tau_f) / 2) never exceeds y = (tau_f + tau_b) / 2 on
  /// [0, 1], so the alternating remainder is below y^6 / 720: 9e-8 at
  /// kSeriesDepth. Thin pieces are most pieces at screen resolution (the
  /// profile in the anchors report in Testing/Benchmarks), and this costs no
  /// square root and no memory access.
  static double psiSeries(double tauFront, double tauBack)
  {
    const double a = tauFront, b = 0.5 * (tauBack - tauFront);
    // Each order's terms sum_k C(n, k) a^(n-k) b^k / (n! (n + k + 1)), by
    // multiplying with reciprocals (a division would cost as much as all
    // the rest).
    constexpr double c1[] = { 1.0 / 2, 1.0 / 3 };
    constexpr double c2[] = { 1.0 / 6, 1.0 / 4, 1.0 / 10 };
    constexpr double c3[] = { 1.0 / 24, 1.0 / 10, 1.0 / 12, 1.0 / 42 };
    constexpr double c4[] = { 1.0 / 120, 1.0 / 36, 1.0 / 28, 1.0 / 48, 1.0 / 216 };
    constexpr double c5[] = { 1.0 / 720, 1.0 / 168, 1.0 / 96, 1.0 / 108, 1.0 / 240, 1.0 / 1320 };
    const double t1 = c1[0] * a + c1[1] * b;
    const double t2 = (c2[0] * a + c2[1] * b) * a + c2[2] * b * b;
    const double t3 = ((c3[0] * a + c3[1] * b) * a + c3[2] * b * b) * a + c3[3] * b * b * b;
    const double t4 = (((c4[0] * a + c4[1] * b) * a + c4[2] * b * b) * a + c4[3] * b * b * b) * a +
                      c4[4] * b * b * b * b;
    const double t5 = ((((c5[0] * a + c5[1] * b) * a + c5[2] * b * b) * a + c5[3] * b * b * b) * a +
                        c5[4] * b * b * b * b) *
                        a +
                      c5[5] * b * b * b * b * b;
    return 1 - t1 + t2 - t3 + t4 - t5;
  }
  /// psi looked up bilinearly in the table (any optical depths).
  double psiTable(double tauFront, double tauBack) const;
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
