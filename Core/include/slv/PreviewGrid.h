// The approximate preview of thesis 3.4.3: k-d tree nodes drawn as boxes.
#pragma once

#include "slv/Grid.h"
#include "slv/KdApproximation.h"
#include "slv/KdTree.h"

namespace slv
{

struct PreviewOptions
{
  int depth = 4;        ///< deepest level drawn (a leaf above it is drawn as is)
  double tolerance = 0; ///< a node whose error is at most this is drawn whole
  bool crop = false;    ///< skip nodes outside the restrict box
  Box cropBox;
};

/// The cut of the tree that the options select, as one grid of disjoint
/// boxes (each node's occupied box, 12 triangles, corner values from the
/// node's trilinear approximation). The renderer draws it like any grid;
/// front-to-back compositing there is the thesis' back-to-front drawing
/// in reverse.
struct PreviewInfo
{
  std::size_t boxes = 0;
  double maxError = 0; ///< the largest error term of the drawn nodes
};
Grid buildPreviewGrid(const KdTree& tree, const KdApproximation& approx,
  const PreviewOptions& options, PreviewInfo* info = nullptr);

} // namespace slv
