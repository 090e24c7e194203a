// scanline-fuzz-kdtree: the k-d tree, culling, preview and face sets that no
// builder made.
#include "FuzzInputs.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  return slvfuzz::fuzzKdTree(data, size);
}
