#include "vtkScanlinePreviewCache.h"

const slv::Grid& vtkScanlinePreviewCache::Get(
  const slv::KdTree& tree, const slv::KdApproximation& approx, const slv::PreviewOptions& o)
{
  const slv::PreviewOptions& was = this->Options;
  const bool sameBox =
    !o.crop || (was.cropBox.contains(o.cropBox) && o.cropBox.contains(was.cropBox));
  if (this->Source != &approx || was.depth != o.depth || was.tolerance != o.tolerance ||
      was.crop != o.crop || !sameBox)
  {
    this->Preview = slv::buildPreviewGrid(tree, approx, o, &this->Info);
    this->Source = &approx;
    this->Options = o;
  }
  return this->Preview;
}
