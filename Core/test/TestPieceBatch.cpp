// PieceBatch (Core/src/PieceBatch.h) against its oracle: the same pieces
// composited one at a time by compositePiece, with the kernels' per-interval
// early termination. The batch must give bit-identical colour and opacity and
// stop after the same interval, whatever the batch boundaries.
#include "PieceBatch.h"
#include "SegmentIntegrals.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

using namespace slv;

namespace
{
struct Piece
{
  TransferTable::Entry ef, eb;
  double D;
};
using Interval = std::vector<Piece>;

TransferTable smallTable()
{
  TransferTable t;
  t.lo = 0;
  t.hi = 1;
  t.entries = { { 1, 0, 0, 0.5f }, { 0, 1, 0, 4 }, { 0, 0, 1, 1 } };
  return t;
}

/// Random intervals: mostly thin pieces, some thick (the table path), some
/// intervals without pieces and some with more pieces than a batch holds.
std::vector<Interval> randomIntervals(std::mt19937& rng, int count)
{
  std::uniform_real_distribution<float> unit(0, 1);
  std::uniform_real_distribution<double> thin(0, 0.05), thick(0.3, 6);
  std::uniform_int_distribution<int> pieces(0, 4), many(30, 70);
  std::vector<Interval> out(count);
  for (Interval& iv : out)
  {
    const int n = unit(rng) < 0.05f ? many(rng) : pieces(rng);
    for (int k = 0; k < n; ++k)
    {
      Piece p;
      p.ef = { unit(rng), unit(rng), unit(rng), 2 * unit(rng) };
      p.eb = { unit(rng), unit(rng), unit(rng), 2 * unit(rng) };
      p.D = unit(rng) < 0.1f ? thick(rng) : thin(rng);
      iv.push_back(p);
    }
  }
  return out;
}

struct Result
{
  double C[3] = { 0, 0, 0 }, A = 0;
  unsigned tag = 0; ///< index + 1 of the interval the ray stopped at; 0 = none
};

/// The oracle: piece by piece, the termination test after each interval.
Result oneByOne(const std::vector<Interval>& ivs, const PreIntegrationTable& pre, double early)
{
  Result r;
  for (std::size_t i = 0; i < ivs.size(); ++i)
  {
    for (const Piece& p : ivs[i])
      compositePiece(p.ef, p.eb, p.D, pre, r.C, r.A);
    if (r.A >= early)
    {
      r.tag = static_cast<unsigned>(i + 1);
      break;
    }
  }
  return r;
}

/// As the minimal kernel drives the batch: flush when full, at the end.
Result batched(const std::vector<Interval>& ivs, const PreIntegrationTable& pre, double early,
  std::size_t flushAt)
{
  Result r;
  PieceBatch batch;
  bool stopped = false;
  for (std::size_t i = 0; i < ivs.size() && !stopped; ++i)
  {
    for (const Piece& p : ivs[i])
    {
      batch.add(p.ef, p.eb, p.D);
      if (batch.full())
        stopped = batch.flush(pre, early, r.C, r.A, r.tag);
      if (stopped)
        break;
    }
    if (stopped)
      break;
    batch.endInterval(static_cast<unsigned>(i + 1));
    if (batch.full() || batch.pieces() >= flushAt)
      stopped = batch.flush(pre, early, r.C, r.A, r.tag);
  }
  if (!stopped)
    batch.flush(pre, early, r.C, r.A, r.tag);
  return r;
}
} // namespace

TEST(PieceBatch, BitIdenticalToCompositingPieceByPiece)
{
  const PreIntegrationTable pre(smallTable(), 128);
  std::mt19937 rng(20261213);
  int stoppedRays = 0, thickPieces = 0;
  for (int ray = 0; ray < 400; ++ray)
  {
    const std::vector<Interval> ivs = randomIntervals(rng, 1 + ray % 40);
    for (const Interval& iv : ivs)
      for (const Piece& p : iv)
        thickPieces += !isThin(0.5 * (p.ef.sigma * p.D + p.eb.sigma * p.D));
    for (double early : { 0.99, 0.5, 0.0, 2.0 })
    {
      const Result want = oneByOne(ivs, pre, early);
      stoppedRays += want.tag != 0;
      for (std::size_t flushAt : { std::size_t(1), std::size_t(7), PieceBatch::kCapacity })
      {
        const Result got = batched(ivs, pre, early, flushAt);
        ASSERT_EQ(got.tag, want.tag) << "ray " << ray << " early " << early;
        for (int c = 0; c < 3; ++c)
          ASSERT_EQ(got.C[c], want.C[c]) << "ray " << ray << " channel " << c;
        ASSERT_EQ(got.A, want.A) << "ray " << ray;
      }
    }
  }
  // The cases the batch must get right all occurred.
  EXPECT_GT(stoppedRays, 100);
  EXPECT_GT(thickPieces, 100);
}

TEST(PieceBatch, StopsAtAnIntervalWithoutPiecesWhenAlreadyOpaqueEnough)
{
  // An early termination opacity of 0 stops after the first interval, even
  // one that adds nothing, as the kernels' per-interval test does.
  const PreIntegrationTable pre(smallTable(), 64);
  PieceBatch batch;
  double C[3] = { 0, 0, 0 }, A = 0;
  unsigned tag = 0;
  batch.endInterval(7);
  batch.add({ 1, 0, 0, 1 }, { 1, 0, 0, 1 }, 0.1);
  batch.endInterval(8);
  EXPECT_TRUE(batch.flush(pre, 0.0, C, A, tag));
  EXPECT_EQ(tag, 7u);
  EXPECT_EQ(A, 0.0);
  EXPECT_EQ(batch.pieces(), 0u);
}
