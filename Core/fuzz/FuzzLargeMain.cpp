// scanline-fuzz-large: the renderer on inputs of hundreds of points and
// images of up to 96 x 96.
#include "FuzzInputs.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  return slvfuzz::fuzzFrame(data, size, slvfuzz::Limits::large());
}
