// Small helpers shared by the benchmark tools in Testing/Benchmarks.
#ifndef ScanlineBenchmarkUtil_h
#define ScanlineBenchmarkUtil_h

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace slvbench
{

/// "a,b,,c" -> {"a", "b", "c"}.
inline std::vector<std::string> split(const std::string& s)
{
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty())
      out.push_back(item);
  return out;
}

/// The median (NaN for none): what every report takes of repeated frames.
inline double median(std::vector<double> v)
{
  if (v.empty())
    return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

} // namespace slvbench

#endif
