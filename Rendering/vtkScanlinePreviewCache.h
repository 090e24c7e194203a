/**
 * @class   vtkScanlinePreviewCache
 * @brief   The k-d tree preview grid of the last preview frame (thesis
 *          3.4.3), cut again only when what it was cut for changes
 *          (private to vtkScanlineVolumeMapper).
 *
 * The preview draws the tree's nodes at a depth, each a box with trilinear
 * corner values, as one grid of disjoint boxes (slv::buildPreviewGrid).
 * A camera change keeps it; a new depth, tolerance, restrict box or
 * approximation cuts it again.
 */
#ifndef vtkScanlinePreviewCache_h
#define vtkScanlinePreviewCache_h

#include "slv/Grid.h"
#include "slv/PreviewGrid.h"

class vtkScanlinePreviewCache
{
public:
  /// The preview of `approx` over `tree` for these options.
  const slv::Grid& Get(
    const slv::KdTree& tree, const slv::KdApproximation& approx, const slv::PreviewOptions& o);
  /// The boxes and largest error term of the grid Get returned last.
  const slv::PreviewInfo& GetInfo() const { return this->Info; }
  /// Forget the grid (the tree it came from is gone).
  void Reset() { *this = vtkScanlinePreviewCache(); }

private:
  slv::Grid Preview;
  const slv::KdApproximation* Source = nullptr;
  slv::PreviewOptions Options;
  slv::PreviewInfo Info;
};

#endif
