// Small helpers shared by the benchmark tools (accuracy/, anchors/, effect-costs/).
#ifndef ScanlineBenchmarkUtil_h
#define ScanlineBenchmarkUtil_h

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkNew.h>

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

/// Counts the errors VTK objects report (a mapper refusing its input):
/// watch(o) adds the observer.
struct ErrorCounter
{
  int errors = 0;
  vtkNew<vtkCallbackCommand> cb;
  ErrorCounter()
  {
    cb->SetClientData(this);
    cb->SetCallback([](vtkObject*, unsigned long, void* self, void*)
      { ++static_cast<ErrorCounter*>(self)->errors; });
  }
  void watch(vtkObject* o) { o->AddObserver(vtkCommand::ErrorEvent, cb); }
};

/// Differences of an image from a reference (premultiplied RGBA doubles of
/// one size): RMSE and largest absolute error over all channels, PSNR in dB
/// (a non-finite value counts as an error of 1).
struct Errors
{
  double rmse = 0, maxErr = 0, psnr = 0;
};

inline Errors compare(const std::vector<double>& a, const std::vector<double>& ref)
{
  Errors e;
  if (a.size() != ref.size() || ref.empty())
  {
    e.rmse = e.maxErr = std::nan("");
    return e;
  }
  double s = 0;
  for (std::size_t k = 0; k < ref.size(); ++k)
  {
    const double d = std::isfinite(a[k]) ? a[k] - ref[k] : 1.0;
    s += d * d;
    e.maxErr = std::max(e.maxErr, std::abs(d));
  }
  e.rmse = std::sqrt(s / ref.size());
  e.psnr = e.rmse > 0 ? 20 * std::log10(1.0 / e.rmse) : 999;
  return e;
}

} // namespace slvbench

#endif
