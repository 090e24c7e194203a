// scanline-bench: the tool of the shuttle studies phases/, memory/, culling/
// and preview/ (one file each; what they share is ShuttleBench.h). Not a
// test: nothing here passes or fails on time.
//
//   scanline-bench phases  [--runs N] [--size N] [--scale S] [--zoom Z]
//   scanline-bench memory  [--size N] [--scale S]
//   scanline-bench culling [--runs N] [--size N] [--scale S]
//   scanline-bench preview [--runs N] [--size N] [--scale S]
#include "ShuttleBench.h"

#include <sstream>

int main(int argc, char* argv[])
{
  using namespace shuttlebench;
  Args a;
  std::ostringstream cmd;
  cmd << "scanline-bench";
  for (int i = 1; i < argc; ++i)
    cmd << " " << argv[i];
  a.command = cmd.str();
  if (argc < 2)
  {
    std::cerr << "usage: scanline-bench phases|memory|culling|preview [--runs N] [--size N] "
                 "[--scale S] [--zoom Z]\n";
    return 2;
  }
  a.mode = argv[1];
  for (int i = 2; i + 1 < argc; i += 2)
  {
    const std::string k = argv[i];
    const double v = std::atof(argv[i + 1]);
    if (k == "--runs")
      a.runs = std::max(1, static_cast<int>(v));
    else if (k == "--size")
      a.size = std::max(8, static_cast<int>(v));
    else if (k == "--scale")
      a.scale = v;
    else if (k == "--zoom")
      a.zoom = v;
    else
    {
      std::cerr << "unknown option " << k << "\n";
      return 2;
    }
  }
  if (a.mode == "phases")
    phases(a);
  else if (a.mode == "memory")
    memoryReport(a);
  else if (a.mode == "culling")
    culling(a);
  else if (a.mode == "preview")
    preview(a);
  else
  {
    std::cerr << "unknown mode " << a.mode << "\n";
    return 2;
  }
  return 0;
}
