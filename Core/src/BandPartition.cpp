#include "slv/BandPartition.h"

#include "YBuckets.h"

#include <algorithm>
#include <cmath>

namespace slv
{

int BandPartition::owner(int line) const
{
  // The last process whose range starts at or before the line; empty ranges
  // before it are skipped by upper_bound.
  const auto it = std::upper_bound(first.begin(), first.end() - 1, line);
  return std::max(0, static_cast<int>(it - first.begin()) - 1);
}

BandPartition BandPartition::even(int height, int processes)
{
  BandPartition p;
  processes = std::max(1, processes);
  height = std::max(0, height);
  const int bands = (height + YBuckets::kBandLines - 1) / YBuckets::kBandLines;
  p.first.resize(processes + 1);
  for (int r = 0; r <= processes; ++r)
  {
    const long long band = static_cast<long long>(bands) * r / processes;
    p.first[r] = std::min(height, static_cast<int>(band * YBuckets::kBandLines));
  }
  return p;
}

BandPartition BandPartition::balanced(
  int height, int processes, const std::vector<double>& bandCost)
{
  processes = std::max(1, processes);
  height = std::max(0, height);
  const int bands = (height + YBuckets::kBandLines - 1) / YBuckets::kBandLines;
  if (static_cast<int>(bandCost.size()) != bands)
    return even(height, processes);
  const auto cost = [&](int b)
  {
    const double c = bandCost[b];
    return std::isfinite(c) && c > 0 ? c : 0.0;
  };
  double total = 0;
  for (int b = 0; b < bands; ++b)
    total += cost(b);
  if (!(total > 0) || !std::isfinite(total))
    return even(height, processes);
  // Process r ends at the first band boundary where the running cost
  // reaches r+1 shares: each boundary is placed once, left to right.
  BandPartition p;
  p.first.assign(processes + 1, height);
  p.first[0] = 0;
  double run = 0;
  int b = 0;
  for (int r = 1; r < processes; ++r)
  {
    const double target = total * r / processes;
    while (b < bands && run + 0.5 * cost(b) < target)
      run += cost(b++);
    p.first[r] = std::min(height, b * YBuckets::kBandLines);
  }
  return p;
}

} // namespace slv
