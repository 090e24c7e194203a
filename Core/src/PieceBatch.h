// One pixel's pre-integrated pieces, composited in batches: each piece's
// terms for a whole batch in one vectorised loop, then the accumulation.
#pragma once

#include "SegmentIntegrals.h"

#include "slv/PreIntegration.h"
#include "slv/TransferTable.h"

#include <cstddef>

namespace slv
{

/// A piece's opacity and colour (pieceTerms) depend only on the piece;
/// only the front-to-back accumulation (3.1.6) runs from one piece to the
/// next. Composited one at a time, each piece's two series wait on nothing
/// yet run serially with the accumulation; here they run for a whole batch
/// in one loop the compiler vectorises (the shape of the floor's bare loop),
/// thick pieces are redone with expm1 and the psi table, and then the
/// accumulation walks the batch. Term for term compositePiece's arithmetic
/// in the same order, so the pixels are bit-identical to the generic
/// kernel's.
///
/// Early termination stays per interval, as in the kernels: each interval's
/// end is recorded, and flush() stops after the first interval that leaves
/// the opacity at or above the limit (the rest of the batch is dropped).
class PieceBatch
{
public:
  /// Pieces held before a flush; an interval with more pieces (many
  /// breakpoints) flushes in the middle.
  static constexpr std::size_t kCapacity = 32;

  void clear()
  {
    Pieces = 0;
    Ends = 0;
  }
  bool full() const { return Pieces == kCapacity || Ends == kCapacity; }
  std::size_t pieces() const { return Pieces; }

  /// A piece of length D from entry ef to entry eb.
  void add(const TransferTable::Entry& ef, const TransferTable::Entry& eb, double D)
  {
    Rf[Pieces] = ef.r;
    Gf[Pieces] = ef.g;
    Bf[Pieces] = ef.b;
    Rb[Pieces] = eb.r;
    Gb[Pieces] = eb.g;
    Bb[Pieces] = eb.b;
    Tf[Pieces] = double(ef.sigma) * D;
    Tb[Pieces] = double(eb.sigma) * D;
    ++Pieces;
  }
  /// The current interval ends here; `tag` is handed back by flush() if
  /// the ray stops at this interval (the kernel's error count so far).
  void endInterval(unsigned tag)
  {
    EndAfter[Ends] = Pieces;
    EndTag[Ends] = tag;
    ++Ends;
  }

  /// One interval (forEachPiece's pieces of [s0, s1] over length L), then
  /// its end, flushing whenever the batch fills: how the kernels drive it.
  /// True when a flush stopped the ray; then `errors` is the count handed
  /// in with the interval it stopped at.
  bool addInterval(const PreIntegrationTable& pre, double s0, const TransferTable::Entry& e0,
    double s1, const TransferTable::Entry& e1, double L, double early, double C[3], double& A,
    unsigned& errors)
  {
    bool stopped = false;
    forEachPiece(pre, s0, e0, s1, e1, L,
      [&](const TransferTable::Entry& ef, const TransferTable::Entry& eb, double D)
      {
        if (stopped)
          return;
        add(ef, eb, D);
        if (full())
          stopped = flush(pre, early, C, A, errors);
      });
    if (stopped)
      return true;
    endInterval(errors);
    return full() && flush(pre, early, C, A, errors);
  }

  /// Composites the batch into (C, A) and empties it. True when the ray
  /// stopped (A >= early at an interval's end); then `tag` is that
  /// interval's.
  bool flush(const PreIntegrationTable& pre, double early, double C[3], double& A, unsigned& tag)
  {
    const std::size_t n = Pieces;
    // Every piece by the series: no branch and no call, so this vectorises.
    for (std::size_t k = 0; k < n; ++k)
    {
      const PieceTerms t =
        pieceTerms<true>({ Rf[k], Gf[k], Bf[k], 0 }, { Rb[k], Gb[k], Bb[k], 0 }, Tf[k], Tb[k], pre);
      Op[k] = t.opacity;
      R[k] = t.r;
      G[k] = t.g;
      B[k] = t.b;
    }
    // The thick ones (rare at screen resolution) again, as compositePiece.
    for (std::size_t k = 0; k < n; ++k)
      if (!isThin(0.5 * (Tf[k] + Tb[k])))
      {
        const PieceTerms t = pieceTerms<false>(
          { Rf[k], Gf[k], Bf[k], 0 }, { Rb[k], Gb[k], Bb[k], 0 }, Tf[k], Tb[k], pre);
        Op[k] = t.opacity;
        R[k] = t.r;
        G[k] = t.g;
        B[k] = t.b;
      }
    std::size_t e = 0;
    bool stopped = false;
    for (std::size_t k = 0; k <= n && !stopped; ++k)
    {
      // Intervals ending after k pieces: the kernels' termination test.
      for (; e < Ends && EndAfter[e] == k; ++e)
        if (A >= early)
        {
          tag = EndTag[e];
          stopped = true;
          break;
        }
      if (stopped || k == n)
        break;
      const double w = 1 - A;
      C[0] += w * R[k];
      C[1] += w * G[k];
      C[2] += w * B[k];
      A += w * Op[k];
    }
    clear();
    return stopped;
  }

private:
  std::size_t Pieces = 0, Ends = 0;
  float Rf[kCapacity], Gf[kCapacity], Bf[kCapacity];
  float Rb[kCapacity], Gb[kCapacity], Bb[kCapacity];
  double Tf[kCapacity], Tb[kCapacity];
  double Op[kCapacity], R[kCapacity], G[kCapacity], B[kCapacity];
  std::size_t EndAfter[kCapacity];
  unsigned EndTag[kCapacity];
};

} // namespace slv
