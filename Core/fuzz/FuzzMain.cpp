// scanline-fuzz: the renderer at the sizes of the regressions.
#include "FuzzInputs.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  return slvfuzz::fuzzFrame(data, size, slvfuzz::Limits{});
}
