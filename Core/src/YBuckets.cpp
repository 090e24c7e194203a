#include "YBuckets.h"

#include <algorithm>
#include <cmath>

namespace slv
{

void YBuckets::build(const FrameData& frame, int width, int height)
{
  const std::size_t total = frame.triangleOffset.back();
  std::vector<std::int32_t> bucketOf(total, -1); // the thesis' bucket_clip_info
  std::vector<std::int32_t> lastOf(total, -1);
  const int bandCount = (height + kBandLines - 1) / kBandLines;
  carryOffsets.assign(static_cast<std::size_t>(bandCount) + 1, 0);
  offsets.assign(static_cast<std::size_t>(height) + 1, 0);
  nearClipped = 0;

  for (std::size_t g = 0; g < frame.grids.size(); ++g)
  {
    const FaceSet& faces = *frame.grids[g]->faces;
    const std::size_t vbase = frame.vertexOffset[g];
    const std::size_t tbase = frame.triangleOffset[g];
    Face f;
    for (std::size_t id = 0; id < faces.size(); ++id)
    {
      if (!faces.face(id, f))
        continue;
      const std::size_t a = vbase + f.v[0], b = vbase + f.v[1], c = vbase + f.v[2];
      if (!frame.projected[a] || !frame.projected[b] || !frame.projected[c])
      {
        ++nearClipped;
        continue;
      }
      const ScreenVertex& A = frame.screen[a];
      const ScreenVertex& B = frame.screen[b];
      const ScreenVertex& C = frame.screen[c];
      const double ylo = std::min({ A.y, B.y, C.y }), yhi = std::max({ A.y, B.y, C.y });
      const double xlo = std::min({ A.x, B.x, C.x }), xhi = std::max({ A.x, B.x, C.x });
      const int j0 = std::max(0, firstCenterAtOrAbove(ylo));
      const int j1 = std::min(height - 1, lastCenterBelow(yhi));
      const int i0 = std::max(0, firstCenterAtOrAbove(xlo));
      const int i1 = std::min(width - 1, lastCenterBelow(xhi));
      if (j0 > j1 || i0 > i1)
        continue; // crosses no scan-line or no pixel centre (3.1.1)
      bucketOf[tbase + id] = j0;
      lastOf[tbase + id] = j1;
      ++offsets[j0 + 1];
      for (int b = j0 / kBandLines + 1; b <= j1 / kBandLines; ++b)
        ++carryOffsets[b + 1];
    }
  }
  for (int j = 0; j < height; ++j)
    offsets[j + 1] += offsets[j];
  ids.resize(offsets[height]);
  std::vector<std::size_t> fill(offsets.begin(), offsets.end() - 1);
  for (int b = 0; b < bandCount; ++b)
    carryOffsets[b + 1] += carryOffsets[b];
  carryIds.resize(carryOffsets[bandCount]);
  std::vector<std::size_t> carryFill(carryOffsets.begin(), carryOffsets.end() - 1);
  for (std::size_t t = 0; t < total; ++t)
  {
    if (bucketOf[t] < 0)
      continue;
    ids[fill[bucketOf[t]]++] = static_cast<std::uint32_t>(t);
    for (int b = bucketOf[t] / kBandLines + 1; b <= lastOf[t] / kBandLines; ++b)
      carryIds[carryFill[b]++] = static_cast<std::uint32_t>(t);
  }
}

} // namespace slv
