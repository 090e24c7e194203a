#include "slv/MemoryBudget.h"

#include "slv/Renderer.h"
#include "slv/ScreenTransform.h"

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

namespace slv
{
namespace
{
constexpr std::size_t kUnknown = std::numeric_limits<std::size_t>::max();

/// a * b + c, saturating at SIZE_MAX (absurd sizes must not wrap around).
std::size_t mulAdd(std::size_t a, std::size_t b, std::size_t c)
{
  if (a != 0 && b > (kUnknown - c) / a)
    return kUnknown;
  return a * b + c;
}

/// MemAvailable from /proc/meminfo, in bytes.
std::size_t systemAvailable()
{
  // Line by line: a line without a unit (HugePages_Total) would shift a
  // word-by-word reader out of step.
  std::ifstream in("/proc/meminfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("MemAvailable:", 0) == 0)
    {
      std::istringstream words(line.substr(std::string("MemAvailable:").size()));
      std::uint64_t kb = 0;
      if (words >> kb)
        return mulAdd(static_cast<std::size_t>(kb), 1024, 0);
    }
  return kUnknown;
}

/// The soft address-space limit from /proc/self/limits minus the current
/// virtual size from /proc/self/statm.
std::size_t addressSpaceLeft()
{
  std::ifstream limits("/proc/self/limits");
  std::string line, soft;
  while (std::getline(limits, line))
    if (line.rfind("Max address space", 0) == 0)
    {
      std::istringstream words(line.substr(std::string("Max address space").size()));
      words >> soft;
      break;
    }
  // Parsed without std::stoull, which throws on a malformed line.
  std::istringstream number(soft);
  std::uint64_t parsed = 0;
  if (!(number >> parsed))
    return kUnknown;
  const std::size_t limit = static_cast<std::size_t>(parsed);
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0;
  if (!(statm >> pages))
    return kUnknown;
  const std::size_t used = mulAdd(pages, 4096, 0);
  return limit > used ? limit - used : 0;
}
} // namespace

std::size_t frameBytes(
  const std::vector<const Grid*>& grids, int width, int height, const RenderSettings& settings)
{
  std::size_t vertices = 0, triangles = 0;
  bool gradients = false, colours = false;
  for (const Grid* g : grids)
  {
    vertices += g->points.size();
    triangles += g->faces ? g->faces->size() : 0;
    gradients = gradients || !g->gradients.empty();
    colours = colours || g->surface || g->hasColourField();
  }
  std::size_t perVertex = sizeof(ScreenVertex) + sizeof(double) + 1;
  if (gradients)
    perVertex += sizeof(Vec3);
  if (colours)
    perVertex += 2 * 4 * sizeof(float);
  // Y-bucket: line and last line per triangle, its ID in one bucket; the
  // culling flag.
  const std::size_t perTriangle = 3 * sizeof(std::uint32_t) + 1;
  const std::size_t pixels = mulAdd(
    static_cast<std::size_t>(std::max(width, 0)), static_cast<std::size_t>(std::max(height, 0)), 0);
  std::size_t perPixel = 4 * sizeof(float);
  if (settings.depthProfile)
    perPixel += sizeof(std::uint32_t);
  std::size_t total = mulAdd(vertices, perVertex, 0);
  total = mulAdd(triangles, perTriangle, total);
  total = mulAdd(pixels, perPixel, total);
  return total;
}

std::size_t blockBytes(std::size_t points, std::size_t cells, std::size_t faces)
{
  std::size_t total = mulAdd(points, sizeof(Vec3) + sizeof(float) + 1, 0);
  total = mulAdd(cells, sizeof(float) + 2, total);
  return mulAdd(faces, sizeof(Face), total);
}

std::size_t allocatableBytes()
{
  return std::min(systemAvailable(), addressSpaceLeft());
}

} // namespace slv
