// What both oracles are asked to render: the scalar array, the overlap
// policy and the limits of each ray. Each oracle's header documents how it
// honours them; Testing/GroundTruth adds settings of its quadrature.
#ifndef OracleOptions_h
#define OracleOptions_h

#include <string>
#include <vector>

namespace slvoracle
{
enum class Overlap
{
  Average = 0,
  Priority = 1,
  Sum = 2
};

enum class PriorityRule
{
  FinestCell = 0,
  BlockOrder = 1
};

struct Options
{
  std::string arrayName; // scalar array; empty = active scalars
  bool cellData = false; // true: the array is cell data
  Overlap overlap = Overlap::Average;
  PriorityRule priority = PriorityRule::FinestCell;
  double earlyTermination = 1.0; // stop a ray at this opacity (1 = never)
  // Optional width*height view depths (distance from the eye along the view
  // direction) where each ray ends, row 0 at the bottom; non-finite = no limit.
  const std::vector<double>* viewDepthLimit = nullptr;
  // Optional restrict box (xmin, xmax, ymin, ymax, zmin, zmax): only the parts
  // of rays inside it are integrated. nullptr = none.
  const double* clipBox = nullptr;
};
}

#endif
